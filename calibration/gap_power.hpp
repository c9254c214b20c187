#pragma once
// The power of the gap test (docs/gap.md, "The blind self-test"): how often J_base would exceed
// the gap's threshold if the measured means scattered about known true values by their own
// standard errors. The self-test reports it beside each case, so that an effect too small for
// the specimens to show is read as such and not as a failure of the diagnosis.
#include <cstdint>
#include <vector>

#include "calibration/diagnosis.hpp"

namespace calibration {

// `truth`: observations whose `measured` is the true value (no specimen scatter, no noise) and
// whose `measured_scale` is the measured mean's standard error. Returns the share of `draws`
// draws (seeded) whose misfit(base, noisy truth) exceeds `threshold`, each test's errors normal
// and correlated as its specimens' features are (the observations' `correlation`, from the gap
// map): one thicker specimen raises its peak, slope and energy together. At no signal this is
// the test's false-alarm rate.
double gap_test_power(const Prediction& base, const std::vector<Observation>& truth, double threshold, int draws,
                      std::uint64_t seed);

}  // namespace calibration
