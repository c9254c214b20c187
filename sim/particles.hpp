#pragma once
// Particles as structure-of-arrays. ParticleModel holds what is constant during a run,
// ParticleState what the integrator changes. Index = position in the arrays; id = the stable
// identity a user sees in the output. The arrays are never re-sorted in this version: the bond
// table, the contact history and the clamps hold indices, so a re-sort (for locality) would have
// to remap all of them.
#include <vector>

#include "sim/types.hpp"

namespace sim {

struct ParticleModel {
  std::vector<std::int64_t> id;
  std::vector<double> radius;       // m
  std::vector<double> mass;         // kg
  std::vector<double> inv_mass;     // 1/kg
  std::vector<double> inertia;      // kg m^2 (solid sphere 2/5 m R^2)
  std::vector<double> inv_inertia;  // 1/(kg m^2)
  std::vector<int> material;        // index into MaterialTable
  std::vector<std::uint8_t> tag;    // user tag (the stem uses it for tissue)

  int size() const { return static_cast<int>(radius.size()); }
  // Adds a solid sphere of the given density; returns its index.
  int add(std::int64_t pid, double r, double density, int mat, std::uint8_t tg);
  // Room for n particles in all, so that n add()s allocate once (not by doubling, whose spare
  // capacity would stay for the whole run).
  void reserve(int n);
  // Holds a particle in place (a clamp): it keeps its mass for contact laws but never moves.
  void fix(int i) { inv_mass[i] = 0; inv_inertia[i] = 0; }
  void fix_translation(int i) { inv_mass[i] = 0; }  // held in place, free to turn
};

struct ParticleState {
  std::vector<Vec3> x;       // position, m
  std::vector<Vec3> v;       // velocity, m/s
  std::vector<Vec3> w;       // angular velocity, rad/s
  std::vector<Vec3> f;       // force, N
  std::vector<Vec3> t;       // torque, N m
  void resize(int n);
};

}  // namespace sim
