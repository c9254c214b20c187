// The verdicts on the study's findings (calibration/findings.hpp) on inputs whose answer is known.
#include <catch2/catch.hpp>

#include "calibration/findings.hpp"

using namespace calibration;

TEST_CASE("a clearly smoother flat face is confirmed, overlapping spreads are inconclusive, the reverse refuted", "[findings]") {
  // stubble Rq (mm) over three seeds each
  const std::vector<double> flat = {0.10, 0.12, 0.11}, bevel = {0.30, 0.33, 0.28};
  const FindingTest yes = claim_less(flat, bevel);
  REQUIRE(yes.verdict == Verdict::confirmed);
  REQUIRE(yes.estimate == Approx(0.91 / 3 - 0.11).epsilon(1e-9));
  REQUIRE(yes.p_claim < 0.01);
  REQUIRE(claim_less(bevel, flat).verdict == Verdict::refuted);
  const std::vector<double> a = {0.20, 0.30, 0.25}, b = {0.22, 0.31, 0.24};
  const FindingTest maybe = claim_less(a, b);
  REQUIRE(maybe.verdict == Verdict::inconclusive);
  REQUIRE(maybe.p_claim > 0.05);
  REQUIRE(maybe.p_opposite > 0.05);
}

TEST_CASE("Welch's test against a worked value: t and the one-sided p", "[findings]") {
  // means 1 and 2, sample variances 4/3 each, n = 4 each: t = 1 / sqrt(2 (4/3) / 4) = 1.2247 on
  // 6 degrees of freedom (Welch's equals Student's for equal n and variances), one-sided p =
  // 0.1333 (the t density integrated numerically from 1.2247 to 60)
  const FindingTest r = claim_less({0, 0, 2, 2}, {1, 1, 3, 3});
  REQUIRE(r.estimate == Approx(1.0));
  REQUIRE(r.p_claim == Approx(0.1333).margin(5e-4));
  REQUIRE(r.verdict == Verdict::inconclusive);
}

TEST_CASE("one run a side is inconclusive, and runs that do not depend on the seed are decided by their means", "[findings]") {
  REQUIRE(claim_less({0.1}, {0.3}).verdict == Verdict::inconclusive);
  const FindingTest exact = claim_less({0.1, 0.1, 0.1}, {0.3, 0.3, 0.3});
  REQUIRE(exact.verdict == Verdict::confirmed);
  REQUIRE(exact.why.find("no spread") != std::string::npos);
}

TEST_CASE("damage rising with the radial angle: a clear slope confirmed, noise inconclusive, a fall refuted", "[findings]") {
  const std::vector<double> angle = {0, 0, 0, 10, 10, 10, 20, 20, 20, 30, 30, 30, 40, 40, 40};
  std::vector<double> rising, flat, falling;
  const double wobble[3] = {-0.02, 0.0, 0.02};
  for (size_t k = 0; k < angle.size(); ++k) {
    rising.push_back(0.5 + 0.01 * angle[k] + wobble[k % 3]);
    flat.push_back(0.5 + wobble[(k * 7) % 3] * 5);
    falling.push_back(0.9 - 0.01 * angle[k] + wobble[k % 3]);
  }
  const FindingTest up = claim_rising(angle, rising);
  REQUIRE(up.verdict == Verdict::confirmed);
  REQUIRE(up.estimate == Approx(0.01).epsilon(1e-9));
  REQUIRE(claim_rising(angle, flat).verdict == Verdict::inconclusive);
  REQUIRE(claim_rising(angle, falling).verdict == Verdict::refuted);
  REQUIRE(claim_rising({10, 20}, {1, 2}).verdict == Verdict::inconclusive);  // two points: no spread
}

TEST_CASE("two sharp drops in every run: confirmed only with all of three or more runs", "[findings]") {
  REQUIRE(claim_every({2, 3, 2}, 2).verdict == Verdict::confirmed);
  REQUIRE(claim_every({2, 1, 2}, 2).verdict == Verdict::inconclusive);
  REQUIRE(claim_every({0, 1, 1}, 2).verdict == Verdict::refuted);
  REQUIRE(claim_every({2, 2}, 2).verdict == Verdict::inconclusive);
  REQUIRE(claim_every({2, 1, 2}, 2).estimate == Approx(2.0 / 3));
}
