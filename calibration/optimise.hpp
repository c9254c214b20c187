#pragma once
// Optimisation of a fitted surface to a target response inside the design box. A target force
// has a family of solutions (a level set of the surface), so the search starts from a grid
// of points and reports every distinct point it reaches, nearest the design centre first.
#include <vector>

#include "calibration/response_surface.hpp"

namespace calibration {

struct Solution {
  std::vector<double> coded;
  double predicted = 0;
};

// Points x in [-box, box]^k with fit.predict(x) within `tolerance` of target; starts on a
// grid of `grid` points per factor; solutions closer than `distinct` (coded) count once.
std::vector<Solution> solve_for_target(const Fit& fit, double target, double box = 1.0, int grid = 5,
                                       double tolerance = 1e-6, double distinct = 0.1);

}  // namespace calibration
