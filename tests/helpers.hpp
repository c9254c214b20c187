#pragma once
// Small builders shared by the physics tests.
#include <functional>
#include <vector>

#include "sim/simulation.hpp"

namespace testing {

// A simulation with one material "cks" (id 0) and "steel" (id 1), pair coefficients as given.
inline void two_materials(sim::Simulation& s, double e, double mu, double mur) {
  const int a = s.materials.add({"cks", 1014.0, 6.46e9, 0.4});
  const int b = s.materials.add({"steel", 7850.0, 2.054e11, 0.3});
  s.materials.set_pair(a, a, {e, mu, mur});
  s.materials.set_pair(a, b, {e, mu, mur});
}

inline int add_sphere(sim::Simulation& s, double r, const sim::Vec3& x, double density = 1014.0) {
  const int i = s.model.add(s.model.size(), r, density, 0, 0);
  s.state.x.push_back(x);
  s.state.v.push_back(sim::Vec3::Zero());
  s.state.w.push_back(sim::Vec3::Zero());
  s.state.f.push_back(sim::Vec3::Zero());
  s.state.t.push_back(sim::Vec3::Zero());
  return i;
}

// A cubic block of n x n x n spheres of radius r, `pitch` apart from `corner` on, each bonded to
// its face neighbours (a stiff, strong bond: the block moves as one). Returns the first index.
inline int add_bonded_block(sim::Simulation& s, int n, double r, double pitch, const sim::Vec3& corner) {
  const int first = s.model.size();
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) add_sphere(s, r, corner + sim::Vec3(x * pitch, y * pitch, z * pitch));
  for (int a = first; a < s.model.size(); ++a)
    for (int b = a + 1; b < s.model.size(); ++b)
      if ((s.state.x[a] - s.state.x[b]).norm() < 1.1 * pitch) s.bond_model.add(a, b, {1e13, 4e12, 1e12, 1e12, r});
  return first;
}

inline sim::Wall plane_wall(const sim::Vec3& point, const sim::Vec3& normal, int material = 1) {
  sim::Wall w;
  w.name = "plane";
  w.kind = sim::WallKind::plane;
  w.material = material;
  w.state.origin = point;
  w.normal_local = normal.normalized();
  return w;
}

// Two 0.5 mm spheres `length` apart along x and one bond between them, sphere 1 moved along x
// at an imposed speed each step (the pulled-bond tests: softening, rate of loading). `configure`
// sets the bond model's laws before its state is made.
struct PulledBond {
  sim::ParticleModel pm;
  sim::ParticleState ps;
  sim::BondModel bm;
  sim::BondState bs;
  std::vector<sim::BondBreakEvent> ev;
  double rest_length, time_step;  // m, s (names apart from the tests' own constants)
  long k = 0;
  PulledBond(const sim::BondParams& p, double length, double dt, const std::function<void(sim::BondModel&)>& configure = {})
      : rest_length(length), time_step(dt) {
    pm.add(0, 0.5e-3, 1000, 0, 0);
    pm.add(1, 0.5e-3, 1000, 0, 0);
    ps.resize(2);
    ps.x[1] = {length, 0, 0};
    bm.add(0, 1, p);
    bm.build_csr(2);
    if (configure) configure(bm);
    bs.init(bm, ps);
  }
  double opening() const { return (ps.x[1] - ps.x[0]).norm() - rest_length; }
  double force() const { return -bs.force_j[0].dot(sim::Vec3::UnitX()); }  // tension positive (on j: -x)
  // One step at speed v (m/s); true when the bond broke in it.
  bool step(double v) {
    ps.v[1] = {v, 0, 0};
    ps.x[1] += ps.v[1] * time_step;
    ev.clear();
    ++k;
    sim::update_bonds(bm, bs, ps, time_step, k, k * time_step, pm, ev);
    return !ev.empty();
  }
};

}  // namespace testing
