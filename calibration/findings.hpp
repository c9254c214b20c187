#pragma once
// The verdict on a claimed finding (the study's "the flat face leaves a smoother stubble", "a
// smaller radial angle gives less damage", "two sharp drops"), from repeated runs that differ
// only in their draw of the strength scatter: confirmed, refuted or inconclusive, with the
// estimate and the one-sided p-values behind it. Pure statistics: no simulation here.
#include <string>
#include <vector>

namespace calibration {

enum class Verdict { confirmed, refuted, inconclusive };
const char* verdict_name(Verdict v);

struct FindingTest {
  Verdict verdict = Verdict::inconclusive;
  double estimate = 0;     // the difference of means (b - a), the slope, or the share of runs
  double p_claim = 1;      // one-sided p of the data if the claim were false (small: for it)
  double p_opposite = 1;   // one-sided p of the data if the opposite were false (small: against it)
  std::string why;         // one sentence: the test and what decided it
};

// The claim mean(a) < mean(b): Welch's t-test, one-sided, at level alpha. Confirmed when p_claim
// < alpha, refuted when p_opposite < alpha, else inconclusive; fewer than two runs on a side is
// inconclusive (no spread to judge the difference by); no spread on either side decides by the
// means alone (the runs do not depend on the seed), and `why` says so.
FindingTest claim_less(const std::vector<double>& a, const std::vector<double>& b, double alpha = 0.05);

// The claim that y rises with x: the least-squares slope's t-test (n - 2 degrees of freedom),
// one-sided, at level alpha; at least three points with two distinct x, else inconclusive.
FindingTest claim_rising(const std::vector<double>& x, const std::vector<double>& y, double alpha = 0.05);

// The claim that every run shows at least `k` events (two sharp drops): confirmed when all of at
// least three runs do, refuted when none does, else inconclusive. estimate: the share that do.
FindingTest claim_every(const std::vector<int>& counts, int k);

}  // namespace calibration
