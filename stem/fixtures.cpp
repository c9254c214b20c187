#include "stem/fixtures.hpp"

#include "sim/triangle_mesh.hpp"

namespace stem {

sim::Wall rod_wall(const std::string& name, const sim::Vec3& at, double radius, double half_length) {
  sim::Wall w;
  w.name = name;
  w.kind = sim::WallKind::cylinder;
  w.material = kSteel;
  w.state.origin = at;
  w.axis_local = sim::Vec3::UnitY();
  w.radius = radius;
  w.half_length = half_length;
  return w;
}

sim::Wall plate_wall(const std::string& name, const sim::Vec3& at, const sim::Vec3& normal) {
  sim::Wall w;
  w.name = name;
  w.kind = sim::WallKind::plane;
  w.material = kSteel;
  w.state.origin = at;
  w.normal_local = normal.normalized();
  return w;
}

sim::Wall box_wall(const std::string& name, const sim::Vec3& centre, const sim::Vec3& half_extents) {
  sim::Wall w;
  w.name = name;
  w.kind = sim::WallKind::mesh;
  w.material = kSteel;
  w.state.origin = centre;
  w.mesh = sim::make_box_mesh(half_extents);
  return w;
}

}  // namespace stem
