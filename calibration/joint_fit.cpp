#include "calibration/joint_fit.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>

#include "sim/types.hpp"

namespace calibration {

namespace {

double misfit(const std::vector<JointTarget>& targets, const std::vector<double>& x) {
  double J = 0;
  for (const auto& t : targets) {
    const double r = t.log_fit->predict(x) - std::log(t.target);
    J += t.weight * r * r;
  }
  return J;
}

double objective(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // BOBYQA is derivative-free
  const auto& targets = *static_cast<const std::vector<JointTarget>*>(data);
  return misfit(targets, std::vector<double>(x, x + n));
}

}  // namespace

std::vector<JointOptimum> minimise_joint_misfit(const std::vector<JointTarget>& targets, int k, double box, int grid,
                                                double distinct) {
  if (targets.empty()) throw sim::UserError("joint calibration: no targets");
  for (const auto& t : targets)
    if (!(t.target > 0)) throw sim::UserError("joint calibration: target " + t.name + " must be positive");
  std::vector<double> lo(k, -box), hi(k, box);
  std::vector<JointOptimum> found;
  long starts = 1;
  for (int j = 0; j < k; ++j) starts *= grid;
  for (long s = 0; s < starts; ++s) {
    std::vector<double> x(k);
    long q = s;
    for (int j = 0; j < k; ++j) {
      const int level = static_cast<int>(q % grid);
      q /= grid;
      // starts strictly inside the box (BOBYQA wants room for its first trust region)
      x[j] = grid == 1 ? 0.0 : -0.8 * box + 1.6 * box * level / (grid - 1);
    }
    nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, static_cast<unsigned>(k));
    nlopt_set_lower_bounds(opt, lo.data());
    nlopt_set_upper_bounds(opt, hi.data());
    nlopt_set_min_objective(opt, objective, const_cast<std::vector<JointTarget>*>(&targets));
    nlopt_set_xtol_abs1(opt, 1e-9);
    nlopt_set_ftol_abs(opt, 1e-14);
    nlopt_set_maxeval(opt, 20000);
    double J = 0;
    const nlopt_result rc = nlopt_optimize(opt, x.data(), &J);
    nlopt_destroy(opt);
    if (rc < 0) continue;  // a failed start (e.g. round-off) adds nothing
    bool seen = false;
    for (auto& f : found) {
      double d = 0;
      for (int j = 0; j < k; ++j) d = std::max(d, std::abs(f.coded[j] - x[j]));
      if (d < distinct) {
        if (J < f.misfit) { f.coded = x; f.misfit = J; }
        seen = true;
        break;
      }
    }
    if (!seen) found.push_back({x, J, {}, {}});
  }
  if (found.empty()) throw sim::UserError("joint calibration: the optimiser failed from every start");
  for (auto& f : found) {
    for (const auto& t : targets) f.predicted.push_back(std::exp(t.log_fit->predict(f.coded)));
    for (int j = 0; j < k; ++j)
      if (std::abs(std::abs(f.coded[j]) - box) < 1e-6) f.on_bound.push_back(j);
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.misfit < b.misfit; });
  return found;
}

}  // namespace calibration
