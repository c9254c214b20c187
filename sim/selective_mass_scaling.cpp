// Selective mass scaling (docs/engine.md, "Selective mass scaling"): the listed particles whose
// own bond limit sqrt(m / sum k) (or sqrt(I / sum k_rot)) lies below the smallest limit of the
// particles not listed get their mass and moment of inertia times s = (target / limit)^2, which
// raises their limit to the target exactly (both limits scale with sqrt(s)). It is the variable
// mass scaling of explicit finite elements (Abaqus/Explicit's "scale to a target time increment",
// LS-DYNA's DT2MS), with the target the rest of the model's own: the stable step is then the
// rest's, and only the listed particles carry more inertia than they have.
#include <cmath>
#include <cstdio>

#include "sim/simulation.hpp"

namespace sim {

void Simulation::apply_selective_mass_scaling() {
  if (!selective_factor_.empty()) return;  // applied by an earlier prepare(): once only
  selective_report_ = {};
  if (selective_mass_scaling.empty()) return;
  const int n = model.size();
  std::vector<char> listed(n, 0), clamped(n, 0);
  for (int p : selective_mass_scaling) {
    if (p < 0 || p >= n) throw UserError("selective mass scaling: particle index " + std::to_string(p) + " out of range");
    listed[p] = 1;
  }
  for (const auto& c : clamps)
    for (int p : c.particles) clamped[p] = 1;
  const ParticleStepLimits l = particle_step_limits();
  SelectiveScalingReport& r = selective_report_;
  r.target = r.listed_limit = 1e300;
  for (int p = 0; p < n; ++p) {
    r.listed += listed[p];
    if (listed[p]) r.listed_limit = std::min(r.listed_limit, l.of(p));
    else r.target = std::min(r.target, l.of(p));
    r.total_mass += true_mass(p);
  }
  if (!(r.target < 1e299)) return;  // no particle outside the list has a bond: nothing to match
  std::vector<double> factor(n, 1.0);
  for (int p = 0; p < n; ++p) {
    if (!listed[p] || clamped[p] || !(l.of(p) < r.target)) continue;
    const double s = (r.target / l.of(p)) * (r.target / l.of(p));
    factor[p] = s;
    r.added_mass += (s - 1) * true_mass(p);
    r.max_factor = std::max(r.max_factor, s);
    ++r.scaled;
  }
  if (r.scaled == 0) return;
  // the bonds' dampers keep their ratios: c = 2 zeta sqrt(k m*) (sim/bonds.cpp, set_damping), so
  // each grows by sqrt(m*_new / m*_old), and likewise with I* for the twist and bending dampers
  auto reduced = [](double a, double b) { return a * b / (a + b); };
  if (!bond_model.c_n.empty())
    for (int b = 0; b < bond_model.size(); ++b) {
      const int i = bond_model.i[b], j = bond_model.j[b];
      if (factor[i] == 1 && factor[j] == 1) continue;
      const double mi = model.mass[i], mj = model.mass[j], Ii = model.inertia[i], Ij = model.inertia[j];
      const double tr = std::sqrt(reduced(mi * factor[i], mj * factor[j]) / reduced(mi, mj));
      const double ro = std::sqrt(reduced(Ii * factor[i], Ij * factor[j]) / reduced(Ii, Ij));
      bond_model.c_n[b] = static_cast<float>(bond_model.c_n[b] * tr);
      bond_model.c_t[b] = static_cast<float>(bond_model.c_t[b] * tr);
      bond_model.c_tw[b] = static_cast<float>(bond_model.c_tw[b] * ro);
      bond_model.c_b[b] = static_cast<float>(bond_model.c_b[b] * ro);
    }
  for (int p = 0; p < n; ++p) {
    if (factor[p] == 1) continue;
    model.mass[p] *= factor[p];
    model.inertia[p] *= factor[p];
    model.inv_mass[p] /= factor[p];
    model.inv_inertia[p] /= factor[p];
  }
  selective_factor_ = std::move(factor);
}

std::string SelectiveScalingReport::describe() const {
  if (listed == 0) return "";
  char line[400];
  if (scaled == 0)
    std::snprintf(line, sizeof line,
                  "selective mass scaling: none of the %d listed particles needed it (their smallest bond limit "
                  "%.3g s, the rest's %.3g s)", listed, listed_limit, target);
  else
    std::snprintf(line, sizeof line,
                  "selective mass scaling: %d of %d listed particles, mass and inertia x 1 to %.3g, +%.3g mg (%.3g %% "
                  "of the model's %.4g g); their smallest bond limit %.3g s raised to the rest's %.3g s (x %.3g)",
                  scaled, listed, max_factor, added_mass * 1e6, 100 * added_mass / total_mass, total_mass * 1e3,
                  listed_limit, target, target / listed_limit);
  return line;
}

}  // namespace sim
