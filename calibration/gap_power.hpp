#pragma once
// The power of the gap test (docs/gap.md, "The blind self-test"): how often the diagnosis would
// call a gap if the measured means scattered about known true values by their own standard
// errors. The self-test reports it beside each case, so that an effect too small for the
// specimens to show is read as such and not as a failure of the diagnosis.
#include <cstdint>
#include <vector>

#include "calibration/diagnosis.hpp"

namespace calibration {

// `truth`: observations whose `measured` is the true value (no specimen scatter, no noise) and
// whose `measured_scale` is the measured mean's standard error. Returns the share of `draws`
// draws (seeded) in which the gap test fires, each test's errors normal and correlated as its
// specimens' features are (the observations' `correlation`, from the gap map): one thicker
// specimen raises its peak, slope and energy together. The test fires when misfit(base, noisy)
// exceeds `threshold` (the chi-square route) or, for a profile of `smooth`, when its best grid
// point lowers the misfit by 6 + k ln n or more (the smooth-effect route of diagnose(); n the
// observations, k the profile's fitted parameters). The far-off-feature route needs a material
// effect's fit and is not counted, so with it the answer's chance is at least this. At no signal
// this is the test's false-alarm rate.
double gap_test_power(const Prediction& base, const std::vector<Observation>& truth, double threshold,
                      const std::vector<TransformProfile>& smooth, int draws, std::uint64_t seed);
// The chi-square route alone.
double gap_test_power(const Prediction& base, const std::vector<Observation>& truth, double threshold, int draws,
                      std::uint64_t seed);

}  // namespace calibration
