#pragma once
#include <string>
// Axial tension (docs/physics.md, "The five physical tests"): the dog-bone (stem/dogbone.hpp) with
// the outer `grip_length` of each shoulder held by a grip; the right grip is pulled along +x
// (the load cell), the left one holds. The grips clamp the particles (sim::Clamp), as wedge
// grips clamp the stepped ends.
#include "stem/lab_test.hpp"

namespace stem {

LabRig build_tension_rig(const LabSetup& setup);
std::string describe_tension_rig(const LabSetup& s);  // the rig in words (stem/lab_registry.hpp)

}  // namespace stem
