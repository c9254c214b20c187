#pragma once
// A virtual test of the stem's lattice (docs/stem.md, "Lattice moduli"): a 20-layer piece of the
// stem packing, its boundary spheres (the two end layers and the outer ring) driven to a small
// uniform strain and held, its interior spheres free to find their equilibrium in the DEM (with
// local damping), and the stored bond energy read back: C = 2 W / (V eps^2). It measures how far
// the lattice relaxes below the affine estimate the wood derivation uses (stem/lattice_moduli).
#include "stem/lattice_moduli.hpp"
#include "stem/specimen.hpp"

namespace stem {

// The largest bond stresses of each family (GrainFamily) per unit macroscopic stress, Pa / Pa:
// the bond sigma (pull + bending) and tau (shear + twist) of the most loaded bond with at least
// one free (interior) end.
struct BondLoad {
  double sigma[3] = {0, 0, 0}, tau[3] = {0, 0, 0};
};

struct VirtualLatticeResult {
  LatticeModuli affine, relaxed;  // Pa, over the same bonds and volume
  double G_TT = 0;                // Pa, relaxed, in the cross-section plane (yz)
  // under uniaxial strain along (L) and across (T, y and z) the grain, and shear LT (xy, xz)
  // and TT (yz)
  BondLoad along, across, shear_LT, shear_TT;
  double residual_speed = 0;      // m/s, the largest interior sphere speed at the end (rest check)
  int steps = 0;                  // per load case
};

// `geo`: the stem packing (its length is replaced by 20 layers); strengths are not used (the
// strain, 1e-5, is far below any break).
VirtualLatticeResult virtual_lattice_test(const CylinderSpec& geo, const MaterialSpec& mat, const BondSpec& bond);
// The same test on any packing of a cylinder along x (the refined band's polar lattice): its
// end layers and outer ring are the boundary; `bond` as build_specimen takes it (carried to the
// packing's spheres when it has a reference radius, as given when that is 0).
VirtualLatticeResult virtual_lattice_test(const Packing& packing, double section_area, const MaterialSpec& mat,
                                          const BondSpec& bond);

}  // namespace stem
