#include "stem/tension_test.hpp"

#include "stem/lattice_transfer.hpp"

#include <sstream>

#include <cmath>

namespace stem {

namespace {

// The bond values of a scenario belong to the standard stem packing (CylinderSpec defaults,
// spheres of bond.reference_radius). The dog-bone's finer polar lattice has another bond
// density, so the values are carried over (stem/lattice_transfer.hpp) to keep the affine axial
// modulus and strength of the neck (bonds with both ends in the neck, a pitch clear of its
// ends; docs/parameters.md, "Finer packings"). The reference is the xylem's lattice: the
// dog-bone is machined out of the wood (no bark, no pith), so its neck must carry the xylem's
// modulus, not the layered stem's.
LatticeTransfer transfer_to_dogbone(const LabSetup& setup, const Packing& p) {
  const MaterialSpec xylem = xylem_only(setup.materials);
  const double h = p.layer_thickness, neck = setup.dogbone.neck_length;
  const double rn = 0.5 * setup.dogbone.neck_diameter;
  try {
    return carry_to_lattice(setup.bond, xylem, p, -0.5 * neck + h, 0.5 * neck - h, sim::kPi * rn * rn);
  } catch (const sim::UserError&) {
    throw sim::UserError("dog-bone neck too short to carry the bond values over (no bonds)");
  }
}

}  // namespace

LabRig build_tension_rig(const LabSetup& setup) {
  const DogboneSpec& d = setup.dogbone;
  const double grip = setup.tension.grip_length;
  if (!(grip > 0) || grip >= d.shoulder_length)
    throw sim::UserError("tension grip length must be positive and shorter than the dog-bone shoulder");
  LabRig rig;
  rig.sim = std::make_unique<sim::Simulation>();
  sim::Simulation& s = *rig.sim;
  s.settings = setup.solver;
  const Packing p = pack_dogbone(d);
  const LatticeTransfer t = transfer_to_dogbone(setup, p);
  // (no affine modulus over the whole specimen: the bonds span shoulders and neck alike)
  rig.specimen = build_specimen(s, p, d.volume(), 0.0, setup.materials, t.bond);
  rig.specimen.affine_axial_modulus = t.modulus_reference;  // the neck's, after the transfer
  rig.notes = "bond values carried to the dog-bone lattice: k_n, k_s x " +
              std::to_string(t.bond.kn / setup.bond.kn) + ", strengths x " +
              std::to_string(t.bond.sigma_max / setup.bond.sigma_max) + " (affine neck modulus before: " +
              std::to_string(t.modulus_fine) + " Pa, reference " + std::to_string(t.modulus_reference) + " Pa)";
  const double half = 0.5 * p.layers * p.layer_thickness;
  sim::Clamp left, right;
  left.name = "grip_left";
  right.name = "grip_right";
  for (int i = 0; i < s.model.size(); ++i) {
    const double x = s.state.x[i].x();
    if (x < -half + grip) left.particles.push_back(i);
    if (x > half - grip) right.particles.push_back(i);
  }
  rig.direction = sim::Vec3::UnitX();
  right.motion = crosshead_motion(setup, rig.direction);
  rig.reaction_clamps.push_back(s.add_clamp(left));
  rig.load_clamp = s.add_clamp(right);
  rig.time_step = s.prepare();
  return rig;
}

std::string describe_tension_rig(const LabSetup& s) {
  std::ostringstream d;
  d.precision(4);
  d << "axial tension of a dog-bone, neck " << s.dogbone.neck_diameter * 1e3 << " mm x "
    << s.dogbone.neck_length * 1e3 << " mm, fillet radius " << s.dogbone.fillet_radius * 1e3 << " mm, shoulders "
    << s.dogbone.shoulder_diameter * 1e3 << " mm, " << s.dogbone.neck_rings << " rings across the neck radius";
  return d.str();
}

}  // namespace stem
