#pragma once
// Pearson's sample correlation coefficient of two equally long samples.
#include <vector>

namespace calibration {

// r = sum (a - mean a)(b - mean b) / ((n - 1) sd_a sd_b); NaN for fewer than 3 pairs, unequal
// lengths or a sample without spread.
double correlation(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace calibration
