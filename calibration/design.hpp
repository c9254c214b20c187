#pragma once
// Experimental designs of the study's calibration (Design-Expert's part of the work):
// Plackett-Burman screening, Box-Behnken and central composite response-surface designs, in
// coded levels, and the coding between coded levels and physical values (a factor table like
// the study's table1: low, medium, high per factor).
#include <string>
#include <vector>

namespace calibration {

struct Factor {
  std::string symbol, name;
  double low = 0, medium = 0, high = 0;  // physical values at coded -1, 0, +1
  // coded = (x - centre) / half range, centre = (low + high) / 2 (the medium level must be it)
  double decode(double coded) const { return 0.5 * (low + high) + coded * 0.5 * (high - low); }
  double encode(double x) const { return (x - 0.5 * (low + high)) / (0.5 * (high - low)); }
};

// Reads symbol,name,low,medium,high rows; a missing column, a non-number, low >= high or a
// medium level off the centre is one clear error naming the file and row.
std::vector<Factor> read_factor_table(const std::string& path);

// A design: rows of coded levels, one column per factor.
struct Design {
  std::vector<std::string> factors;
  std::vector<std::vector<double>> runs;
};

// Plackett-Burman, 12 runs for up to 11 factors (the generator + + - + + + - - - + -, its
// cyclic shifts, and the all-low run), then `centre_points` runs at 0.
Design plackett_burman(const std::vector<std::string>& factors, int centre_points);
// Box-Behnken for 3 factors: the 12 edge midpoints (pairs at +-1, the third at 0), then centres.
Design box_behnken(const std::vector<std::string>& factors, int centre_points);
// Central composite: the 2^k factorial, 2k axial points at +-alpha, then centres.
// alpha = (2^k)^(1/4) is rotatable (1.41421 for k = 2), alpha = 1 face-centred.
Design central_composite(const std::vector<std::string>& factors, double alpha, int centre_points);
double rotatable_alpha(int k);

}  // namespace calibration
