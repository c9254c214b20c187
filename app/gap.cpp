// stemcut gap FILE.toml --measured DIR: the sim-to-real gap diagnosis (docs/gap.md). So far its
// first part, where the gap lies: the base model's four lab tests simulated (a `stemcut
// validate` child, cached by what it simulates) and each test's curve features set against the
// measured ones (calibration/gap_map.hpp) in gap_map.csv, gap_map.md and gap_map.png.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/calibration_runs.hpp"
#include "app/commands.hpp"
#include "app/plot_script.hpp"
#include "app/scenario_reader.hpp"
#include "calibration/csv.hpp"
#include "calibration/gap_map.hpp"
#include "calibration/measured_data.hpp"
#include "stem/lab_registry.hpp"

namespace app {

namespace fs = std::filesystem;

namespace {

std::uint64_t fnv1a(const std::string& s, std::uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string file_text(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The cache key of the base model: the simulator itself (this executable's bytes), the parameter
// set's values (not its comments) and the text of each lab scenario it runs, so that a rebuilt
// simulator or a changed scenario is simulated again.
std::string base_key(const std::string& params, const std::string& scenarios, const std::vector<std::string>& labels) {
  std::ostringstream canon;
  canon << parse_scenario(params);
  std::uint64_t h = fnv1a(file_text(self_exe()));
  h = fnv1a(canon.str(), h);
  for (const auto& l : labels) h = fnv1a(file_text(scenarios + "/" + l + ".toml"), h);
  char b[24];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

std::string num(double v, const char* f = "%.4g") { return std::isfinite(v) ? fmt(f, v) : ""; }

}  // namespace

int cmd_gap(const GapArgs& a) {
  // Everything the user gave is read and checked before anything is simulated.
  ScenarioReader r(a.batch.file);
  const fs::path here = fs::path(a.batch.file).parent_path();
  auto rel = [&](const std::string& p) { return (here / p).lexically_normal().string(); };
  const std::string params = rel(r.string("gap.base_parameters", std::nullopt));
  const std::string scenarios = rel(r.string("gap.scenarios", std::string(".")));
  const std::string reference = rel(r.string("gap.reference", std::string("reference/table7_physical_tests.csv")));
  const int threads = r.integer("gap.threads_per_run", 1, 1, 256);
  calibration::CurveFeatureSettings fs_;
  fs_.linear_lo = r.number("features.linear_low", 0.2, Range::unit_interval());
  fs_.linear_hi = r.number("features.linear_high", 0.6, Range::unit_interval());
  fs_.drop_fraction = r.number("features.drop_fraction", 0.1, Range::unit_interval());
  r.check_all_used();
  if (!(fs_.linear_lo < fs_.linear_hi))
    throw sim::UserError(a.batch.file + ": features.linear_low must be below features.linear_high");
  if (!fs::exists(params)) throw sim::UserError(a.batch.file + ": gap.base_parameters: " + params + ": no such file");
  if (a.measured.empty()) throw sim::UserError("stemcut gap: --measured DIR is required (docs/gap.md, \"Measured data\")");
  std::vector<std::string> known;
  for (const auto& t : stem::lab_tests()) known.push_back(t.name);
  known.push_back("cutting");
  const calibration::MeasuredData measured = calibration::read_measured_data(a.measured, known);
  std::vector<std::string> labels, skipped;
  for (const auto& t : stem::lab_tests())
    if (measured.tests.count(t.name)) {
      labels.push_back(t.label);
      if (!fs::exists(scenarios + "/" + t.label + ".toml"))
        throw sim::UserError(a.batch.file + ": gap.scenarios: " + scenarios + "/" + t.label + ".toml: no such file");
    }
  if (measured.tests.count("cutting")) skipped.push_back("cutting (the cutting bench is not compared yet)");
  if (labels.empty()) throw sim::UserError(a.measured + "/specimens.csv: no lab test to compare (" + known.front() + ", ...)");
  const std::string out = a.batch.out.empty() ? "out/gap" : a.batch.out;
  const std::string cache = a.cache.empty() ? "out/gap_cache" : a.cache;
  const std::string base_dir = cache + "/base_" + base_key(params, scenarios, labels);
  std::printf("gap: base model %s on %zu test(s) (%s); measured %s; cache %s\n", params.c_str(), labels.size(),
              [&] { std::string s; for (const auto& l : labels) s += (s.empty() ? "" : ", ") + l; return s; }().c_str(),
              a.measured.c_str(), base_dir.c_str());

  // The base model, simulated once per key.
  calibration::Job job = validation_job("base", base_dir, params, scenarios, reference, threads, false);
  job.argv.push_back("--only");
  for (const auto& l : labels) job.argv.push_back(l);
  auto done = [&](const calibration::Job&) {
    if (!validation_done(base_dir, params)) return false;
    const auto v = read_validation(base_dir);
    for (const auto& t : stem::lab_tests())
      if (measured.tests.count(t.name) && !v.count(t.name)) return false;
    return true;
  };
  const auto outcome = execute_jobs({job}, done, 1, a.batch.job_list, "base model", "validation",
                                    "gap " + a.batch.file + " --measured " + a.measured);
  if (!outcome) return 0;  // a job list was written
  if (outcome->front().exit_code != 0)
    throw sim::UserError("the base model's validation failed: see " + base_dir + "/job.log");
  if (!outcome->front().resumed) stamp_validation(base_dir, params);

  // The simulated curves, from the validation's own table of where each run is.
  const calibration::CsvTable vt = calibration::read_csv_table(base_dir + "/validation.csv");
  const int ctest = static_cast<int>(vt.require_column("test", "validation.csv")),
            cdir = static_cast<int>(vt.require_column("run_dir", "validation.csv"));
  std::map<std::string, calibration::SimulatedTest> simulated;
  for (const auto& row : vt.rows) {
    const std::string test = vt.cell(row, ctest);
    const stem::LabTestInfo* info = stem::find_lab_test(test);
    if (!info || !measured.tests.count(test)) continue;
    const calibration::CsvTable c = calibration::read_csv_table(base_dir + "/" + vt.cell(row, cdir) + "/curve.csv");
    const int cd = static_cast<int>(c.require_column("displacement_m", "curve.csv")),
              cf = static_cast<int>(c.require_column("force_N", "curve.csv"));
    calibration::SimulatedTest s;
    for (const auto& cr : c.rows) {
      s.displacement.push_back(c.number(cr, cd, true));
      s.force.push_back(c.number(cr, cf, true));
    }
    s.diameter_exponent = info->size_exponent;
    s.exponent_source = std::string("simulated exponent: ") + info->size_exponent_why;
    s.peak_cv = NAN;  // the nominal specimen only
    simulated[test] = std::move(s);
  }
  const auto rows = calibration::gap_map(measured, simulated, fs_);

  // gap_map.csv: one row per (test, feature)
  fs::create_directories(out);
  for (const char* stale : {"gap_map.csv", "gap_map.md", "gap_map.png"}) fs::remove(fs::path(out) / stale);
  {
    std::ofstream csv(out + "/gap_map.csv");
    csv << "test,feature,unit,measured,measured_sd,n,simulated,rel_error_pct,z,note\n";
    for (const auto& g : rows)
      csv << g.test << "," << g.feature << "," << g.unit << "," << num(g.measured, "%.6g") << ","
          << num(g.measured_sd, "%.6g") << "," << g.n << "," << num(g.simulated, "%.6g") << ","
          << num(g.rel_error_pct, "%.4g") << "," << num(g.z, "%.4g") << ",\"" << g.note << "\"\n";
    if (!csv) throw sim::UserError(out + "/gap_map.csv: cannot write");
  }
  // gap_map.md: the map as tables, and the largest gaps in words
  std::ostringstream md;
  md << "# stemcut gap: where the gap lies\n\nBase model: " << params << " (scenarios " << scenarios
     << "), simulated in " << base_dir << ". Measured: " << measured.dir
     << ". z = (simulated - measured) / measured sd (the specimens' sample sd; for the scatter, the sd of a normal "
        "sample's CV; for the exponent, the fit's standard error).\n\n";
  std::vector<const calibration::GapRow*> with_z, without_z;
  for (const auto& g : rows) {
    if (std::isfinite(g.z)) with_z.push_back(&g);
    else if (std::isfinite(g.rel_error_pct)) without_z.push_back(&g);
  }
  std::sort(with_z.begin(), with_z.end(), [](auto* x, auto* y) { return std::abs(x->z) > std::abs(y->z); });
  std::sort(without_z.begin(), without_z.end(),
            [](auto* x, auto* y) { return std::abs(x->rel_error_pct) > std::abs(y->rel_error_pct); });
  md << "## The largest gaps\n\n";
  for (size_t k = 0; k < std::min<size_t>(5, with_z.size()); ++k) {
    const auto& g = *with_z[k];
    md << "- " << g.test << ", " << g.feature << ": simulated " << num(g.simulated) << " " << g.unit << " against "
       << num(g.measured) << " +- " << num(g.measured_sd) << " " << g.unit << " measured (" << fmt("%+.1f", g.rel_error_pct)
       << " %, z = " << fmt("%+.2f", g.z) << ")\n";
  }
  for (const auto* g : without_z)
    md << "- " << g->test << ", " << g->feature << " (no measured scatter): simulated " << num(g->simulated) << " "
       << g->unit << " against " << num(g->measured) << " " << g->unit << " (" << fmt("%+.1f", g->rel_error_pct) << " %)\n";
  for (const auto& s : skipped) md << "- left out: " << s << "\n";
  for (const auto& [test, sim] : simulated) {
    md << "\n## " << test << "\n\n| feature | measured | sd | n | simulated | error | z | note |\n|---|---|---|---|---|---|---|---|\n";
    for (const auto& g : rows)
      if (g.test == test)
        md << "| " << g.feature << " (" << g.unit << ") | " << num(g.measured) << " | " << num(g.measured_sd) << " | "
           << g.n << " | " << num(g.simulated) << " | "
           << (std::isfinite(g.rel_error_pct) ? fmt("%+.1f %%", g.rel_error_pct) : "") << " | "
           << (std::isfinite(g.z) ? fmt("%+.2f", g.z) : "") << " | " << g.note << " |\n";
  }
  std::ofstream(out + "/gap_map.md") << md.str();
  std::printf("\n%s\nwrote %s/gap_map.csv, gap_map.md\n", md.str().c_str(), out.c_str());
  std::fflush(stdout);
  return draw_plots("plot_gap_map.py", "\"" + out + "\"", "the gap map") ? 0 : 1;
}

}  // namespace app
