#pragma once
// A clamp (a grip of a testing machine): a set of particles held rigidly on a prescribed path.
// Clamped particles keep their mass for the contact laws but the integrator never accelerates
// them; their velocity is the clamp's. The clamp's load cell reads what the rest of the
// specimen exerts on the clamped particles (the bonds and contacts that cross its boundary;
// forces between two clamped particles cancel in the sum).
#include <string>
#include <vector>

#include "sim/walls.hpp"

namespace sim {

struct Clamp {
  std::string name;
  std::vector<int> particles;  // indices
  PrescribedMotion motion;     // translation only (motion.angular must be zero)
  bool external_motion = false;  // velocity set from outside each step (a coupled body of machine/)
  Vec3 velocity = Vec3::Zero();      // m/s, in the last step
  Vec3 displacement = Vec3::Zero();  // m, since the start
  Vec3 force = Vec3::Zero();         // N, on the clamp from the specimen, last step
};

}  // namespace sim
