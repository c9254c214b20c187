#pragma once
#include <string>
// Radial compression (docs/physics.md, "The five physical tests"): a 20 mm segment lying on a flat
// steel plate, a second plate driven down onto it. The upper plate is the load cell.
#include "stem/lab_test.hpp"

namespace stem {

LabRig build_compression_rig(const LabSetup& setup);
std::string describe_compression_rig(const LabSetup& s);  // the rig in words (stem/lab_registry.hpp)

}  // namespace stem
