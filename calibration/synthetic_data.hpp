#pragma once
// Measured data made by the simulator itself, for the gap diagnosis's blind self-test
// (docs/gap.md, "The blind self-test"): each test's true curve, specimen by specimen, with
// specimen-to-specimen scatter (force and displacement scaled by independent normal factors)
// and measurement noise on the force. Seeded: the same seed gives the same data.
#include <cstdint>
#include <map>
#include <string>

#include "calibration/effects.hpp"
#include "calibration/measured_data.hpp"

namespace calibration {

struct SyntheticSpec {
  int specimens = 10;
  double force_cv = 0.08;         // specimen scatter of the force scale
  double displacement_cv = 0.05;  // and of the displacement scale
  double noise = 0.005;           // sd of the force noise, as a fraction of the true peak
};

// truth and diameter (m) by test name; `draws`: the true curves of one or more true stems (the
// model's draws of its strength scatter), specimen i scaled from draw i mod draws.size().
MeasuredData synthetic_measured(const std::vector<std::map<std::string, Curve>>& draws,
                                const std::map<std::string, double>& diameter, const SyntheticSpec& spec, std::uint64_t seed);

// Writes data in the one format read_measured_data reads: dir/specimens.csv (peak and diameter;
// slope and displacement at peak where given) and dir/curves/<test>/<specimen>.csv.
void write_measured_data(const MeasuredData& data, const std::string& dir, const std::string& comment);

}  // namespace calibration
