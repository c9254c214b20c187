#include "app/physical_tests.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "calibration/csv.hpp"
#include "sim/types.hpp"

namespace app {

using calibration::split_csv;

std::vector<PhysicalSpecimen> read_table7(const std::string& path) {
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
  const size_t c_no = col("specimen"), c_sd = col("shear_diameter_mm"), c_sf = col("shear_force_N"),
               c_td = col("tension_neck_diameter_mm"), c_tl = col("tension_length_mm"), c_tf = col("tension_force_N"),
               c_cd = col("compression_diameter_mm"), c_cf = col("compression_force_N");
  std::vector<PhysicalSpecimen> rows;
  int line_no = 1;
  while (std::getline(f, line)) {
    ++line_no;
    const auto c = split_csv(line);
    if (c.empty() || c[c_no].empty() || !std::isdigit(static_cast<unsigned char>(c[c_no][0]))) continue;  // e.g. the EDEM row
    try {
      PhysicalSpecimen p;
      p.number = std::stoi(c.at(c_no));
      p.shear_diameter = std::stod(c.at(c_sd)) * 1e-3;
      p.shear_force = std::stod(c.at(c_sf));
      p.tension_neck_diameter = std::stod(c.at(c_td)) * 1e-3;
      p.tension_length = std::stod(c.at(c_tl)) * 1e-3;
      p.tension_force = std::stod(c.at(c_tf));
      p.compression_diameter = std::stod(c.at(c_cd)) * 1e-3;
      p.compression_force = std::stod(c.at(c_cf));
      rows.push_back(p);
    } catch (const std::exception&) {
      throw sim::UserError(path + ":" + std::to_string(line_no) + ": not a row of numbers");
    }
  }
  if (rows.empty()) throw sim::UserError(path + ": no numbered specimen rows");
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
