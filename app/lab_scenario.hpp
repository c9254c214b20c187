#pragma once
// From scenario keys to the setup of a lab test (docs/scenario.md lists every key).
#include "app/scenario_reader.hpp"
#include "stem/lab_test.hpp"

namespace app {
// Any of the four lab tests, chosen by run.test.
stem::LabSetup read_lab_setup(ScenarioReader& r);
}
