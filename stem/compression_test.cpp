#include "stem/compression_test.hpp"

#include "stem/fixtures.hpp"

namespace stem {

LabRig build_compression_rig(const LabSetup& setup) {
  LabRig rig;
  rig.sim = std::make_unique<sim::Simulation>();
  sim::Simulation& s = *rig.sim;
  s.settings = setup.solver;
  rig.specimen = build_cylinder_specimen(s, setup.geometry, setup.materials, setup.bond);
  rig.reaction_walls.push_back(s.add_wall(plate_wall("plate_lower", {0, 0, rig.specimen.z_min}, sim::Vec3::UnitZ())));
  sim::Wall top = plate_wall("plate_upper", {0, 0, rig.specimen.z_max + setup.test.gap}, -sim::Vec3::UnitZ());
  rig.direction = -sim::Vec3::UnitZ();
  top.motion.velocity = setup.test.speed * rig.direction;
  top.motion.ramp_time = setup.test.ramp_time;
  rig.load_wall = s.add_wall(top);
  rig.time_step = s.prepare();
  return rig;
}

}  // namespace stem
