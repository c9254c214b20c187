#pragma once
// The bench's fixture as a sim::Clamp (docs/machine.md, "The fixture"): the jaws hold every
// sphere of the stubble end below x = -length/2 + clamp_length (the outer ring only with
// clamp_surface_only), and the free end's tip too when the stem is held on both sides.
// Rigid jaws hold each sphere in place, whatever its size. Compliant pads
// (clamp_stiffness > 0) have a stiffness per unit of held volume: a sphere of the stem's given
// radius gets clamp_stiffness, and a refined band's sphere in the jaws the share of the stem's
// volume it stands for, (r / particle_radius)^3 x the band's fill (stem::SpecimenInfo::band_fill),
// so that the band's many small spheres do not make the pads stiffer than the coarse stem's.
#include <vector>

#include "machine/cutting_run.hpp"

namespace machine {

struct FixtureClamp {
  sim::Clamp clamp;               // for Simulation::add_clamp
  std::vector<int> stubble_held;  // the stubble's side of the fixture (the free end's tip left out)
  int band_spheres_held = 0;      // of the refined band's spheres, on the stubble's side
  double pad_stiffness = 0;       // N/m, the sum of the pads' springs (0: rigid jaws)
  double band_pad_stiffness = 0;  // N/m, of it on the band's spheres
};

FixtureClamp make_fixture_clamp(const CuttingSetup& S, const sim::Simulation& s, const stem::SpecimenInfo& specimen);

}  // namespace machine
