#include "calibration/gap_power.hpp"

#include <cmath>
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
  const Eigen::MatrixXd R = specimen_correlation(truth, idx, 1.0);
  Eigen::LLT<Eigen::MatrixXd> llt(R);
  if (llt.info() != Eigen::Success) {
    const int m = static_cast<int>(idx.size());
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(m, m);
    llt.compute((1 - kCorrelationShrinkage) * R + kCorrelationShrinkage * I);
  }
  return llt.matrixL();
}

}  // namespace

double gap_test_power(const Prediction& base, const std::vector<Observation>& truth, double threshold,
                      const std::vector<TransformProfile>& smooth, int draws, std::uint64_t seed) {
  if (draws < 1) return 0;
  std::map<std::string, std::vector<int>> by_test;
  for (size_t i = 0; i < truth.size(); ++i) by_test[truth[i].test].push_back(static_cast<int>(i));
  struct Block {
    std::vector<int> idx;
    Eigen::MatrixXd L;  // the draws' correlation factor
    TestMisfit misfit;
    Eigen::VectorXd base;
    std::vector<std::vector<Eigen::VectorXd>> profile;  // [profile][point]
  };
  std::vector<Block> blocks;
  for (const auto& [test, idx] : by_test) {
    Block b{idx, correlation_factor(truth, idx), TestMisfit(truth, idx), {}, {}};
    b.base = b.misfit.carried(base, truth);
    for (const auto& tp : smooth) {
      b.profile.emplace_back();
      for (const auto& p : tp.points) b.profile.back().push_back(b.misfit.carried(p, truth));
    }
    blocks.push_back(std::move(b));
  }
  const double n = static_cast<double>(truth.size());
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Eigen::VectorXd> measured(blocks.size());
  int seen = 0;
  for (int r = 0; r < draws; ++r) {
    double J = 0;
    for (size_t b = 0; b < blocks.size(); ++b) {
      const Block& bl = blocks[b];
      Eigen::VectorXd e(static_cast<Eigen::Index>(bl.idx.size()));
      for (auto& v : e) v = g(rng);
      const Eigen::VectorXd z = bl.L * e;  // one mean's errors, correlated as the specimens are
      measured[b].resize(e.size());
      for (Eigen::Index a = 0; a < e.size(); ++a) {
        const Observation& o = truth[bl.idx[a]];
        measured[b](a) = o.measured + o.measured_scale * z(a);
      }
      J += bl.misfit(bl.base, measured[b]);
    }
    bool fires = J > threshold;
    for (size_t p = 0; p < smooth.size() && !fires; ++p) {
      const size_t points = smooth[p].points.size();
      double best = 0;
      if (smooth[p].per_test) {  // each test at its own best point
        for (size_t b = 0; b < blocks.size(); ++b) {
          double low = INFINITY;
          for (size_t q = 0; q < points; ++q) low = std::min(low, blocks[b].misfit(blocks[b].profile[p][q], measured[b]));
          best += low;
        }
      } else {
        best = INFINITY;
        for (size_t q = 0; q < points; ++q) {
          double Jq = 0;
          for (size_t b = 0; b < blocks.size(); ++b) Jq += blocks[b].misfit(blocks[b].profile[p][q], measured[b]);
          best = std::min(best, Jq);
        }
      }
      fires = J - best - smooth[p].fitted * std::log(n) >= 6;
    }
    seen += fires;
  }
  return static_cast<double>(seen) / draws;
}

double gap_test_power(const Prediction& base, const std::vector<Observation>& truth, double threshold, int draws,
                      std::uint64_t seed) {
  return gap_test_power(base, truth, threshold, {}, draws, seed);
}

}  // namespace calibration
