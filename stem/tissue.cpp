#include "stem/tissue.hpp"

#include <algorithm>
#include <cmath>

#include <boost/math/distributions/weibull.hpp>
#include <boost/math/special_functions/gamma.hpp>

namespace stem {

const char* tissue_name(Tissue t) {
  switch (t) {
    case Tissue::xylem: return "xylem";
    case Tissue::phloem: return "phloem";
    case Tissue::pith: return "pith";
  }
  return "?";
}

TissueBondFactors bond_factors_between(const TissueBondFactors& a, const TissueBondFactors& b) {
  // two half-bonds in series: 1/k = (1/k_a + 1/k_b) / 2
  auto series = [](double x, double y) { return x == y ? x : 2 * x * y / (x + y); };
  return {series(a.kn, b.kn), series(a.ks, b.ks), std::min(a.sigma, b.sigma), std::min(a.tau, b.tau)};
}

namespace {
// SplitMix64 (Steele, Lea and Flood 2014): a bijective 64-bit mixer, so distinct inputs give
// well-spread, independent-looking outputs.
std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
}  // namespace

double weibull_strength_factor(double m, std::uint64_t seed, std::int64_t id_i, std::int64_t id_j) {
  if (id_i > id_j) std::swap(id_i, id_j);
  const std::uint64_t h = mix64(mix64(mix64(seed) ^ static_cast<std::uint64_t>(id_i)) ^ static_cast<std::uint64_t>(id_j));
  const double u = (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53;  // in (0, 1), never 0 or 1
  const double scale = 1.0 / boost::math::tgamma(1.0 + 1.0 / m);
  return boost::math::quantile(boost::math::weibull_distribution<double>(m, scale), u);
}

double weibull_cv(double m) {
  const double g1 = boost::math::tgamma(1.0 + 1.0 / m), g2 = boost::math::tgamma(1.0 + 2.0 / m);
  return std::sqrt(g2 / (g1 * g1) - 1.0);
}

}  // namespace stem
