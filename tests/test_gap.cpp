// The gap map's pieces (calibration/): curve features against a curve whose features are known
// by construction, the power-law fit, the measured-data reader's errors, and one map row.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "calibration/curve_features.hpp"
#include "calibration/gap_map.hpp"
#include "calibration/measured_data.hpp"
#include "stem/curve_analysis.hpp"

namespace fs = std::filesystem;

namespace {
// A toe of 0.2 mm, then 50 N/mm up to 100 N at 2.2 mm, two sharp drops (to 70 N, a short rise to
// 80 N, then to 30 N) and a tail at 30 N: sampled every 0.01 mm.
void toe_curve(std::vector<double>& d, std::vector<double>& f) {
  for (int k = 0; k <= 400; ++k) {
    const double x = k * 1e-5;  // m
    double F;
    if (x <= 0.2e-3) F = 0;
    else if (x <= 2.2e-3 + 1e-12) F = 50e3 * (x - 0.2e-3);
    else if (x <= 2.5e-3) F = 70;
    else if (x <= 2.8e-3) F = 80;
    else F = 30;
    d.push_back(x);
    f.push_back(F);
  }
}
const std::vector<std::string> kTests = {"three_point_bending", "radial_compression", "axial_tension", "shear_fracture"};

std::string write_dir(const std::string& name, const std::string& specimens) {
  const fs::path dir = fs::temp_directory_path() / ("stemcut_test_measured_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "specimens.csv") << specimens;
  return dir.string();
}
}  // namespace

TEST_CASE("Curve features: toe, slopes, peak, energy, drops and residual of a curve built to have them", "[gap]") {
  std::vector<double> d, f;
  toe_curve(d, f);
  const auto c = calibration::curve_features(d, f);
  CHECK(c.peak == Approx(100));
  CHECK(c.displacement_at_peak == Approx(2.2e-3));
  CHECK(c.linear_slope == Approx(50e3).epsilon(1e-9));
  CHECK(c.toe == Approx(0.2e-3).epsilon(1e-6));
  // secant from the first point to the first at >= 20 N (0.6 mm): 20 N over 0.6 mm
  CHECK(c.initial_slope == Approx(20.0 / 0.6e-3).epsilon(1e-6));
  CHECK(c.energy_to_peak == Approx(0.5 * 100 * 2.0e-3).epsilon(1e-6));  // the triangle after the toe, J
  CHECK(c.drops == 2);  // 100 -> 70 and 80 -> 30; the rise to 80 N re-arms
  CHECK(c.residual == Approx(30));
  // the same peak and linear slope as the lab tests' own analysis
  const auto s = stem::analyse_curve(d, f);
  CHECK(s.peak_force == c.peak);
  CHECK(s.slope == Approx(c.linear_slope).epsilon(1e-12));
}

TEST_CASE("Curve features: a noisy smooth softening is one drop, not a staircase", "[gap]") {
  std::vector<double> d, f;
  for (int k = 0; k <= 2000; ++k) {
    const double x = k * 1e-6, noise = 0.5 * std::sin(k * 1.7);
    d.push_back(x);
    f.push_back((x < 1e-3 ? 100 * x / 1e-3 : std::max(0.0, 100 - 100 * (x - 1e-3) / 1e-3)) + noise);
  }
  CHECK(calibration::curve_features(d, f).drops == 1);
}

TEST_CASE("Power-law fit: the exponent of y = c x^n and its standard error", "[gap]") {
  const std::vector<double> x = {5.5e-3, 5.8e-3, 6.0e-3, 6.2e-3, 6.4e-3};
  std::vector<double> y;
  for (double v : x) y.push_back(3.0 * std::pow(v, 2.5));
  const auto p = calibration::fit_power_law(x, y);
  CHECK(p.exponent == Approx(2.5).epsilon(1e-9));
  CHECK(p.standard_error < 1e-6);
  CHECK(std::isnan(calibration::fit_power_law({6e-3, 6e-3, 6e-3}, {1, 2, 3}).exponent));  // one diameter
}

TEST_CASE("Measured data: a spreadsheet's CR LF and spaces are read, mm become m", "[gap][input]") {
  const auto dir = write_dir("crlf", "test , specimen,diameter_mm,peak_N,slope_N_per_mm\r\n"
                                     "shear_fracture,1,6.0,300,\r\nshear_fracture,2, 5.8 ,280,700\r\n");
  const auto m = calibration::read_measured_data(dir, kTests);
  REQUIRE(m.tests.at("shear_fracture").size() == 2);
  const auto& s = m.tests.at("shear_fracture")[1];
  CHECK(s.diameter == Approx(5.8e-3));
  CHECK(s.slope == Approx(700e3));
  CHECK(std::isnan(m.tests.at("shear_fracture")[0].slope));
}

TEST_CASE("Measured data: each defect is one error naming the file, the line and the column", "[gap][input]") {
  const std::string head = "test,specimen,diameter_mm,peak_N\n";
  CHECK_THROWS_WITH(calibration::read_measured_data((fs::temp_directory_path() / "stemcut_no_such_dir").string(), kTests),
                    Catch::Contains("specimens.csv: missing"));
  CHECK_THROWS_WITH(calibration::read_measured_data(write_dir("t", head + "bending,1,6,100\n"), kTests),
                    Catch::Contains("specimens.csv:2: column 'test': 'bending' is not a test"));
  CHECK_THROWS_WITH(calibration::read_measured_data(write_dir("n", head + "shear_fracture,1,six,100\n"), kTests),
                    Catch::Contains("specimens.csv:2: column 'diameter_mm': 'six' is not a number"));
  CHECK_THROWS_WITH(calibration::read_measured_data(write_dir("neg", head + "shear_fracture,1,-6,100\n"), kTests),
                    Catch::Contains("specimens.csv:2: column 'diameter_mm': -6 must be > 0"));
  CHECK_THROWS_WITH(calibration::read_measured_data(write_dir("dup", head + "shear_fracture,1,6,100\nshear_fracture,1,6,90\n"), kTests),
                    Catch::Contains("specimens.csv:3: column 'specimen': '1' of shear_fracture is listed twice"));
  CHECK_THROWS_WITH(calibration::read_measured_data(write_dir("col", "test,specimen,diameter_mm\n"), kTests),
                    Catch::Contains("column 'peak_N' missing"));
  // curves: an unlisted specimen, a displacement that goes back
  const auto dir = write_dir("curve", head + "shear_fracture,1,6,100\n");
  fs::create_directories(fs::path(dir) / "curves" / "shear_fracture");
  std::ofstream(fs::path(dir) / "curves" / "shear_fracture" / "2.csv") << "displacement_mm,force_N\n0,0\n1,1\n2,2\n";
  CHECK_THROWS_WITH(calibration::read_measured_data(dir, kTests), Catch::Contains("specimen '2' of shear_fracture is not in"));
  fs::remove(fs::path(dir) / "curves" / "shear_fracture" / "2.csv");
  std::ofstream(fs::path(dir) / "curves" / "shear_fracture" / "1.csv") << "displacement_mm,force_N\n0,0\n0.2,10\n0.1,20\n0.3,5\n";
  CHECK_THROWS_WITH(calibration::read_measured_data(dir, kTests),
                    Catch::Contains("1.csv:4: column 'displacement_mm': 0.1 goes back"));
}

TEST_CASE("Gap map: relative error and z of the peak against three specimens, and the exponent against the fit", "[gap]") {
  const auto dir = write_dir("map", "test,specimen,diameter_mm,peak_N\nshear_fracture,1,5.5,90\n"
                                    "shear_fracture,2,6.0,100\nshear_fracture,3,6.5,110\n");
  const auto m = calibration::read_measured_data(dir, kTests);
  calibration::SimulatedTest s;
  std::vector<double> d, f;
  toe_curve(d, f);
  for (auto& x : f) x *= 1.2;  // peak 120 N
  s.displacement = d;
  s.force = f;
  s.diameter_exponent = 2;
  s.exponent_source = "similarity";
  s.peak_cv = NAN;
  const auto rows = calibration::gap_map(m, {{"shear_fracture", s}});
  REQUIRE(rows.size() == calibration::gap_features().size());
  auto row = [&](const std::string& name) {
    for (const auto& r : rows)
      if (r.feature == name) return r;
    FAIL("no row " << name);
    return rows[0];
  };
  CHECK(row("peak").measured == Approx(100));
  CHECK(row("peak").measured_sd == Approx(10));
  CHECK(row("peak").rel_error_pct == Approx(20));
  CHECK(row("peak").z == Approx(2));
  CHECK(row("peak").n == 3);
  CHECK(row("scatter_cv").measured == Approx(10));
  CHECK(std::isnan(row("scatter_cv").simulated));
  CHECK_THAT(row("scatter_cv").note, Catch::Contains("not simulated"));
  const auto fit = calibration::fit_power_law({5.5e-3, 6.0e-3, 6.5e-3}, {90, 100, 110});
  CHECK(row("diameter_exponent").measured == Approx(fit.exponent));
  CHECK(row("diameter_exponent").rel_error_pct == Approx(100 * (2 - fit.exponent) / fit.exponent));
  CHECK(std::isnan(row("toe").measured));  // no curves
  CHECK_THAT(row("toe").note, Catch::Contains("not measured (no curves)"));
}
