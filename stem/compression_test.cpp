#include "stem/compression_test.hpp"

#include <sstream>

#include "stem/fixtures.hpp"

namespace stem {

LabRig build_compression_rig(const LabSetup& setup) {
  LabRig rig = start_stem_rig(setup);
  sim::Simulation& s = *rig.sim;
  rig.reaction_walls.push_back(s.add_wall(plate_wall("plate_lower", {0, 0, rig.specimen.z_min}, sim::Vec3::UnitZ())));
  sim::Wall top = plate_wall("plate_upper", {0, 0, rig.specimen.z_max + setup.test.gap}, -sim::Vec3::UnitZ());
  rig.direction = -sim::Vec3::UnitZ();
  top.motion = crosshead_motion(setup, rig.direction);
  rig.load_wall = s.add_wall(top);
  rig.time_step = s.prepare();
  return rig;
}

std::string describe_compression_rig(const LabSetup& s) {
  std::ostringstream d;
  d.precision(4);
  d << "radial compression between flat plates, segment " << s.geometry.length * 1e3 << " mm x "
    << s.geometry.diameter * 1e3 << " mm";
  return d.str();
}

}  // namespace stem
