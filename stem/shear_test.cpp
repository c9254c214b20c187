#include "stem/shear_test.hpp"

#include <sstream>
#include <string>

#include "stem/fixtures.hpp"

namespace stem {

LabRig build_shear_rig(const LabSetup& setup) {
  const ShearFixture& F = setup.shear;
  if (!(F.blade_thickness > 0) || !(F.clearance >= 0) || !(F.block_length > 0))
    throw sim::UserError("shear fixture: blade thickness and block length must be positive, clearance non-negative");
  const double D = setup.geometry.diameter;
  const double slot_half = 0.5 * F.blade_thickness + F.clearance;
  if (F.planes != 1 && F.planes != 2)
    throw sim::UserError("shear fixture: planes " + std::to_string(F.planes) + " (allowed: 1 or 2)");
  if (2 * (slot_half + F.block_length) > setup.geometry.length + 1e-12)
    throw sim::UserError("shear fixture: the slot and the two blocks are longer than the stem");
  LabRig rig = start_stem_rig(setup);
  sim::Simulation& s = *rig.sim;
  const double zlo = rig.specimen.z_min, zhi = rig.specimen.z_max;
  const double bx = 0.5 * F.block_length, by = D, bz = D;  // blocks wider and deeper than the stem
  for (int side : {-1, 1}) {
    if (side > 0 && F.planes == 1) continue;  // one side held: one plane shears
    const double xc = side * (slot_half + bx);
    const std::string tag = side < 0 ? "_left" : "_right";
    rig.reaction_walls.push_back(s.add_wall(box_wall("support" + tag, {xc, 0, zlo - bz}, {bx, by, bz})));
    rig.reaction_walls.push_back(s.add_wall(box_wall("hold_down" + tag, {xc, 0, zhi + bz}, {bx, by, bz})));
  }
  const double bh = 2 * D;  // blade height above its edge
  sim::Wall blade = box_wall("blade", {0, 0, zhi + setup.test.gap + bh}, {0.5 * F.blade_thickness, by, bh});
  rig.direction = -sim::Vec3::UnitZ();
  blade.motion = crosshead_motion(setup, rig.direction);
  rig.load_wall = s.add_wall(blade);
  rig.time_step = s.prepare();
  return rig;
}

std::string describe_shear_rig(const LabSetup& s) {
  std::ostringstream d;
  d.precision(4);
  d << "shear fracture (" << (s.shear.planes == 1 ? "single shear: the stem held on one side" : "double shear")
    << "), blade " << s.shear.blade_thickness * 1e3 << " mm thick, clearance "
    << s.shear.clearance * 1e3 << " mm, stem " << s.geometry.length * 1e3 << " mm x " << s.geometry.diameter * 1e3
    << " mm";
  return d.str();
}

}  // namespace stem
