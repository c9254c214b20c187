#pragma once
// The physical specimens of the source study's table7 (scenarios/reference/), read from CSV.
#include <map>
#include <string>
#include <vector>

namespace scenario {

// One physical specimen of one test: its governing diameter, its peak and (tension) its length.
struct PhysicalPoint {
  int number = 0;
  double diameter = 0, force = 0, length = 0;  // m, N, m (0 = not given)
};

// The numbered rows (1..10) of table7_physical_tests.csv, by test name, in the columns that
// stem/lab_registry.cpp names for each test (a test without columns gets none); a missing file
// or column is an error.
std::map<std::string, std::vector<PhysicalPoint>> read_table7(const std::string& path);

struct Stats {
  double mean = 0, sd = 0;  // sample standard deviation
  int n = 0;
};
Stats stats(const std::vector<double>& v);

}  // namespace scenario
