#pragma once
// Joint calibration on surrogates: one parameter set for several responses at once (the peaks
// and slopes of the four lab tests). Each response has a surrogate, a fit of ln(response) in
// the coded factors; the misfit of a setting x is
//     J(x) = sum_i w_i [ln(y_i(x) / y*_i)]^2,
// the weighted squared log errors (a relative error, the same for too strong and too weak:
// ln 2 = -ln 1/2). It is minimised inside the design box with NLopt's BOBYQA from a grid of
// starts; every distinct local minimum is reported, best first.
#include <string>
#include <vector>

#include "calibration/response_surface.hpp"

namespace calibration {

struct JointTarget {
  std::string name;   // e.g. "three_point_bending peak"
  const Fit* log_fit;  // fit of ln(response)
  double target = 0;   // the physical value (same unit as the response)
  double weight = 1;
};

struct JointOptimum {
  std::vector<double> coded;
  double misfit = 0;                // J
  std::vector<double> predicted;    // per target, the surrogate's response
  std::vector<int> on_bound;        // indices of factors at +-box (the best may lie outside)
};

// k: number of coded factors; starts: `grid` points per factor (grid^k starts); optima
// closer than `distinct` (coded, max norm) count once.
std::vector<JointOptimum> minimise_joint_misfit(const std::vector<JointTarget>& targets, int k, double box = 1.0,
                                                int grid = 3, double distinct = 0.05);

}  // namespace calibration
