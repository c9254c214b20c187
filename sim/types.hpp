#pragma once
// Basic numeric types of the engine. SI units everywhere inside sim/.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace sim {
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

// An error the user caused (bad input, unstable run): reported as one message, non-zero exit.
struct UserError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

constexpr double kPi = 3.14159265358979323846;
// Loops shorter than this run on one thread: waking a team costs more than it saves.
constexpr int kParallelMin = 512;
}  // namespace sim
