// The neighbours' stage of a step: the walls moved, and the pair and wall-candidate lists rebuilt
// when anything has moved by more than the skin allows (Verlet lists with a skin), the contact
// history carried across a rebuild.
#include "sim/simulation.hpp"

#include <algorithm>

#include "sim/parallel.hpp"

namespace sim {

void Simulation::move_walls() {
  const double t_mid = time + 0.5 * dt;
  for (auto& w : walls) {
    if (!w.external_motion) {
      const double f = w.motion.factor(t_mid);
      w.state.velocity = f * w.motion.velocity;
      w.state.angular_velocity = f * w.motion.angular;
    }
    w.state.origin += w.state.velocity * dt;
    w.state.displacement += w.state.velocity * dt;
    const double wn = w.state.angular_velocity.norm();
    if (wn > 0)
      w.state.orientation = (Quat(Eigen::AngleAxisd(wn * dt, w.state.angular_velocity / wn)) * w.state.orientation).normalized();
  }
}

void Simulation::maybe_rebuild(double dmax) {
  double wmax = 0;
  for (const auto& w : walls) wmax = std::max(wmax, w.moved_since_build());
  if (2 * dmax >= skin_ || dmax + wmax >= skin_) rebuild();
}

void Simulation::rebuild() {
  ++rebuild_count;
  // New pair list; carry the tangential history of pairs that persist (both lists sorted).
  // The last list becomes the spare and the spare the new one: once warmed up, a rebuild
  // reuses their storage and allocates nothing (tests/test_allocation.cpp).
  std::vector<std::pair<int, int>>& old_pairs = spare_pairs_;
  old_pairs.swap(pairs_);
  std::vector<Vec3>& old_hist = spare_hist_;
  old_hist.swap(pair_hist_);
  std::vector<std::uint8_t>& old_touch = spare_touch_;
  old_touch.swap(pair_touch_);
  grid_.build(state.x, model.radius, skin_, pairs_);
  const size_t np = pairs_.size();
  pair_hist_.assign(np, Vec3::Zero());
  pair_touch_.assign(np, 0);
  for (size_t a = 0, b = 0; a < np && b < old_pairs.size();) {
    if (pairs_[a] == old_pairs[b]) {
      pair_hist_[a] = old_hist[b];
      pair_touch_[a] = old_touch[b];
      ++a; ++b;
    } else if (pairs_[a] < old_pairs[b]) {
      ++a;
    } else {
      ++b;
    }
  }
  pair_force_j_.assign(np, Vec3::Zero());
  pair_torque_i_.assign(np, Vec3::Zero());
  pair_torque_j_.assign(np, Vec3::Zero());
  const int n = model.size();
  pair_csr_start_.assign(n + 1, 0);
  for (auto [i, j] : pairs_) { ++pair_csr_start_[i + 1]; ++pair_csr_start_[j + 1]; }
  for (int p = 0; p < n; ++p) pair_csr_start_[p + 1] += pair_csr_start_[p];
  pair_csr_.resize(2 * np);
  std::vector<int>& fill = csr_fill_;
  fill.assign(pair_csr_start_.begin(), pair_csr_start_.end() - 1);
  for (size_t k = 0; k < np; ++k) {
    pair_csr_[fill[pairs_[k].first]++] = static_cast<int>(k);
    pair_csr_[fill[pairs_[k].second]++] = static_cast<int>(k);
  }
  x_at_build_ = state.x;
  // Wall candidate lists: particles within the skin of each wall, history kept by particle.
  spare_slots_.resize(walls.size());
  for (size_t wi = 0; wi < walls.size(); ++wi) {
    Wall& w = walls[wi];
    std::vector<WallContactSlot>& old = spare_slots_[wi];
    old.swap(w.state.slots);
    w.state.slots.clear();
    std::vector<char>& near = wall_near_;
    near.assign(n, 0);
    parallel_for_dynamic(n, kParallelMin, [&](long p) { near[p] = wall_near(w, state.x[p], model.radius[p], skin_); });
    size_t b = 0;
    for (int p = 0; p < n; ++p) {
      if (!near[p]) continue;
      WallContactSlot s;
      s.particle = p;
      while (b < old.size() && old[b].particle < p) ++b;
      if (b < old.size() && old[b].particle == p) s = old[b];
      w.state.slots.push_back(s);
    }
    w.state.origin_at_build = w.state.origin;
    w.state.orientation_at_build = w.state.orientation;
    slot_out_[wi].assign(w.state.slots.size(), SlotOut{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
  }
}

}  // namespace sim
