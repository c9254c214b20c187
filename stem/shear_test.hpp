#pragma once
#include <string>
// Shear fracture (docs/physics.md, "The five physical tests"): the 100 mm stem lies across two
// steel support blocks with a slot between them; a hold-down block sits on the stem above
// each support (the stem is held on both sides of the blade's path); a flat-edged steel blade
// is driven down through the slot. The blade is the load cell. All blocks are triangle meshes
// (FCL), the blade too, so its edges are real edges.
#include "stem/lab_test.hpp"

namespace stem {

LabRig build_shear_rig(const LabSetup& setup);
std::string describe_shear_rig(const LabSetup& s);  // the rig in words (stem/lab_registry.hpp)

}  // namespace stem
