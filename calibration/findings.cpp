#include "calibration/findings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <numeric>

#include <boost/math/distributions/students_t.hpp>

namespace calibration {

const char* verdict_name(Verdict v) {
  return v == Verdict::confirmed ? "confirmed" : v == Verdict::refuted ? "refuted" : "inconclusive";
}

namespace {

std::string printf_string(const char* format, ...) {
  char buf[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  return buf;
}

double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()); }

double variance(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return s / static_cast<double>(v.size() - 1);
}

// One-sided p-values of t on df degrees of freedom: P(T >= t) and P(T <= t).
void one_sided(double t, double df, FindingTest& r) {
  const boost::math::students_t dist(df);
  r.p_claim = boost::math::cdf(boost::math::complement(dist, t));
  r.p_opposite = boost::math::cdf(dist, t);
}

void decide(FindingTest& r, double alpha) {
  r.verdict = r.p_claim < alpha ? Verdict::confirmed : r.p_opposite < alpha ? Verdict::refuted : Verdict::inconclusive;
}

}  // namespace

FindingTest claim_less(const std::vector<double>& a, const std::vector<double>& b, double alpha) {
  FindingTest r;
  if (a.size() < 2 || b.size() < 2) {
    r.estimate = a.empty() || b.empty() ? NAN : mean(b) - mean(a);
    r.why = "fewer than two runs on a side: no spread to judge the difference by";
    return r;
  }
  const double ma = mean(a), mb = mean(b), va = variance(a), vb = variance(b);
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  r.estimate = mb - ma;
  const double se2 = va / na + vb / nb;
  if (!(std::sqrt(se2) > 1e-12 * std::max(std::abs(ma), std::abs(mb)))) {  // every run of each side the same (to round-off): the seed does not matter
    r.p_claim = mb > ma ? 0 : 1;
    r.p_opposite = mb < ma ? 0 : 1;
    decide(r, alpha);
    r.why = "no spread over the repeats (the runs do not depend on the seed): decided by the means alone";
    return r;
  }
  // Welch-Satterthwaite degrees of freedom
  const double df = se2 * se2 / (va * va / (na * na * (na - 1)) + vb * vb / (nb * nb * (nb - 1)));
  const double t = r.estimate / std::sqrt(se2);
  one_sided(t, df, r);
  decide(r, alpha);
  r.why = printf_string("Welch's t = %.2f on %.1f degrees of freedom, one-sided p %.3g for the claim, %.3g against it (level %.2g)", t,
                   df, r.p_claim, r.p_opposite, alpha);
  return r;
}

FindingTest claim_rising(const std::vector<double>& x, const std::vector<double>& y, double alpha) {
  FindingTest r;
  const size_t n = x.size();
  if (n < 3 || y.size() != n) {
    r.estimate = NAN;
    r.why = "fewer than three runs: no slope and spread to judge it by";
    return r;
  }
  const double mx = mean(x), my = mean(y);
  double sxx = 0, sxy = 0;
  for (size_t k = 0; k < n; ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxy += (x[k] - mx) * (y[k] - my);
  }
  if (!(sxx > 0)) {
    r.estimate = NAN;
    r.why = "every run at the same angle: no slope";
    return r;
  }
  r.estimate = sxy / sxx;
  double sse = 0;
  for (size_t k = 0; k < n; ++k) sse += std::pow(y[k] - my - r.estimate * (x[k] - mx), 2);
  const double df = static_cast<double>(n) - 2;
  const double se = std::sqrt(sse / df / sxx);
  if (!(se > 1e-12 * std::abs(r.estimate))) {  // the points on a line (to round-off)
    r.p_claim = r.estimate > 0 ? 0 : 1;
    r.p_opposite = r.estimate < 0 ? 0 : 1;
    decide(r, alpha);
    r.why = "the runs lie on a line (no scatter about it): decided by the slope's sign";
    return r;
  }
  const double t = r.estimate / se;
  one_sided(t, df, r);
  decide(r, alpha);
  r.why = printf_string("slope %.4g +- %.2g (t = %.2f on %.0f degrees of freedom), one-sided p %.3g for the claim, %.3g against it (level %.2g)",
                   r.estimate, se, t, df, r.p_claim, r.p_opposite, alpha);
  return r;
}

FindingTest claim_every(const std::vector<int>& counts, int k) {
  FindingTest r;
  int with = 0;
  for (int c : counts) with += c >= k;
  const int n = static_cast<int>(counts.size());
  r.estimate = n ? static_cast<double>(with) / n : NAN;
  r.verdict = n >= 3 && with == n ? Verdict::confirmed : n >= 1 && with == 0 ? Verdict::refuted : Verdict::inconclusive;
  r.why = printf_string("%d of %d runs show %d or more", with, n, k) +
          (n < 3 && with == n && n > 0 ? std::string(" (fewer than three runs: not enough to confirm)") : std::string());
  return r;
}

}  // namespace calibration
