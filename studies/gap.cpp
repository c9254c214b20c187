// stemcut gap FILE.toml --measured DIR: the sim-to-real gap diagnosis (docs/gap.md). The base
// model and each material effect's levels are simulated (`stemcut validate` children, cached by
// what they simulate); then where the gap lies (calibration/gap_map.hpp: gap_map.csv, .md, .png)
// and, when the file names an effect library, which effect explains it and how far the gap
// shrinks (calibration/diagnosis.hpp: effects.csv, diagnosis.md, effect_curves.png).
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "studies/calibration_runs.hpp"
#include "studies/studies.hpp"
#include "studies/gap_report.hpp"
#include "studies/gap_setup.hpp"
#include "studies/plot_script.hpp"
#include "calibration/diagnosis.hpp"
#include "calibration/gap_map.hpp"
#include "calibration/measured_data.hpp"
#include "calibration/simulator_spread.hpp"
#include "stem/lab_registry.hpp"

namespace studies {

namespace fs = std::filesystem;

int gap_diagnosis(const GapArgs& a) {
  // Everything the user gave is read and checked before anything is simulated.
  if (a.batch.file.empty()) throw sim::UserError("stemcut gap: FILE (the gap file, e.g. scenarios/gap.toml) is required");
  const GapConfig c = read_gap_config(a.batch.file);
  if (a.measured.empty()) throw sim::UserError("stemcut gap: --measured DIR is required (docs/gap.md, \"Measured data\")");
  std::vector<std::string> known;
  for (const auto& t : stem::lab_tests()) known.push_back(t.name);
  known.push_back(kCuttingTest);
  const calibration::MeasuredData measured = calibration::read_measured_data(a.measured, known);
  std::vector<std::string> names, skipped;
  for (const auto& [test, rows] : measured.tests)
    if (test != kCuttingTest || !c.cutting.empty()) names.push_back(test);
  if (measured.tests.count(kCuttingTest) && c.cutting.empty())
    skipped.push_back("cutting (the gap file names no cutting scenario: gap.cutting, docs/gap.md)");
  const std::vector<std::string> labels = labels_of(names);
  if (labels.empty()) throw sim::UserError(a.measured + "/specimens.csv: no test to compare (" + known.front() + ", ...)");
  for (const auto& l : labels)
    if (l != kCuttingTest && !fs::exists(c.scenarios + "/" + l + ".toml"))
      throw sim::UserError(a.batch.file + ": gap.scenarios: " + c.scenarios + "/" + l + ".toml: no such file");
  const std::string out = a.batch.out.empty() ? "out/gap" : a.batch.out;
  const std::string cache = a.cache.empty() ? "out/gap_cache" : a.cache;
  std::map<std::string, std::vector<double>> base_values;
  const auto sims = plan_simulations(c, cache, labels, base_values);
  std::string shown;
  for (const auto& l : labels) shown += (shown.empty() ? "" : ", ") + l;
  std::printf("gap: base model %s on %zu test(s) (%s); measured %s; %zu effect(s) to try, %zu simulation(s) in %s\n",
              c.params.c_str(), labels.size(), shown.c_str(), a.measured.c_str(), c.effects.size(), sims.size(),
              cache.c_str());
  std::fflush(stdout);
  if (!run_simulations(c, sims, labels, a.batch.jobs > 0 ? a.batch.jobs : 1, a.batch.job_list,
                       "gap " + a.batch.file + " --measured " + a.measured))
    return 0;  // a job list was written

  // 1. Where the gap lies.
  const auto curves = read_simulated_curves(sims.front().dir);
  std::map<std::string, calibration::SimulatedTest> simulated = simulated_tests(c, curves, spread_curves(sims));
  for (auto it = simulated.begin(); it != simulated.end();) it = measured.tests.count(it->first) ? std::next(it) : simulated.erase(it);
  const auto rows = calibration::gap_map(measured, simulated, c.features);
  fs::create_directories(out);
  for (const char* stale : {"gap_map.csv", "gap_map.md", "gap_map.png", "effects.csv", "effects_by_test.csv", "diagnosis.md", "effect_curves.csv",
                            "effect_curves.png", "effects.png"})
    fs::remove(fs::path(out) / stale);
  const bool cut = std::find(labels.begin(), labels.end(), kCuttingTest) != labels.end();
  const std::string header = "Base model: " + c.params + " (" + scenarios_description(c, cut) + "), simulated in " +
                             sims.front().dir + ". Measured: " + measured.dir + ". The simulator's own spread: " +
                             spread_description(c) + ".";
  const std::string map_md = write_gap_map(out, rows, header, skipped);
  std::printf("\n%s\nwrote %s/gap_map.csv, gap_map.md\n", map_md.c_str(), out.c_str());
  std::fflush(stdout);
  if (c.effects.empty()) return draw_plots("plot_gap_map.py", "\"" + out + "\"", "the gap map") ? 0 : 1;

  // 2 and 3. Which effect, and how far the gap shrinks.
  calibration::DiagnosisInput in = diagnosis_input(c, sims, base_values);
  for (auto it = in.base.begin(); it != in.base.end();)  // only the measured tests
    it = measured.tests.count(it->first) ? std::next(it) : in.base.erase(it);
  in.observations = calibration::observations_from_gap_map(rows, c.default_cv);
  const auto checked = diagnose_with_checks(c, in, cache, labels, a.batch.jobs > 0 ? a.batch.jobs : 1, a.batch.job_list,
                                            "gap " + a.batch.file + " --measured " + a.measured, "");
  if (!checked) return 0;  // a job list of the checks was written
  const calibration::Diagnosis& d = *checked;
  const std::string md = write_diagnosis(out, in, d, header);
  std::printf("\n%s\nanswer: %s\nwrote %s/effects.csv, diagnosis.md, effect_curves.csv\n", md.c_str(), d.answer.c_str(),
              out.c_str());
  std::fflush(stdout);
  const bool plotted = draw_plots("plot_gap_map.py", "\"" + out + "\"", "the gap map");
  return draw_plots("plot_diagnosis.py", "\"" + out + "\" \"" + a.measured + "\"", "the diagnosis's plots") && plotted ? 0 : 1;
}

}  // namespace studies
