// The neighbours' stage of a step: the walls moved, and the pair and wall-candidate lists rebuilt
// when anything has moved by more than the skin allows (Verlet lists with a skin), the contact
// history carried across a rebuild.
#include "sim/simulation.hpp"
#include "sim/stages.hpp"

#include <algorithm>
#include <limits>

#include "sim/parallel.hpp"

namespace sim {

void move_walls(std::vector<Wall>& walls, double time, double dt) {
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

double walls_moved(const std::vector<Wall>& walls) {
  double wmax = 0;
  for (const auto& w : walls) wmax = std::max(wmax, w.moved_since_build());
  return wmax;
}

void rebuild_neighbours(const ParticleModel& model, const ParticleState& state, std::vector<Wall>& walls,
                        PairContacts& contacts, StepScratch& scratch) {
  using SlotOut = StepScratch::SlotOut;
  auto& pairs = contacts.pairs;
  auto& hist = contacts.hist;
  auto& touch = contacts.touch;
  // New pair list; carry the tangential history of pairs that persist (both lists sorted).
  // The last list becomes the spare and the spare the new one: once warmed up, a rebuild
  // reuses their storage and allocates nothing (tests/test_allocation.cpp).
  std::vector<std::pair<int, int>>& old_pairs = scratch.spare_pairs;
  old_pairs.swap(pairs);
  std::vector<Vec3>& old_hist = scratch.spare_hist;
  old_hist.swap(hist);
  std::vector<std::uint8_t>& old_touch = scratch.spare_touch;
  old_touch.swap(touch);
  auto& roll = contacts.roll;
  const bool rolls = contacts.keeps_rolling;
  std::vector<Vec3>& old_roll = scratch.spare_roll;
  old_roll.swap(roll);
  scratch.grid.build(state.x, model.radius, scratch.skin, pairs, &scratch.clearance);
  const size_t np = pairs.size();
  hist.assign(np, Vec3::Zero());
  touch.assign(np, 0);
  if (rolls) roll.assign(np, Vec3::Zero()); else roll.clear();
  const bool carry_roll = rolls && old_roll.size() == old_pairs.size();
  for (size_t a = 0, b = 0; a < np && b < old_pairs.size();) {
    if (pairs[a] == old_pairs[b]) {
      hist[a] = old_hist[b];
      touch[a] = old_touch[b];
      if (carry_roll) roll[a] = old_roll[b];
      ++a; ++b;
    } else if (pairs[a] < old_pairs[b]) {
      ++a;
    } else {
      ++b;
    }
  }
  scratch.pair_force_j.assign(np, Vec3::Zero());
  scratch.pair_torque_i.assign(np, Vec3::Zero());
  scratch.pair_torque_j.assign(np, Vec3::Zero());
  const int n = model.size();
  auto& csr_start = scratch.pair_csr_start;
  auto& csr = scratch.pair_csr;
  csr_start.assign(n + 1, 0);
  for (auto [i, j] : pairs) { ++csr_start[i + 1]; ++csr_start[j + 1]; }
  for (int p = 0; p < n; ++p) csr_start[p + 1] += csr_start[p];
  csr.resize(2 * np);
  std::vector<int>& fill = scratch.csr_fill;
  fill.assign(csr_start.begin(), csr_start.end() - 1);
  for (size_t k = 0; k < np; ++k) {
    csr[fill[pairs[k].first]++] = static_cast<int>(k);
    csr[fill[pairs[k].second]++] = static_cast<int>(k);
  }
  scratch.x_at_build = state.x;
  // Wall candidate lists: particles within the skin of each wall, history kept by particle.
  // A particle that is not a wall's candidate is at least a skin from it; one flying free (its
  // clearance from the other particles more than a skin) is asked again with the larger margin.
  const double skin = scratch.skin, far = NeighborGrid::kClearSkins * skin;
  auto& wall_clear = scratch.wall_clearance;
  wall_clear.assign(n, std::numeric_limits<double>::infinity());
  scratch.spare_slots.resize(walls.size());
  scratch.slot_out.resize(walls.size());
  for (size_t wi = 0; wi < walls.size(); ++wi) {
    Wall& w = walls[wi];
    std::vector<WallContactSlot>& old = scratch.spare_slots[wi];
    old.swap(w.state.slots);
    w.state.slots.clear();
    std::vector<char>& near = scratch.wall_near;
    near.assign(n, 0);
    parallel_for_dynamic(n, kParallelMin, [&](long p) {
      near[p] = wall_near(w, state.x[p], model.radius[p], skin);
      if (near[p]) return;
      const double gap = scratch.clearance[p] > skin && !wall_near(w, state.x[p], model.radius[p], far) ? far : skin;
      wall_clear[p] = std::min(wall_clear[p], gap);
    });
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
    scratch.slot_out[wi].assign(w.state.slots.size(), SlotOut{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
  }
}

}  // namespace sim
