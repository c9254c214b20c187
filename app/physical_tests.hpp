#pragma once
// The physical specimens of the source study's table7 (scenarios/reference/), read from CSV.
#include <string>
#include <vector>

namespace app {

struct PhysicalSpecimen {
  int number = 0;
  double shear_diameter = 0, shear_force = 0;                      // m, N
  double tension_neck_diameter = 0, tension_length = 0, tension_force = 0;  // m, m, N
  double compression_diameter = 0, compression_force = 0;          // m, N
};

// The numbered rows (1..10) of table7_physical_tests.csv; a missing file or column is an error.
std::vector<PhysicalSpecimen> read_table7(const std::string& path);

struct Stats {
  double mean = 0, sd = 0;  // sample standard deviation
  int n = 0;
};
Stats stats(const std::vector<double>& v);
// Pearson correlation (NaN when fewer than 3 points or a constant series).
double correlation(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace app
