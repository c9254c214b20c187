#include "stem/dogbone.hpp"

#include <cmath>
#include <string>

namespace stem {

using sim::kPi;
using sim::UserError;

double DogboneSpec::fillet_length() const {
  // The arc r = r_n + rho - sqrt(rho^2 - u^2) meets the shoulder radius at
  // u = sqrt(rho^2 - (rho - dR)^2); a fillet smaller than the step ends in a flat shoulder face.
  const double dR = 0.5 * (shoulder_diameter - neck_diameter);
  if (fillet_radius <= dR) return fillet_radius;
  return std::sqrt(fillet_radius * fillet_radius - (fillet_radius - dR) * (fillet_radius - dR));
}

double DogboneSpec::total_length() const { return neck_length + 2 * (fillet_length() + shoulder_length); }

double DogboneSpec::profile_radius(double x) const {
  const double rn = 0.5 * neck_diameter, rs = 0.5 * shoulder_diameter;
  const double u = std::abs(x) - 0.5 * neck_length;
  if (u <= 0) return rn;
  if (u >= fillet_length()) return rs;
  const double rho = fillet_radius;
  return std::min(rs, rn + rho - std::sqrt(std::max(0.0, rho * rho - u * u)));
}

double DogboneSpec::volume() const {
  const int n = 4000;  // midpoint rule; the profile is smooth but for the shoulder corner
  const double L = total_length(), dx = L / n;
  double v = 0;
  for (int k = 0; k < n; ++k) {
    const double r = profile_radius(-0.5 * L + (k + 0.5) * dx);
    v += kPi * r * r * dx;
  }
  return v;
}

Packing pack_dogbone(const DogboneSpec& d) {
  if (!(d.neck_diameter > 0)) throw UserError("dog-bone neck diameter must be positive");
  if (!(d.shoulder_diameter > d.neck_diameter))
    throw UserError("dog-bone shoulder diameter must exceed the neck diameter");
  if (!(d.neck_length > 0) || !(d.shoulder_length > 0) || !(d.fillet_radius > 0))
    throw UserError("dog-bone neck length, shoulder length and fillet radius must be positive");
  if (d.neck_rings < 1 || d.neck_rings > 20) throw UserError("dog-bone neck_rings must be 1..20");
  if (!(d.radius_fraction > 0 && d.radius_fraction <= 0.5))
    throw UserError("dog-bone radius_fraction must be in (0, 0.5]: spheres must not overlap");
  const double h = d.pitch();
  Packing p;
  p.layer_thickness = h;
  p.layers = std::max(1, static_cast<int>(std::lround(d.total_length() / h)));
  const double L = p.layers * h;
  const double r = d.radius_fraction * h;
  p.cell_area = kPi * h * h / 3;  // ring cells: 2 pi k h^2 / 6k
  p.per_layer = 1 + 3 * d.neck_rings * (d.neck_rings + 1);  // in the neck
  for (int k = 0; k <= d.neck_rings; ++k) {
    p.ring_outer.push_back((k + 0.5) * h);
    p.ring_centroid.push_back(k * h);
  }
  for (int layer = 0; layer < p.layers; ++layer) {
    const double x = -0.5 * L + (layer + 0.5) * h;
    // whole rings inside the profile: outer cell edge (n + 0.5) h <= R(x)
    const int n = std::max(0, static_cast<int>(std::floor(d.profile_radius(x) / h - 0.5 + 1e-9)));
    // all xylem: a 1.1 mm neck is machined out of the wood, bark and pith are gone
    p.sites.push_back({sim::Vec3(x, 0, 0), r, xylem, layer, 0});
    for (int k = 1; k <= n; ++k)
      for (int j = 0; j < 6 * k; ++j) {
        const double a = 2 * kPi * j / (6 * k);
        p.sites.push_back({sim::Vec3(x, k * h * std::cos(a), k * h * std::sin(a)), r, xylem,
                           layer, k});
      }
  }
  return p;
}

}  // namespace stem
