#pragma once
// The quality of a cut face, from where bonds broke and which spheres stayed attached
// (docs/section_quality.md defines each metric for comparison with a profilometer).
// Everything is measured in the reference (initial) configuration, so that a free end that
// flew off after the cut is measured where it was: the face is the fracture surface of the
// bonded lattice, not where its pieces landed.
//
// The section plane has a point p0 and unit normal n (toward the free end); u, v span it. Its
// cells are squares of side `cell` (default: the mean sphere diameter). A face is one side's
// spheres: the stubble's face in each column is the highest sphere top, h = (x - p0).n + r; the
// free end's is the lowest sphere bottom, h = (x - p0).n - r.
#include <vector>

#include "sim/types.hpp"

namespace stem {

struct SectionInput {
  std::vector<sim::Vec3> position;  // m, reference (initial) positions
  std::vector<double> radius;       // m
  std::vector<int> side;            // per sphere: -1 the stubble's piece, +1 the free end's, 0 neither (chips)
  std::vector<sim::Vec3> breaks;    // m, midpoints of the broken bonds (reference configuration)
  std::vector<int> break_side;      // per break: -1 touches the stubble's piece, +1 the free end's, 0 neither
  sim::Vec3 plane_point = sim::Vec3::Zero();
  sim::Vec3 plane_normal = sim::Vec3::UnitX();
  double blade_half_thickness = 0;  // m: the blade's faces at h = -+ this
  double cell = 0;                  // m; 0: the mean sphere diameter
  double section_radius = 0;        // m: only columns within this distance of the axis through p0 count (0: all)
};

struct FaceQuality {
  int side = 0;                   // -1 stubble, +1 free end
  int columns = 0;                // cells of the section that hold the face
  double mean_height = 0;         // m, from the cut plane along n
  double rq = 0;                  // m, RMS of the height about its mean
  double peak_to_valley = 0;      // m
  double damage_mean = 0, damage_max = 0;  // m, distance from the cut plane of its broken bonds
  int broken_bonds = 0;
  double torn_fraction = 0;       // of its columns, the face more than a cell from the blade's face
  // the height map: column centres (u, v) and heights, m
  std::vector<double> u, v, height;
};

// Throws sim::UserError on inconsistent input. A face with no sphere has columns = 0.
FaceQuality face_quality(const SectionInput& in, int side);
// The face of a stem that has not parted: no columns, every metric NaN (summary.csv "nan", which
// `stemcut compare` leaves out of its means and findings).
FaceQuality not_measured(int side);

}  // namespace stem
