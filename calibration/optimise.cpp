#include "calibration/optimise.hpp"

#include <algorithm>
#include <cmath>

namespace calibration {

std::vector<Solution> solve_for_target(const Fit& fit, double target, double box, int grid, double tolerance,
                                       double distinct) {
  const int k = static_cast<int>(fit.factors.size());
  std::vector<Solution> found;
  std::vector<int> idx(k, 0);
  auto f = [&](const std::vector<double>& x) { return fit.predict(x); };
  while (true) {
    std::vector<double> x(k);
    for (int j = 0; j < k; ++j) x[j] = grid > 1 ? -box + 2 * box * idx[j] / (grid - 1) : 0.0;
    // Projected Newton steps onto the level set f = target: the smallest move that cancels
    // the linearised residual, then back into the box.
    for (int it = 0; it < 200; ++it) {
      const double r = f(x) - target;
      if (std::abs(r) < tolerance) break;
      std::vector<double> g(k);
      double g2 = 0;
      for (int j = 0; j < k; ++j) {
        std::vector<double> xp = x, xm = x;
        xp[j] += 1e-6;
        xm[j] -= 1e-6;
        g[j] = (f(xp) - f(xm)) / 2e-6;
        g2 += g[j] * g[j];
      }
      if (g2 < 1e-300) break;
      for (int j = 0; j < k; ++j) x[j] = std::clamp(x[j] - r * g[j] / g2, -box, box);
    }
    const double fx = f(x);
    if (std::abs(fx - target) < std::max(tolerance, 1e-9 * std::abs(target))) {
      bool seen = false;
      for (const auto& s : found) {
        double d2 = 0;
        for (int j = 0; j < k; ++j) d2 += (s.coded[j] - x[j]) * (s.coded[j] - x[j]);
        seen = seen || d2 < distinct * distinct;
      }
      if (!seen) found.push_back({x, fx});
    }
    int j = 0;
    while (j < k && ++idx[j] == grid) idx[j++] = 0;
    if (j == k) break;
  }
  auto norm2 = [](const Solution& s) {
    double n = 0;
    for (double v : s.coded) n += v * v;
    return n;
  };
  std::sort(found.begin(), found.end(), [&](const Solution& a, const Solution& b) { return norm2(a) < norm2(b); });
  return found;
}

}  // namespace calibration
