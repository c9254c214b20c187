#pragma once
// Measured data as a user hands it over to the gap diagnosis (docs/gap.md, "Measured data"):
// DIR/specimens.csv, one row per specimen (or a `mean` row for a test published only as a
// mean), and optional curves DIR/curves/<test>/<specimen>.csv. SI inside: the file's mm are
// read as m.
#include <map>
#include <string>
#include <vector>

namespace calibration {

struct MeasuredCurve {
  std::string file;
  std::vector<double> displacement, force, time;  // m, N, s (time empty when not given)
};

struct MeasuredSpecimen {
  std::string id;           // the `specimen` cell: a number, a name, or "mean"
  int line = 0;             // in specimens.csv
  bool summary = false;     // a `mean` row: the test's mean, not a specimen
  double diameter = 0;      // m
  double peak = 0;          // N
  double slope = 0;         // N/m, NaN when not given (likewise below)
  double displacement_at_peak = 0;  // m
  double length = 0;        // m
  double peak_sd = 0;       // N, on a `mean` row only
  bool has_curve = false;
  MeasuredCurve curve;
};

struct MeasuredData {
  std::string dir;
  std::map<std::string, std::vector<MeasuredSpecimen>> tests;  // by test name, in file order
};

// Reads DIR; `known_tests` are the test names allowed. Every defect is a UserError naming the
// file, the line and the column, before anything is simulated: a missing specimens.csv or
// column, an unknown test, a non-number, a diameter or peak <= 0, a specimen listed twice, a
// `mean` row beside specimen rows of the same test, a curve of a specimen not listed, a curve
// with fewer than 3 points or a displacement that goes back.
MeasuredData read_measured_data(const std::string& dir, const std::vector<std::string>& known_tests);

// The column names, for the messages and the docs.
inline const char* measured_columns() {
  return "test,specimen,diameter_mm,peak_N, optional slope_N_per_mm,displacement_at_peak_mm,length_mm,peak_sd_N";
}

}  // namespace calibration
