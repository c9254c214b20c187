#include "stem/packing.hpp"

#include <cmath>
#include <string>

namespace stem {

using sim::kPi;
using sim::UserError;

double Packing::sphere_volume() const {
  double v = 0;
  for (const auto& s : sites) v += 4.0 / 3.0 * kPi * s.radius * s.radius * s.radius;
  return v;
}

Packing pack_cylinder(const CylinderSpec& spec) {
  if (!(spec.diameter > 0)) throw UserError("stem diameter must be positive");
  if (!(spec.length > 0)) throw UserError("stem length must be positive");
  if (!(spec.layer_pitch > 0)) throw UserError("stem layer pitch must be positive");
  if (!(spec.particle_radius > 0)) throw UserError("particle radius must be positive");
  Packing p;
  p.layers = std::max(1, static_cast<int>(std::lround(spec.length / spec.layer_pitch)));
  p.layer_thickness = spec.length / p.layers;
  int cells = 1;
  for (int c : spec.rings) {
    if (c < 3) throw UserError("each O-grid ring needs at least 3 cells, got " + std::to_string(c));
    cells += c;
  }
  p.per_layer = cells;
  const double R = 0.5 * spec.diameter;
  // Equal-area cells: a = pi R^2 / cells. Central disk r0 = sqrt(a / pi); ring k ends at
  // r_k = sqrt(r_{k-1}^2 + c_k a / pi).
  p.cell_area = kPi * R * R / cells;
  double r_in = std::sqrt(p.cell_area / kPi);
  p.ring_outer.push_back(r_in);
  p.ring_centroid.push_back(0.0);
  for (int c : spec.rings) {
    const double r_out = std::sqrt(r_in * r_in + c * p.cell_area / kPi);
    // Centroid radius of an annular sector of half-angle alpha:
    // (2/3) (r_o^3 - r_i^3) / (r_o^2 - r_i^2) * sin(alpha) / alpha
    const double alpha = kPi / c;
    const double rc = 2.0 / 3.0 * (std::pow(r_out, 3) - std::pow(r_in, 3)) /
                      (r_out * r_out - r_in * r_in) * std::sin(alpha) / alpha;
    p.ring_outer.push_back(r_out);
    p.ring_centroid.push_back(rc);
    r_in = r_out;
  }
  for (int L = 0; L < p.layers; ++L) {
    const double x = -0.5 * spec.length + (L + 0.5) * p.layer_thickness;
    p.sites.push_back({sim::Vec3(x, 0, 0), spec.particle_radius, pith, L, 0});  // the central cell
    for (size_t k = 0; k < spec.rings.size(); ++k) {
      const int c = spec.rings[k];
      const double rc = p.ring_centroid[k + 1];
      // the outermost ring is the phloem (bark); the rest is the xylem core
      const Tissue t = k + 1 == spec.rings.size() ? phloem : xylem;
      for (int j = 0; j < c; ++j) {
        const double a = 2 * kPi * j / c;
        p.sites.push_back({sim::Vec3(x, rc * std::cos(a), rc * std::sin(a)), spec.particle_radius, t, L,
                           static_cast<int>(k + 1)});
      }
    }
  }
  // Spheres must not overlap at the start: a bonded packing begins stress-free.
  double dmin = p.layer_thickness;
  for (size_t k = 1; k < p.ring_centroid.size(); ++k) {
    const double rc = p.ring_centroid[k], c = spec.rings[k - 1];
    dmin = std::min(dmin, 2 * rc * std::sin(kPi / c));
    dmin = std::min(dmin, rc - p.ring_centroid[k - 1]);
  }
  if (2 * spec.particle_radius > dmin * (1 + 1e-12))
    throw UserError("particle radius " + std::to_string(spec.particle_radius * 1e3) +
                    " mm makes neighbouring spheres overlap (the closest cell centroids are " +
                    std::to_string(dmin * 1e3) + " mm apart)");
  return p;
}

}  // namespace stem
