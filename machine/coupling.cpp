#include "machine/coupling.hpp"

#include <cmath>
#include <string>

namespace machine {

BenchCoupling::BenchCoupling(Bench& bench, sim::Simulation& sim, int cutter_wall, int clamp)
    : bench_(bench), sim_(sim), wall_(cutter_wall), clamp_(clamp) {
  if (wall_ < 0 || wall_ >= static_cast<int>(sim_.walls.size()))
    throw sim::UserError("coupling: no wall " + std::to_string(wall_) + " for the cutter");
  if (clamp_ >= static_cast<int>(sim_.clamps.size()))
    throw sim::UserError("coupling: no clamp " + std::to_string(clamp_) + " for the carriage");
  if (!(sim_.dt > 0)) throw sim::UserError("coupling: the DEM time step is not set (prepare the simulation first)");
  const double h = bench_.spec().step;
  n_ = std::max(1, static_cast<int>(std::ceil(h / sim_.dt - 1e-9)));
  sim_.dt = h / n_;
  sim_.walls[wall_].external_motion = true;
  if (clamp_ >= 0) sim_.clamps[clamp_].external_motion = true;
  // the forces of prepare(), which the first sub-step's half kick uses
  last_cutter_ = {sim_.walls[wall_].state.force, sim_.walls[wall_].state.torque};
  if (clamp_ >= 0) last_carriage_.force = sim_.clamps[clamp_].state.force;
}

void BenchCoupling::advance(const std::function<void()>& after_substep) {
  sim::Wall& w = sim_.walls[wall_];
  const BodyState c = bench_.cutter();
  w.state.origin = c.origin;
  w.state.orientation = c.orientation;
  w.state.velocity = c.velocity;
  w.state.angular_velocity = c.angular_velocity;
  if (clamp_ >= 0) sim_.clamps[clamp_].state.velocity = bench_.carriage().velocity;
  // A stem in free uniform motion that the cutter cannot reach within this step (before the
  // blade arrives): its sub-steps taken as one drift (sim::Simulation::coast). Its forces do not
  // change, so the loads are those of the step's start.
  if (sim_.coast(n_)) {
    on_cutter_ = last_cutter_;
    on_carriage_ = last_carriage_;
    bench_.step(on_cutter_, on_carriage_);
    return;
  }
  // trapezoid over the step's force evaluations: the one at its start and its end count half
  BodyLoad cut{0.5 * last_cutter_.force, 0.5 * last_cutter_.torque}, car{0.5 * last_carriage_.force, sim::Vec3::Zero()};
  for (int k = 1; k <= n_; ++k) {
    sim_.step();
    if (after_substep) after_substep();
    const double wt = k == n_ ? 0.5 : 1.0;
    // the wall's torque is about its origin, which moves with the sub-steps: carry it to the
    // body's centre at the start of the step, where Bullet applies it
    const sim::Vec3 torque = w.state.torque + (w.state.origin - c.origin).cross(w.state.force);
    cut.force += wt * w.state.force;
    cut.torque += wt * torque;
    if (clamp_ >= 0) car.force += wt * sim_.clamps[clamp_].state.force;
    if (k == n_) {
      last_cutter_ = {w.state.force, torque};
      if (clamp_ >= 0) last_carriage_.force = sim_.clamps[clamp_].state.force;
    }
  }
  on_cutter_ = {cut.force / n_, cut.torque / n_};
  on_carriage_ = {car.force / n_, car.torque / n_};
  bench_.step(on_cutter_, on_carriage_);
}

}  // namespace machine
