#include "calibration/gap_power.hpp"

#include <map>
#include <random>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Dense>

namespace calibration {

namespace {

// The Cholesky factor of a test's features' correlation, from the specimens (the gap map's r;
// 0 where a feature's scale is not the specimens'), shrunk towards none as the misfit does only
// where the sample's own matrix is not positive definite (ten specimens, eight features).
Eigen::MatrixXd correlation_factor(const std::vector<Observation>& truth, const std::vector<int>& idx) {
  const int m = static_cast<int>(idx.size());
  Eigen::MatrixXd R = Eigen::MatrixXd::Identity(m, m);
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b) {
      const Observation &oa = truth[idx[a]], &ob = truth[idx[b]];
      if (a == b || !oa.scale_from_sd || !ob.scale_from_sd) continue;
      if (const auto r = oa.correlation.find(ob.feature); r != oa.correlation.end()) R(a, b) = r->second;
    }
  R = 0.5 * (R + R.transpose());
  Eigen::LLT<Eigen::MatrixXd> llt(R);
  if (llt.info() != Eigen::Success) {
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(m, m);
    llt.compute((1 - kCorrelationShrinkage) * R + kCorrelationShrinkage * I);
  }
  return llt.matrixL();
}

}  // namespace

double gap_test_power(const Prediction& base, const std::vector<Observation>& truth, double threshold, int draws,
                      std::uint64_t seed) {
  if (draws < 1) return 0;
  std::map<std::string, std::vector<int>> by_test;
  for (size_t i = 0; i < truth.size(); ++i) by_test[truth[i].test].push_back(static_cast<int>(i));
  std::map<std::string, Eigen::MatrixXd> L;
  for (const auto& [test, idx] : by_test) L[test] = correlation_factor(truth, idx);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Observation> noisy = truth;
  int seen = 0;
  for (int r = 0; r < draws; ++r) {
    for (const auto& [test, idx] : by_test) {
      Eigen::VectorXd e(idx.size());
      for (auto& v : e) v = g(rng);
      const Eigen::VectorXd z = L.at(test) * e;  // one mean's errors, correlated as the specimens are
      for (size_t a = 0; a < idx.size(); ++a)
        noisy[idx[a]].measured = truth[idx[a]].measured + truth[idx[a]].measured_scale * z(static_cast<Eigen::Index>(a));
    }
    seen += misfit(base, noisy) > threshold;
  }
  return static_cast<double>(seen) / draws;
}

}  // namespace calibration
