#include "machine/fixture_clamp.hpp"

#include <algorithm>
#include <cmath>

namespace machine {

FixtureClamp make_fixture_clamp(const CuttingSetup& S, const sim::Simulation& s, const stem::SpecimenInfo& specimen) {
  const double L = S.geometry.length;
  const double coarse = S.geometry.particle_radius;
  FixtureClamp f;
  sim::Clamp& clamp = f.clamp;
  clamp.name = "fixture";
  clamp.stiffness = S.clamp_stiffness;
  clamp.lock_rotation = S.clamp_locks_rotation;
  double outer = 0;  // the outermost sphere centre's distance from the axis
  for (int p = 0; p < s.model.size(); ++p) outer = std::max(outer, std::hypot(s.state.x[p].y(), s.state.x[p].z()));
  auto gripped = [&](int p) {  // gripping the surface only: the spheres within one radius of the outermost ring
    return !S.clamp_surface_only || std::hypot(s.state.x[p].y(), s.state.x[p].z()) >= outer - s.model.radius[p];
  };
  for (int p = 0; p < s.model.size(); ++p)
    if (s.state.x[p].x() < -0.5 * L + S.clamp_length && gripped(p)) clamp.particles.push_back(p);
  f.stubble_held = clamp.particles;
  // held on both sides of the cut: the free end's tip too, in the same fixture
  if (S.top_clamp_length > 0)
    for (int p = 0; p < s.model.size(); ++p)
      if (s.state.x[p].x() > 0.5 * L - S.top_clamp_length && gripped(p)) clamp.particles.push_back(p);
  const size_t n_stubble = f.stubble_held.size();
  for (size_t k = 0; k < clamp.particles.size(); ++k) {
    const int p = clamp.particles[k];
    const double r = s.model.radius[p];
    const bool band = r < 0.99 * coarse;  // the band's spheres are the only smaller ones
    if (band && k < n_stubble) ++f.band_spheres_held;
    if (S.clamp_stiffness > 0) {
      const double share = std::pow(r / coarse, 3) * (band ? specimen.band_fill : 1.0);
      clamp.spring_share.push_back(share);
      f.pad_stiffness += S.clamp_stiffness * share;
      if (band) f.band_pad_stiffness += S.clamp_stiffness * share;
    }
  }
  return f;
}

}  // namespace machine
