// Coasting (docs/engine.md, "Coasting"): steps of a model in free uniform motion taken as one
// drift. A stem fed rigidly on its clamp toward a cutter still some way off moves, in exact
// arithmetic, as x(t) = x0 + v t with every bond and contact as it was; stepping it adds only
// round-off (forces of ~1e-16 N on the main job's cut). So the steps before the blade arrives
// need not be computed, only the drift, the clock, the clamps and the walls.
#include "sim/simulation.hpp"
#include "sim/stages.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

bool Simulation::can_coast(int steps) const {
  if (!settings.coast || steps < 1 || !(dt > 0)) return false;
  const int n = model.size();
  if (n == 0) return false;
  const double span = steps * dt;
  // the largest departure from a rigid drift over the span that is still round-off, m
  const double tolerance = kCoastTolerance * scratch_.skin;
  // every clamp moves at one velocity, constant over the span, its particles without spin
  Vec3 v_ref = state.v[0];
  for (size_t c = 0; c < clamps.size(); ++c) {
    const Clamp& k = clamps[c];
    if (!k.external_motion && k.motion.velocity.squaredNorm() > 0 &&
        (k.motion.factor(time) != 1.0 || k.motion.factor(time + span) != 1.0))
      return false;  // still ramping (or not yet started): its velocity changes
    if (c == 0) v_ref = k.state.velocity;
    else if (k.state.velocity != v_ref) return false;
  }
  for (int p = 0; p < n; ++p) {
    const double r = model.radius[p];
    if ((state.v[p] - v_ref).norm() * span > tolerance) return false;
    if (state.w[p].norm() * r * span > tolerance) return false;
    if (state.f[p].norm() * model.inv_mass[p] * span * span > tolerance) return false;
    if (state.t[p].norm() * model.inv_inertia[p] * r * span * span > tolerance) return false;
  }
  // no wall comes within reach of a sphere meanwhile: the spheres' travel and the wall's (the
  // step after a coast checks each sphere's travel since the lists' build against its allowance,
  // as after any step, and rebuilds them if it is past it)
  const double margin_spheres = v_ref.norm() * span + tolerance;
  for (const Wall& w : walls) {
    const double margin = margin_spheres + w.travel_bound(span);
    for (int p = 0; p < n; ++p)
      if (wall_near(w, state.x[p], model.radius[p], margin)) return false;
  }
  return true;
}

bool Simulation::coast(int steps) {
  if (!can_coast(steps)) return false;
  new_breaks.clear();
  for (int k = 0; k < steps; ++k) {
    drive_clamps(clamps, state, time, dt);
    move_walls(walls, time, dt);
    time += dt;
  }
  const int n = model.size();
  for (int p = 0; p < n; ++p)
    for (int k = 0; k < steps; ++k) state.x[p] += dt * state.v[p];
  step_count += steps;
  coasted_steps += steps;
  return true;
}

}  // namespace sim
