#pragma once
// Stem geometry: a cylinder packed with one sphere at the centroid of each cell of a
// structured O-grid mesh of the cylinder, as the source study built its model
// (docs/stem.md: the cell layout, the counts, and why).
#include <vector>

#include "sim/types.hpp"

namespace stem {

// The particle tag of each tissue (stem/tissue.hpp): the outer ring is the phloem, the central
// cell of the stem's O-grid the pith, the rest the xylem.
enum Tissue : std::uint8_t { xylem = 0, phloem = 1, pith = 2 };

struct CylinderSpec {
  double diameter = 6e-3;           // m
  double length = 100e-3;           // m; the axis is x, centred at the origin
  double layer_pitch = 1.02e-3;     // m; layers = round(length / pitch)
  std::vector<int> rings = {6, 10}; // cells per ring around the central cell
  double particle_radius = 0.5e-3;  // m
};

struct SphereSite {
  sim::Vec3 x;
  double radius;
  Tissue tissue;
  int layer, ring;  // ring 0 = the central cell
};

struct Packing {
  std::vector<SphereSite> sites;
  int layers = 0;
  int per_layer = 0;
  double cell_area = 0;               // m^2, cross-section cell
  std::vector<double> ring_outer;     // outer radius of each ring (central cell first), m
  std::vector<double> ring_centroid;  // centroid radius of each ring's cells, m
  double layer_thickness = 0;         // m
  double sphere_volume() const;       // m^3, sum over spheres
};

// Equal-area O-grid: a central disk cell and rings of annular-sector cells. Throws
// sim::UserError on a spec that cannot be meshed (non-positive sizes, overlapping spheres).
Packing pack_cylinder(const CylinderSpec& spec);

}  // namespace stem
