#include "calibration/synthetic_data.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "sim/types.hpp"

namespace calibration {

namespace fs = std::filesystem;

MeasuredData synthetic_measured(const std::vector<std::map<std::string, Curve>>& draws,
                                const std::map<std::string, double>& diameter, const SyntheticSpec& spec, std::uint64_t seed) {
  if (draws.empty()) throw sim::UserError("synthetic_measured: no true curves");
  MeasuredData m;
  m.dir = "(synthetic)";
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  for (const auto& [test, first] : draws.front()) {
    (void)first;
    auto& rows = m.tests[test];
    for (int s = 0; s < spec.specimens; ++s) {
      const Curve& c = draws[s % draws.size()].at(test);
      double peak = 0;
      for (double f : c.force) peak = std::max(peak, f);
      MeasuredSpecimen sp;
      sp.id = std::to_string(s + 1);
      sp.line = s + 2;
      sp.diameter = diameter.at(test);
      sp.slope = sp.displacement_at_peak = sp.length = sp.peak_sd = NAN;
      const double a = std::max(0.2, 1 + spec.force_cv * g(rng)), b = std::max(0.2, 1 + spec.displacement_cv * g(rng));
      sp.has_curve = true;
      sp.curve.file = "curves/" + test + "/" + sp.id + ".csv";
      sp.peak = 0;
      for (size_t k = 0; k < c.force.size(); ++k) {
        sp.curve.displacement.push_back(b * c.displacement[k]);
        const double f = a * c.force[k] + spec.noise * peak * g(rng);
        sp.curve.force.push_back(f);
        sp.peak = std::max(sp.peak, f);
      }
      rows.push_back(sp);
    }
  }
  return m;
}

void write_measured_data(const MeasuredData& data, const std::string& dir, const std::string& comment) {
  fs::create_directories(dir);
  std::ofstream f(dir + "/specimens.csv");
  f << "# " << comment << "\n";
  f << "test,specimen,diameter_mm,peak_N,slope_N_per_mm,displacement_at_peak_mm,length_mm,peak_sd_N\n";
  auto cell = [](double v, double scale) {
    if (!std::isfinite(v)) return std::string();
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v * scale);
    return std::string(b);
  };
  for (const auto& [test, rows] : data.tests)
    for (const auto& s : rows) {
      f << test << "," << s.id << "," << cell(s.diameter, 1e3) << "," << cell(s.peak, 1) << "," << cell(s.slope, 1e-3)
        << "," << cell(s.displacement_at_peak, 1e3) << "," << cell(s.length, 1e3) << "," << cell(s.peak_sd, 1) << "\n";
      if (!s.has_curve) continue;
      fs::create_directories(dir + "/curves/" + test);
      std::ofstream c(dir + "/curves/" + test + "/" + s.id + ".csv");
      c << "displacement_mm,force_N\n";
      for (size_t k = 0; k < s.curve.force.size(); ++k)
        c << cell(s.curve.displacement[k], 1e3) << "," << cell(s.curve.force[k], 1) << "\n";
      if (!c) throw sim::UserError(dir + "/curves/" + test + "/" + s.id + ".csv: cannot write");
    }
  if (!f) throw sim::UserError(dir + "/specimens.csv: cannot write");
}

}  // namespace calibration
