#pragma once
// Small builders shared by the physics tests.
#include "sim/simulation.hpp"

namespace testing {

// A simulation with one material "cks" (id 0) and "steel" (id 1), pair coefficients as given.
inline void two_materials(sim::Simulation& s, double e, double mu, double mur) {
  const int a = s.materials.add({"cks", 1014.0, 6.46e9, 0.4});
  const int b = s.materials.add({"steel", 7850.0, 2.054e11, 0.3});
  s.materials.set_pair(a, a, {e, mu, mur});
  s.materials.set_pair(a, b, {e, mu, mur});
}

inline int add_sphere(sim::Simulation& s, double r, const sim::Vec3& x, double density = 1014.0) {
  const int i = s.model.add(s.model.size(), r, density, 0, 0);
  s.state.x.push_back(x);
  s.state.v.push_back(sim::Vec3::Zero());
  s.state.w.push_back(sim::Vec3::Zero());
  s.state.f.push_back(sim::Vec3::Zero());
  s.state.t.push_back(sim::Vec3::Zero());
  return i;
}

inline sim::Wall plane_wall(const sim::Vec3& point, const sim::Vec3& normal, int material = 1) {
  sim::Wall w;
  w.name = "plane";
  w.kind = sim::WallKind::plane;
  w.material = material;
  w.state.origin = point;
  w.normal_local = normal.normalized();
  return w;
}

}  // namespace testing
