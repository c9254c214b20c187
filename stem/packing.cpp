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

void add_polar_layers(Packing& p, double x_lo, int layers, double layer_pitch, double pitch, int rings,
                      double radius, double pith_edge, double phloem_edge, bool band) {
  for (int m = 0; m < layers; ++m) {
    const double x = x_lo + (m + 0.5) * layer_pitch;
    for (int k = 0; k <= rings; ++k) {
      const double rho = k * pitch;
      const Tissue t = rho < pith_edge ? pith : rho >= phloem_edge ? phloem : xylem;
      const int n = k == 0 ? 1 : 6 * k;
      for (int j = 0; j < n; ++j) {
        const double a = 2 * kPi * j / n;
        p.sites.push_back({sim::Vec3(x, rho * std::cos(a), rho * std::sin(a)), radius, t, m, k, band});
      }
    }
  }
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
  // the refined band: the coarse layers whose cells meet it give way to it
  const BandSpec& band = spec.band;
  int band_first = p.layers, band_last = -1;  // coarse layers replaced
  if (band.present()) {
    const double lo = band.centre - 0.5 * band.width, hi = band.centre + 0.5 * band.width;
    if (!(lo > -0.5 * spec.length && hi < 0.5 * spec.length))
      throw UserError("the refined band (x " + std::to_string(lo * 1e3) + " to " + std::to_string(hi * 1e3) +
                      " mm) must lie inside the stem (x -+" + std::to_string(0.5 * spec.length * 1e3) + " mm)");
    if (band.rings < 2 || band.rings > 60) throw UserError("the refined band's rings must be 2..60");
    if (!(band.radius_fraction > 0 && band.radius_fraction <= 0.5))
      throw UserError("the refined band's radius fraction must be in (0, 0.5]: spheres must not overlap");
    for (int L = 0; L < p.layers; ++L) {
      const double a = -0.5 * spec.length + L * p.layer_thickness, b = a + p.layer_thickness;
      if (b > lo && a < hi) { band_first = std::min(band_first, L); band_last = L; }
    }
    if (band_first < 1 || band_last > p.layers - 2)
      throw UserError("the refined band (x " + std::to_string(lo * 1e3) + " to " + std::to_string(hi * 1e3) +
                      " mm) must leave at least one coarse layer of the stem at each end");
    p.band_lo = -0.5 * spec.length + band_first * p.layer_thickness;
    p.band_hi = -0.5 * spec.length + (band_last + 1) * p.layer_thickness;
    p.band_pitch = R / (band.rings + 0.5);
    p.band_layers = std::max(1, static_cast<int>(std::lround((p.band_hi - p.band_lo) / p.band_pitch)));
    p.band_layer_pitch = (p.band_hi - p.band_lo) / p.band_layers;
    p.band_radius = band.radius_fraction * std::min(p.band_pitch, p.band_layer_pitch);
    p.band_per_layer = 1 + 3 * band.rings * (band.rings + 1);
    if (!(p.band_radius < spec.particle_radius) || !(p.band_layer_pitch < p.layer_thickness))
      throw UserError("the refined band (" + std::to_string(band.rings) + " rings: spheres of " +
                      std::to_string(p.band_radius * 1e3) + " mm) must be finer than the stem's " +
                      std::to_string(spec.particle_radius * 1e3) + " mm spheres");
  }
  // the band's tissues follow the coarse rings: the pith inside the central cell's radius, the
  // phloem from the outermost ring's inner edge on
  const double pith_edge = p.ring_outer.front();
  const double phloem_edge = p.ring_outer.size() >= 2 ? p.ring_outer[p.ring_outer.size() - 2] : 1e300;  // no ring: no phloem
  auto add_band = [&]() {
    add_polar_layers(p, p.band_lo, p.band_layers, p.band_layer_pitch, p.band_pitch, band.rings, p.band_radius,
                     pith_edge, phloem_edge, true);
  };
  for (int L = 0; L < p.layers; ++L) {
    if (L == band_first) add_band();
    if (L >= band_first && L <= band_last) continue;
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
  if (p.has_band()) p.layers -= band_last - band_first + 1;  // the coarse layers that are left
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
