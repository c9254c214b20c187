#include "sim/particles.hpp"

namespace sim {

void ParticleModel::reserve(int n) {
  id.reserve(n); radius.reserve(n); mass.reserve(n); inv_mass.reserve(n);
  inertia.reserve(n); inv_inertia.reserve(n); material.reserve(n); tag.reserve(n);
}

int ParticleModel::add(std::int64_t pid, double r, double density, int mat, std::uint8_t tg) {
  if (!(r > 0)) throw UserError("particle radius must be positive, got " + std::to_string(r));
  const double m = density * 4.0 / 3.0 * kPi * r * r * r;
  const double in = 0.4 * m * r * r;
  id.push_back(pid);
  radius.push_back(r);
  mass.push_back(m);
  inv_mass.push_back(1.0 / m);
  inertia.push_back(in);
  inv_inertia.push_back(1.0 / in);
  material.push_back(mat);
  tag.push_back(tg);
  return size() - 1;
}

void ParticleState::resize(int n) {
  x.assign(n, Vec3::Zero());
  v.assign(n, Vec3::Zero());
  w.assign(n, Vec3::Zero());
  f.assign(n, Vec3::Zero());
  t.assign(n, Vec3::Zero());
}

}  // namespace sim
