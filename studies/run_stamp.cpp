#include "studies/run_stamp.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "physics_fingerprint.hpp"
#include "scenario/lab_scenario.hpp"
#include "studies/result_files.hpp"
#include "stem/lab_registry.hpp"

namespace studies {

std::uint64_t fnv1a(const std::string& s, std::uint64_t h) {
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string hex16(std::uint64_t h) {
  char b[24];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

std::string file_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string simulator_stamp() { return std::string(STEMCUT_PHYSICS_FINGERPRINT).substr(0, 16); }

RunStamp stamp_of(const scenario::ScenarioReader& r) {
  // the files by content, not by name: a run folder that moves keeps its stamp, an edited mesh does not
  std::uint64_t h = fnv1a(r.canonical());
  for (const auto& f : r.files_read()) h = fnv1a(file_text(f), fnv1a("\nfile\n", h));
  return {simulator_stamp(), hex16(h)};
}

RunStamp expected_run_stamp(const std::string& scenario, const std::string& parameters,
                            const std::vector<std::string>& sets) {
  // as run_scenario (studies/lab_run.cpp) reads it
  scenario::ScenarioReader r(scenario);
  if (!parameters.empty()) r.overlay_parameters(parameters);
  for (const auto& kv : sets) r.set(kv);
  if (r.has("run.test") && r.string("run.test", std::nullopt) == "cutting")
    scenario::read_cutting_setup(r);
  else
    scenario::read_lab_setup(r);
  return stamp_of(r);
}

bool run_is_current(const std::string& dir, const RunStamp& expected, std::string* why) {
  const auto v = read_summary_csv(dir);
  auto said = [&](const char* what) {
    if (why) *why = what;
    return false;
  };
  if (v.count("status") == 0 || v.at("status") != "complete") return said("not finished");
  if (v.count("simulator") == 0 || v.count("inputs") == 0) return said("its summary.csv has no stamp (made before runs were stamped)");
  if (v.at("simulator") != expected.simulator) return said("the simulator changed since its run");
  if (v.at("inputs") != expected.inputs) return said("its inputs (scenario, parameters, --set, meshes) changed since its run");
  return true;
}

bool resume_run(const std::string& job_id, const std::string& dir, const RunStamp& expected,
                const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  std::string why;
  if (run_is_current(dir, expected, &why)) return true;
  if (why != "not finished") {
    // The finished run is kept, moved aside under its own stamp, rather than overwritten: it may
    // have cost hours, and a rebuild that changed nothing it ran would otherwise lose it.
    const auto v = read_summary_csv(dir);
    std::string name = "superseded_" + (v.count("simulator") ? v.at("simulator") : std::string("unstamped")) + "_" +
                       (v.count("inputs") ? v.at("inputs") : std::string("unstamped"));
    fs::path aside = fs::path(dir) / name;
    for (int k = 2; fs::exists(aside); ++k) aside = fs::path(dir) / (name + "_" + std::to_string(k));
    fs::create_directories(aside);
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && std::find(inputs.begin(), inputs.end(), e.path().filename().string()) == inputs.end())
        fs::rename(e.path(), aside / e.path().filename());
    std::printf("  %s: run again: %s (the old run moved to %s)\n", job_id.c_str(), why.c_str(), aside.string().c_str());
    std::fflush(stdout);
  }
  return false;
}

std::vector<std::string> validation_scenario_files(const std::string& scenarios, const std::vector<std::string>& only) {
  std::vector<std::string> files;
  for (const auto& t : stem::lab_tests())
    if (only.empty() || std::find(only.begin(), only.end(), t.label) != only.end())
      files.push_back(scenarios + "/" + t.label + ".toml");
  return files;
}

std::string validation_reference(const std::string& scenarios, const std::string& reference) {
  return reference.empty() ? scenarios + "/reference/table7_physical_tests.csv" : reference;
}

RunStamp validation_stamp(const std::string& reference, const std::vector<RunStamp>& tests) {
  std::uint64_t h = fnv1a(file_text(reference));
  for (const auto& t : tests) h = fnv1a(t.inputs, fnv1a("\ntest\n", h));
  return {simulator_stamp(), hex16(h)};
}

RunStamp expected_validation_stamp(const std::string& parameters, const std::string& scenarios,
                                   const std::string& reference, const std::vector<std::string>& only) {
  // as validate (studies/validate.cpp) reads them
  std::vector<RunStamp> tests;
  for (const auto& f : validation_scenario_files(scenarios, only)) {
    scenario::ScenarioReader r(f);
    if (!parameters.empty()) r.overlay_parameters(parameters);
    scenario::read_lab_setup(r);
    tests.push_back(stamp_of(r));
  }
  return validation_stamp(validation_reference(scenarios, reference), tests);
}

void write_validation_stamp(const std::string& dir, const RunStamp& stamp) {
  std::ofstream f(dir + "/validated_stamp.txt");
  f << "simulator " << stamp.simulator << "\ninputs " << stamp.inputs << "\n";
  if (!f) throw sim::UserError(dir + "/validated_stamp.txt: cannot write");
}

bool validation_stamp_current(const std::string& dir, const RunStamp& expected, std::string* why) {
  std::ifstream f(dir + "/validated_stamp.txt");
  std::string k1, simulator, k2, inputs;
  auto said = [&](const char* what) {
    if (why) *why = what;
    return false;
  };
  if (!(f >> k1 >> simulator >> k2 >> inputs) || k1 != "simulator" || k2 != "inputs")
    return said("it has no validated_stamp.txt (made before validations were stamped)");
  if (simulator != expected.simulator) return said("the simulator changed since it ran");
  if (inputs != expected.inputs) return said("its inputs (lab scenarios, meshes, reference table) changed since it ran");
  return true;
}

}  // namespace studies
