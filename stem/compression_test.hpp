#pragma once
// Radial compression (physics.md, "The five physical tests"): a 20 mm segment lying on a flat
// steel plate, a second plate driven down onto it. The upper plate is the load cell.
#include "stem/lab_test.hpp"

namespace stem {

LabRig build_compression_rig(const LabSetup& setup);

}  // namespace stem
