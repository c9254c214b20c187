#include "scenario/physical_tests.hpp"

#include <cmath>

#include "calibration/csv.hpp"
#include "sim/types.hpp"
#include "stem/lab_registry.hpp"

namespace scenario {

std::map<std::string, std::vector<PhysicalPoint>> read_table7(const std::string& path) {
  const calibration::CsvTable t = calibration::read_csv_table(path);
  const std::string expected = "specimen and each test's diameter and force columns (stem/lab_registry.cpp)";
  const int c_no = static_cast<int>(t.require_column("specimen", expected));
  struct Columns { std::string test; int d, f, l; };
  std::vector<Columns> cols;
  for (const auto& lt : stem::lab_tests()) {
    if (!*lt.table7_force) continue;
    auto col = [&](const char* name) { return static_cast<int>(t.require_column(name, expected)); };
    cols.push_back({lt.name, col(lt.table7_diameter), col(lt.table7_force), *lt.table7_length ? col(lt.table7_length) : -1});
  }
  std::map<std::string, std::vector<PhysicalPoint>> rows;
  int numbered = 0;
  for (const auto& r : t.rows) {
    const std::string no = t.cell(r, c_no);
    if (no.empty() || !std::isdigit(static_cast<unsigned char>(no[0]))) continue;  // e.g. the EDEM row
    const int number = static_cast<int>(t.number(r, c_no, true));
    for (const auto& k : cols)
      rows[k.test].push_back({number, t.number(r, k.d, true) * 1e-3, t.number(r, k.f, true),
                              k.l >= 0 ? t.number(r, k.l, true) * 1e-3 : 0.0});
    ++numbered;
  }
  if (numbered == 0) throw sim::UserError(path + ": no numbered specimen rows");
  return rows;
}

Stats stats(const std::vector<double>& v) {
  Stats s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  for (double x : v) s.mean += x;
  s.mean /= s.n;
  double q = 0;
  for (double x : v) q += (x - s.mean) * (x - s.mean);
  s.sd = s.n > 1 ? std::sqrt(q / (s.n - 1)) : 0.0;
  return s;
}

}  // namespace scenario
