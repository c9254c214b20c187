#pragma once
// The cutting bench of the study (docs/physics.md, "The cutting bench") as rigid bodies in Bullet:
// the 400 mm cutter on a revolute joint, driven by the induction motor's rotor (its own body
// on its own revolute joint) through the compliant belt; the carriage on a prismatic joint
// along the rails, pulled by a traction drive that holds the feed speed through the force
// sensor (a stiff spring-damper between the drive and the carriage, whose force is the
// recorded cutting force, as on the rig). What the stem does to the cutter and to the clamp
// on the carriage comes in as loads each step. Bullet stays inside machine/: the DEM sees
// only poses and velocities (BodyState) and hands back forces and torques (BodyLoad).
// Gravity is left out: the joints carry the weights, which act across every joint axis.
#include <memory>

#include "machine/belt_drive.hpp"
#include "machine/induction_motor.hpp"
#include "sim/types.hpp"

namespace machine {

struct BenchSpec {
  InductionMotorSpec motor;
  BeltSpec belt;
  double cutter_mass = 2.5;         // kg (steel disk, 400 mm, about 2.5 mm)
  double cutter_inertia = 0.05;     // kg m^2, about its axis, with its shaft and pulley
  double cutter_radius = 0.2;       // m (for the Bullet shape only)
  double bearing_damping = 1e-4;    // N m s/rad, viscous loss of the cutter's bearings
  double carriage_mass = 15;        // kg, carriage, clamp and stem
  double feed_speed = 0.6;          // m/s, held by the traction drive
  double feed_ramp = 0.05;          // s, half-cosine ramp of the drive's speed from rest
  // The force sensor between drive and carriage (the rig's is not published): a 1 kN S-beam
  // load cell, 0.05 mm at full load, damped at 0.1 of critical on the 15 kg carriage (183 Hz).
  double sensor_stiffness = 2e7;    // N/m
  double sensor_damping = 3.5e3;    // N s/m
  double step = 1e-4;               // s, Bullet's time step
  sim::Vec3 cutter_centre = sim::Vec3::Zero();  // m, world
  sim::Vec3 cutter_axis = sim::Vec3::UnitZ();   // spin axis (the cutter turns positively about it)
  sim::Vec3 carriage_start = sim::Vec3(-0.3, 0, 0);  // m, the clamp's origin at t = 0
  sim::Vec3 feed_direction = sim::Vec3::UnitX();
};

// A body's pose and velocity, for the DEM's mesh wall of it.
struct BodyState {
  sim::Vec3 origin = sim::Vec3::Zero();
  sim::Quat orientation = sim::Quat::Identity();
  sim::Vec3 velocity = sim::Vec3::Zero();
  sim::Vec3 angular_velocity = sim::Vec3::Zero();
};
// What the stem does to a body over the next Bullet step (N; N m about the body's origin).
struct BodyLoad {
  sim::Vec3 force = sim::Vec3::Zero();
  sim::Vec3 torque = sim::Vec3::Zero();
};

// The machine's signals at the end of the last step.
struct BenchSignals {
  double time = 0;                 // s
  double cutter_omega = 0;         // rad/s
  double motor_omega = 0;          // rad/s
  double motor_torque = 0;         // N m
  double belt_force = 0;           // N, tight-span force
  bool belt_slipping = false;
  double carriage_position = 0;    // m, along the feed from the start
  double carriage_speed = 0;       // m/s
  double drive_speed = 0;          // m/s, of the traction drive
  double sensor_force = 0;         // N, tension in the sensor (pulling the carriage forward)
};

class Bench {
 public:
  explicit Bench(const BenchSpec& spec);  // throws sim::UserError on a bad spec
  ~Bench();
  Bench(const Bench&) = delete;
  Bench& operator=(const Bench&) = delete;
  // Advances one Bullet step with the stem's loads on the cutter and on the carriage held over it.
  void step(const BodyLoad& on_cutter, const BodyLoad& on_carriage);
  // Starts the cutter (and the motor, through the belt ratio) at this speed, e.g. a run that
  // begins at the operating speed rather than from rest.
  void set_cutter_speed(double omega);
  // Starts the carriage moving along the feed at this speed (the sensor unstretched).
  void set_carriage_speed(double v);
  BodyState cutter() const;
  BodyState carriage() const;
  BodyState rotor() const;  // the motor's
  const BenchSignals& signals() const { return sig_; }
  const BenchSpec& spec() const { return spec_; }
  const InductionMotor& motor() const { return motor_; }
  const BeltDrive& belt() const { return belt_; }

 private:
  struct World;  // Bullet, hidden from every other translation unit
  BenchSpec spec_;
  InductionMotor motor_;
  BeltDrive belt_;
  std::unique_ptr<World> w_;
  BenchSignals sig_;
  double drive_position_ = 0;  // m, along the feed
};

}  // namespace machine
