#include "calibration/measured_data.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "calibration/csv.hpp"
#include "sim/types.hpp"

namespace calibration {

namespace fs = std::filesystem;

namespace {

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

MeasuredCurve read_curve(const std::string& path) {
  const CsvTable t = read_csv_table(path);
  const std::string expected = "displacement_mm,force_N, optional time_s";
  const int cd = static_cast<int>(t.require_column("displacement_mm", expected));
  const int cf = static_cast<int>(t.require_column("force_N", expected));
  const int ct = t.column("time_s");
  MeasuredCurve c;
  c.file = path;
  for (const auto& r : t.rows) {
    const double d = t.number(r, cd, true) * 1e-3, f = t.number(r, cf, true);
    if (!c.displacement.empty() && d < c.displacement.back())
      throw sim::UserError(path + ":" + std::to_string(r.line) + ": column 'displacement_mm': " + t.cell(r, cd) +
                           " goes back from the line before (the displacement must not decrease)");
    c.displacement.push_back(d);
    c.force.push_back(f);
    if (ct >= 0) c.time.push_back(t.number(r, ct, true));
  }
  if (c.displacement.size() < 3) throw sim::UserError(path + ": a curve needs at least 3 points");
  return c;
}

}  // namespace

MeasuredData read_measured_data(const std::string& dir, const std::vector<std::string>& known_tests) {
  MeasuredData m;
  m.dir = dir;
  const std::string path = (fs::path(dir) / "specimens.csv").string();
  if (!fs::exists(path))
    throw sim::UserError(path + ": missing (measured data: DIR/specimens.csv with columns " +
                         std::string(measured_columns()) + "; docs/gap.md)");
  const CsvTable t = read_csv_table(path);
  const std::string expected = measured_columns();
  const int ctest = static_cast<int>(t.require_column("test", expected));
  const int cspec = static_cast<int>(t.require_column("specimen", expected));
  const int cd = static_cast<int>(t.require_column("diameter_mm", expected));
  const int cp = static_cast<int>(t.require_column("peak_N", expected));
  const int cslope = t.column("slope_N_per_mm"), cdisp = t.column("displacement_at_peak_mm"),
            clen = t.column("length_mm"), csd = t.column("peak_sd_N");
  for (const auto& name : t.header) {
    static const std::set<std::string> allowed = {"test", "specimen", "diameter_mm", "peak_N", "slope_N_per_mm",
                                                  "displacement_at_peak_mm", "length_mm", "peak_sd_N"};
    if (!allowed.count(name))
      throw sim::UserError(path + ": column '" + name + "' is not one of " + expected);
  }
  for (const auto& r : t.rows) {
    const std::string where = path + ":" + std::to_string(r.line) + ": ";
    const std::string test = t.cell(r, ctest);
    if (std::find(known_tests.begin(), known_tests.end(), test) == known_tests.end())
      throw sim::UserError(where + "column 'test': '" + test + "' is not a test (allowed: " + joined(known_tests) + ")");
    MeasuredSpecimen s;
    s.id = t.cell(r, cspec);
    s.line = r.line;
    if (s.id.empty()) throw sim::UserError(where + "column 'specimen' is empty (a number, a name, or 'mean')");
    s.summary = s.id == "mean";
    s.diameter = t.number(r, cd, true) * 1e-3;
    s.peak = t.number(r, cp, true);
    s.slope = t.number(r, cslope, false) * 1e3;
    s.displacement_at_peak = t.number(r, cdisp, false) * 1e-3;
    s.length = t.number(r, clen, false) * 1e-3;
    s.peak_sd = t.number(r, csd, false);
    if (!(s.diameter > 0)) throw sim::UserError(where + "column 'diameter_mm': " + t.cell(r, cd) + " must be > 0");
    if (!(s.peak > 0)) throw sim::UserError(where + "column 'peak_N': " + t.cell(r, cp) + " must be > 0");
    if (std::isfinite(s.slope) && !(s.slope > 0))
      throw sim::UserError(where + "column 'slope_N_per_mm': " + t.cell(r, cslope) + " must be > 0");
    if (std::isfinite(s.displacement_at_peak) && !(s.displacement_at_peak > 0))
      throw sim::UserError(where + "column 'displacement_at_peak_mm': " + t.cell(r, cdisp) + " must be > 0");
    if (std::isfinite(s.length) && !(s.length > 0))
      throw sim::UserError(where + "column 'length_mm': " + t.cell(r, clen) + " must be > 0");
    if (std::isfinite(s.peak_sd) && (!s.summary || s.peak_sd < 0))
      throw sim::UserError(where + "column 'peak_sd_N': " +
                           (s.summary ? t.cell(r, csd) + " must be >= 0" : "only a 'mean' row has one (a specimen's scatter is the rows')"));
    auto& rows = m.tests[test];
    for (const auto& o : rows) {
      if (o.id == s.id)
        throw sim::UserError(where + "column 'specimen': '" + s.id + "' of " + test + " is listed twice (line " +
                             std::to_string(o.line) + ")");
      if (o.summary != s.summary)
        throw sim::UserError(where + test + " has both a 'mean' row and specimen rows (line " + std::to_string(o.line) +
                             "): give one or the other");
    }
    rows.push_back(s);
  }
  if (m.tests.empty()) throw sim::UserError(path + ": no rows (one per specimen: " + expected + ")");
  // Curves: DIR/curves/<test>/<specimen>.csv
  const fs::path curves = fs::path(dir) / "curves";
  if (fs::exists(curves)) {
    for (const auto& td : fs::directory_iterator(curves)) {
      const std::string test = td.path().filename().string();
      if (!td.is_directory()) continue;
      if (std::find(known_tests.begin(), known_tests.end(), test) == known_tests.end())
        throw sim::UserError(td.path().string() + ": '" + test + "' is not a test (allowed: " + joined(known_tests) + ")");
      std::vector<fs::path> files;
      for (const auto& f : fs::directory_iterator(td.path()))
        if (f.path().extension() == ".csv") files.push_back(f.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files) {
        const std::string id = f.stem().string();
        auto it = m.tests.find(test);
        MeasuredSpecimen* s = nullptr;
        if (it != m.tests.end())
          for (auto& x : it->second)
            if (x.id == id) s = &x;
        if (!s)
          throw sim::UserError(f.string() + ": specimen '" + id + "' of " + test + " is not in " + path +
                               " (a curve needs its specimen's row, for the diameter)");
        s->curve = read_curve(f.string());
        s->has_curve = true;
      }
    }
  }
  return m;
}

}  // namespace calibration
