#pragma once
// From scenario keys to the setup of a lab test (docs/scenario.md lists every key).
#include "app/scenario_reader.hpp"
#include "stem/bending_test.hpp"

namespace app {
stem::BendingSetup read_bending_setup(ScenarioReader& r);
}
