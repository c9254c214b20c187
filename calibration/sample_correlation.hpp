#pragma once
// Sample statistics: the mean and sd of a sample; Pearson's correlation of two.
#include <cmath>
#include <vector>

namespace calibration {

struct Sample {
  double mean = NAN, sd = NAN;  // NaN: no values (mean), fewer than 2 (sd)
  int n = 0;
};
// The sample's mean and its sd with n - 1 in the denominator.
Sample sample(const std::vector<double>& v);

// r = sum (a - mean a)(b - mean b) / ((n - 1) sd_a sd_b); NaN for fewer than 3 pairs, unequal
// lengths or a sample without spread.
double correlation(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace calibration
