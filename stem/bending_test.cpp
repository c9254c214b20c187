#include "stem/bending_test.hpp"

#include <sstream>

#include <cmath>

#include "stem/fixtures.hpp"

namespace stem {

double apparent_modulus(double slope, double span, double diameter) {
  const double J = sim::kPi * std::pow(diameter, 4) / 64;
  return slope * span * span * span / (48 * J);
}
double beam_slope(double modulus, double span, double diameter) {
  const double J = sim::kPi * std::pow(diameter, 4) / 64;
  return 48 * modulus * J / (span * span * span);
}

LabRig build_bending_rig(const LabSetup& setup) {
  const BendingFixture& B = setup.bending;
  const LoadingSpec& T = setup.test;
  if (!(B.span > 0 && B.span < setup.geometry.length))
    throw sim::UserError("bending span must be positive and shorter than the stem");
  LabRig rig = start_stem_rig(setup);
  sim::Simulation& s = *rig.sim;
  const double hl = setup.geometry.diameter;  // rods longer than the stem is wide
  const double rs = 0.5 * B.support_diameter, ri = 0.5 * B.indenter_diameter;
  // each rod rests on the stem's surface where it can touch it (its footprint along x): the same
  // as the whole stem's extent on a uniform stem, and the right one where a refined band, whose
  // outer ring stands up to 0.14 mm proud of the coarse ring's top, lies under or away from a rod
  auto extent = [&](double x0, double half_width, double sign) {
    double z = -1e300;
    for (int p = 0; p < s.model.size(); ++p)
      if (std::abs(s.state.x[p].x() - x0) <= half_width) z = std::max(z, sign * s.state.x[p].z() + s.model.radius[p]);
    return z > -1e300 ? sign * z : (sign > 0 ? rig.specimen.z_max : rig.specimen.z_min);
  };
  const double zs = std::min(extent(-0.5 * B.span, rs, -1), extent(0.5 * B.span, rs, -1)) - rs;
  const double z_top = extent(0, ri, +1);
  rig.reaction_walls.push_back(s.add_wall(rod_wall("support_left", {-0.5 * B.span, 0, zs}, rs, hl)));
  rig.reaction_walls.push_back(s.add_wall(rod_wall("support_right", {0.5 * B.span, 0, zs}, rs, hl)));
  sim::Wall ind = rod_wall("indenter", {0, 0, z_top + ri + T.gap}, ri, hl);
  if (B.indenter_mesh) {
    // the mesh's lowest point sits where the rod's would
    double zmin = 1e300;
    for (const auto& v : B.indenter_mesh->vertices()) zmin = std::min(zmin, v.z());
    ind.kind = sim::WallKind::mesh;
    ind.mesh = B.indenter_mesh;
    ind.state.origin = {0, 0, z_top + T.gap - zmin};
  }
  rig.direction = -sim::Vec3::UnitZ();
  ind.motion = crosshead_motion(setup, rig.direction);
  rig.load_wall = s.add_wall(ind);
  rig.time_step = s.prepare();
  return rig;
}

std::string describe_bending_rig(const LabSetup& s) {
  std::ostringstream d;
  d.precision(4);
  d << "three-point bending, span " << s.bending.span * 1e3 << " mm, indenter " << s.bending.indenter_diameter * 1e3
    << " mm";
  return d.str();
}

}  // namespace stem
