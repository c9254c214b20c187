#pragma once
// The axial tension specimen: a dog-bone, as the study machined it (docs/physics.md, "Specimens"):
// a cylindrical neck, circular-arc fillets tangent to it, and stepped ends (shoulders) for the
// grips. The neck is far thinner than the stem, so the dog-bone has its own, finer packing: a
// polar O-grid of constant cell pitch h, a central cell and rings k = 1, 2, ... of 6k cells at
// radius k h, in layers h apart. The neck gets exactly `neck_rings` rings (its outer cell edge
// is the neck radius); each other layer gets as many whole rings as fit inside the profile.
#include <vector>

#include "stem/packing.hpp"

namespace stem {

struct DogboneSpec {
  double neck_diameter = 1.10e-3;      // m
  double neck_length = 6e-3;           // m, the cylindrical part
  double fillet_radius = 1.0e-3;       // m, of the arc tangent to the neck
  double shoulder_diameter = 2.2e-3;   // m, of the stepped ends
  double shoulder_length = 2.0e-3;     // m, each end (the grips hold part of it)
  int neck_rings = 2;                  // resolution: rings across the neck radius
  double radius_fraction = 0.49;       // sphere radius / cell pitch (0.5 = touching)

  double pitch() const { return 0.5 * neck_diameter / (neck_rings + 0.5); }  // m
  double fillet_length() const;  // m, along the axis, of one fillet
  double total_length() const;   // m
  // Outer radius of the solid at axial position x (m; the neck's centre at x = 0).
  double profile_radius(double x) const;
  double volume() const;  // m^3, of the solid of revolution
};

// Throws sim::UserError on a spec that cannot be built.
Packing pack_dogbone(const DogboneSpec& spec);

}  // namespace stem
