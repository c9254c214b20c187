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

// A band of finer spheres across the stem, for a resolved cut face (docs/stem.md, "The refined
// band"): the coarse layers whose cells meet [centre - width/2, centre + width/2] are replaced by
// the dog-bone's polar lattice (a central cell and rings k = 1..rings of 6k cells at radius k h,
// h = R / (rings + 0.5), in layers about h apart that fill the removed layers exactly).
struct BandSpec {
  double width = 0;   // m; 0: no band
  double centre = 0;  // m, x of the band's middle
  int rings = 14;     // polar rings across the stem's radius (h = R / (rings + 0.5))
  double radius_fraction = 0.49;  // sphere radius / h, as the dog-bone's
  // The band's bonds keep the coarse stem's fracture energy (the crack band rule: their softening
  // ratio x the coarse sphere radius / the band's; stem/lattice_transfer.hpp), or, false, break as
  // the given bonds do (brittle when those are): then a crack costs less energy in the band.
  bool match_fracture_energy = true;
  // The spheres on the bonds that join the band to the coarse stem carry the mass that keeps
  // their bond limit at the band's own (sim::Simulation::selective_mass_scaling), or, false,
  // their true mass: the joins then set the stable step (docs/stem.md, "The join's mass").
  bool join_mass_scaled = true;
  bool present() const { return width > 0; }
};

struct CylinderSpec {
  double diameter = 6e-3;           // m
  double length = 100e-3;           // m; the axis is x, centred at the origin
  double layer_pitch = 1.02e-3;     // m; layers = round(length / pitch)
  std::vector<int> rings = {6, 10}; // cells per ring around the central cell
  double particle_radius = 0.5e-3;  // m
  BandSpec band;
};

struct SphereSite {
  sim::Vec3 x;
  double radius;
  Tissue tissue;
  int layer, ring;  // ring 0 = the central cell (of the band's polar lattice, in a band site)
  bool band = false;  // one of the refined band's spheres
};

struct Packing {
  std::vector<SphereSite> sites;
  int layers = 0;
  int per_layer = 0;
  double cell_area = 0;               // m^2, cross-section cell
  std::vector<double> ring_outer;     // outer radius of each ring (central cell first), m
  std::vector<double> ring_centroid;  // centroid radius of each ring's cells, m
  double layer_thickness = 0;         // m
  // the refined band, if any: its extent along x (whole coarse layers), the polar pitch h, the
  // axial pitch of its layers, and its sphere radius (m)
  double band_lo = 0, band_hi = 0, band_pitch = 0, band_layer_pitch = 0, band_radius = 0;
  int band_layers = 0, band_per_layer = 0;
  bool has_band() const { return band_layers > 0; }
  double sphere_volume() const;       // m^3, sum over spheres
};

// Equal-area O-grid: a central disk cell and rings of annular-sector cells, with the refined
// band of spec.band if it has one. Throws sim::UserError on a spec that cannot be meshed
// (non-positive sizes, overlapping spheres, a band outside the stem or coarser than the stem).
Packing pack_cylinder(const CylinderSpec& spec);

// Appends `layers` layers of the polar lattice (a central cell and rings k = 1..rings of 6k cells
// at radius k pitch; spheres of `radius`), the first centred at x_lo + layer_pitch / 2. A site
// inside pith_edge is pith, one at or beyond phloem_edge phloem, the rest xylem.
void add_polar_layers(Packing& p, double x_lo, int layers, double layer_pitch, double pitch, int rings,
                      double radius, double pith_edge, double phloem_edge, bool band);

}  // namespace stem
