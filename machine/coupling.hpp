#pragma once
// Two-way coupling of the bench (Bullet) and the stem (DEM) at two time scales. Bullet steps
// at its own step h; within it the DEM takes n sub-steps of dt = h / n, the cutter's mesh wall
// moving with the pose and velocity Bullet had at the start of the step (the DEM advances the
// pose itself, sub-step by sub-step, with that velocity), and the clamp on the carriage moving
// with the carriage's velocity. The DEM's force and torque on the cutter, and the clamp's
// reaction, averaged over the n sub-steps, are then the loads of Bullet's step. The average
// weighs each force evaluation as the DEM's velocity Verlet does (half of it kicks the step
// before, half the step after: the trapezoid rule), so the impulse Bullet receives over its
// step is exactly the impulse the DEM exchanged with the bodies over the same time.
#include <functional>

#include "machine/bench.hpp"
#include "sim/simulation.hpp"

namespace machine {

class BenchCoupling {
 public:
  // `cutter_wall`: index of the cutter's mesh wall in sim.walls (its mesh in the cutter's
  // local frame: axis z); `clamp`: index of the carriage's clamp in sim.clamps, or -1. The DEM
  // time step becomes h / n with n the smallest integer that keeps it at or below sim.dt.
  BenchCoupling(Bench& bench, sim::Simulation& sim, int cutter_wall, int clamp);
  // One Bullet step; `after_substep` (may be empty) runs after each DEM sub-step, e.g. to
  // record that sub-step's bond breaks. A step whose stem coasts (sim::Simulation::coast: in
  // free uniform motion, the cutter out of reach) takes no sub-steps and calls it not at all.
  void advance(const std::function<void()>& after_substep = {});
  int substeps() const { return n_; }
  const BodyLoad& cutter_load() const { return on_cutter_; }      // averaged, last step
  const BodyLoad& carriage_load() const { return on_carriage_; }  // averaged, last step

 private:
  Bench& bench_;
  sim::Simulation& sim_;
  int wall_, clamp_, n_ = 1;
  BodyLoad on_cutter_, on_carriage_;
  BodyLoad last_cutter_, last_carriage_;  // the force evaluation at the start of the step
};

}  // namespace machine
