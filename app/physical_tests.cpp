#include "app/physical_tests.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "calibration/csv.hpp"
#include "sim/types.hpp"
#include "stem/lab_registry.hpp"

namespace app {

using calibration::split_csv;

std::map<std::string, std::vector<PhysicalPoint>> read_table7(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw sim::UserError(path + ": cannot open the table of physical specimens");
  std::string line;
  std::getline(f, line);
  const auto head = split_csv(line);
  auto col = [&](const std::string& name) {
    for (size_t k = 0; k < head.size(); ++k)
      if (head[k] == name) return k;
    throw sim::UserError(path + ": column '" + name + "' missing");
  };
  const size_t c_no = col("specimen");
  struct Columns { std::string test; size_t d, f, l; bool has_length; };
  std::vector<Columns> cols;
  for (const auto& t : stem::lab_tests()) {
    if (!*t.table7_force) continue;
    const bool has_length = *t.table7_length;
    cols.push_back({t.name, col(t.table7_diameter), col(t.table7_force), has_length ? col(t.table7_length) : 0, has_length});
  }
  std::map<std::string, std::vector<PhysicalPoint>> rows;
  int line_no = 1, numbered = 0;
  while (std::getline(f, line)) {
    ++line_no;
    const auto c = split_csv(line);
    if (c.empty() || c[c_no].empty() || !std::isdigit(static_cast<unsigned char>(c[c_no][0]))) continue;  // e.g. the EDEM row
    try {
      const int number = std::stoi(c.at(c_no));
      for (const auto& k : cols)
        rows[k.test].push_back({number, std::stod(c.at(k.d)) * 1e-3, std::stod(c.at(k.f)),
                                k.has_length ? std::stod(c.at(k.l)) * 1e-3 : 0.0});
      ++numbered;
    } catch (const std::exception&) {
      throw sim::UserError(path + ":" + std::to_string(line_no) + ": not a row of numbers");
    }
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

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.size() < 3) return std::numeric_limits<double>::quiet_NaN();
  const Stats sa = stats(a), sb = stats(b);
  if (!(sa.sd > 0) || !(sb.sd > 0)) return std::numeric_limits<double>::quiet_NaN();
  double c = 0;
  for (size_t k = 0; k < a.size(); ++k) c += (a[k] - sa.mean) * (b[k] - sb.mean);
  return c / ((a.size() - 1) * sa.sd * sb.sd);
}

}  // namespace app
