#pragma once
// The pieces a cut leaves: when the free end is off (full separation), and the two faces of
// the cut measured on those pieces (stem/section_quality.hpp).
#include <vector>

#include "sim/simulation.hpp"
#include "stem/section_quality.hpp"

namespace machine {

// The free end is off when no sphere that started beyond `beyond_x` (the blade's far face) is
// bonded, directly or through others, to a clamped sphere.
class SeparationWatch {
 public:
  SeparationWatch(const sim::Simulation& s, const std::vector<int>& clamped, double beyond_x);
  bool separated() const;

 private:
  const sim::Simulation& s_;
  std::vector<int> clamped_, free_;
};

struct CutFaces {
  stem::FaceQuality stubble, free_end;
};

// The stubble's piece is the one bonded to `clamped_particle`; the free end's, the piece holding
// most of the spheres that started beyond the blade (x0 > cut_x + half_thickness). Both are
// measured in the reference configuration `x0`, with the bonds in `broken` (indices, in order),
// in columns of side `cell` (m; 0: the mean sphere diameter, stem::SectionInput::cell).
CutFaces measure_faces(const sim::Simulation& s, const std::vector<sim::Vec3>& x0, int clamped_particle,
                       const std::vector<int>& broken, double cut_x, const sim::Vec3& normal_to_free_end,
                       double half_thickness, double cell = 0);

}  // namespace machine
