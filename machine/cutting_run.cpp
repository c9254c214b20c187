#include "machine/cutting_run.hpp"

#include <algorithm>
#include <cmath>

#include "machine/coupling.hpp"
#include "stem/packing.hpp"

namespace machine {

CuttingResult run_cutting(const CuttingSetup& S, const std::function<void(const CuttingSample&)>& on_sample) {
  if (!S.cutter_mesh) throw sim::UserError("cutting run: no cutter mesh");
  if (!(S.bond.kn > 0) || !(S.bond.ks > 0) || !(S.bond.sigma_max > 0) || !(S.bond.tau_max > 0) || !(S.bond.disk > 0))
    throw sim::UserError("cutting run: the bond parameters (k_n, k_s, sigma_max, tau_max, disk) must all be > 0");
  const double L = S.geometry.length, r_s = 0.5 * S.geometry.diameter;
  if (!(S.clamp_length > 0 && S.clamp_length < S.cut_position + 0.5 * L))
    throw sim::UserError("cutting run: the clamp (clamp_length) must end below the cut plane (cut_position)");
  sim::Simulation s;
  s.settings = S.solver;
  s.settings.gravity.setZero();  // the stem's weight is carried by the clamp; it is negligible here
  stem::build_cylinder_specimen(s, S.geometry, S.materials, S.bond);
  // the clamp: every sphere of the stubble end, riding with the carriage
  sim::Clamp clamp;
  clamp.name = "fixture";
  for (int p = 0; p < s.model.size(); ++p)
    if (s.state.x[p].x() < -0.5 * L + S.clamp_length) clamp.particles.push_back(p);
  const int ci = s.add_clamp(clamp);
  // the cutter: where the placement puts it
  BenchSpec b = S.bench;
  b.cutter_axis = sim::Vec3(S.flat_face_to_stubble ? 1.0 : -1.0, 0, 0);
  b.feed_direction = sim::Vec3::UnitY();
  double R = 0;
  for (const auto& v : S.cutter_mesh->vertices()) R = std::max(R, std::hypot(v.x(), v.y()));
  b.cutter_radius = R;
  b.cutter_centre = sim::Vec3(S.cut_position, R * std::cos(S.radial_angle) + r_s + S.approach_gap,
                              -R * std::sin(S.radial_angle));
  sim::Wall w;
  w.name = "cutter";
  w.kind = sim::WallKind::mesh;
  w.material = 1;
  w.mesh = S.cutter_mesh;
  w.origin = b.cutter_centre;
  w.orientation = sim::Quat::FromTwoVectors(sim::Vec3::UnitZ(), b.cutter_axis);
  w.external_motion = true;
  const int wi = s.add_wall(std::move(w));
  // the rig's carriage is at its feed speed before the stem reaches the cutter: so are the
  // carriage, its drive and the stem here, from the start
  b.feed_ramp = 0;
  for (auto& v : s.state.v) v = b.feed_speed * b.feed_direction;
  s.prepare();
  Bench bench(b);
  bench.set_cutter_speed(S.cutter_speed * 2 * sim::kPi / 60);
  bench.set_carriage_speed(b.feed_speed);
  BenchCoupling coupling(bench, s, wi, ci);
  CuttingResult res;
  res.substeps = coupling.substeps();
  res.dem_dt = s.dt;
  res.particles = s.model.size();
  res.initial_bonds = static_cast<long>(s.bonds.intact.size());
  const double max_travel = S.max_travel > 0 ? S.max_travel : S.geometry.diameter + S.approach_gap + 2e-3;
  res.min_cutter_rpm = 1e300;
  double next_record = 0;
  const long initial = res.initial_bonds;
  while (true) {
    coupling.advance();
    const BenchSignals& g = bench.signals();
    res.min_cutter_rpm = std::min(res.min_cutter_rpm, g.cutter_omega * 60 / (2 * sim::kPi));
    if (g.sensor_force > res.peak_force) {
      res.peak_force = g.sensor_force;
      res.travel_at_peak = g.carriage_position;
    }
    const bool done = g.carriage_position >= max_travel;
    if (g.time >= next_record || done) {
      const long intact = initial - static_cast<long>(s.total_breaks);
      CuttingSample c{g.time,         g.carriage_position, g.sensor_force, g.cutter_omega * 60 / (2 * sim::kPi),
                      g.motor_torque, g.belt_force,        g.carriage_speed,
                      -coupling.cutter_load().force.dot(b.feed_direction), intact};
      res.samples.push_back(c);
      if (on_sample) on_sample(c);
      next_record += S.record_interval;
    }
    if (done) break;
  }
  res.broken_bonds = static_cast<long>(s.total_breaks);
  return res;
}

}  // namespace machine
