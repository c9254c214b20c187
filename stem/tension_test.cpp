#include "stem/tension_test.hpp"

#include <sstream>

#include <cmath>

namespace stem {

namespace {

// The bond values of a scenario belong to the standard stem packing (CylinderSpec defaults,
// spheres of bond.reference_radius). The dog-bone's finer polar lattice has another bond
// density, so the values are carried over to keep the two macroscopic quantities a user
// calibrates (docs/parameters.md, "Finer packings"):
//  - the affine axial modulus E_aff (Sum A L^2 (k_n n_x^4 + k_s n_x^2 (1 - n_x^2)) / V): k_n and
//    k_s are scaled by E_aff(reference) / E_aff(neck);
//  - the affine axial strength: under a uniform axial strain eps the axial bonds (n_x = 1, length
//    L) carry sigma = k_n L eps, so the lattice fails at S = E_aff sigma_max / (k_n L); sigma_max
//    and tau_max are scaled by (k_n L)_neck / (k_n L)_reference.
// The disk radius of the absolute reading scales with the sphere radius (BondSpec::scaled_to).
struct Transfer {
  BondSpec bond;
  double modulus_reference = 0, modulus_neck = 0;  // Pa, affine, before the correction
};

Transfer transfer_to_dogbone(const LabSetup& setup, const Packing& p) {
  Transfer t;
  const BondSpec& given = setup.bond;
  CylinderSpec ref;  // the standard stem's packing
  if (given.reference_radius > 0) ref.particle_radius = given.reference_radius;
  ref.length = 20 * ref.layer_pitch;
  // the reference is the xylem's lattice: the dog-bone is machined out of the wood (no bark,
  // no pith), so its neck must carry the xylem's modulus, not the layered stem's
  MaterialSpec xylem = setup.materials;
  xylem.tissues = TissueSet{};
  xylem.tissues.xylem = setup.materials.tissues.xylem;
  sim::Simulation s_ref;
  const SpecimenInfo info_ref = build_cylinder_specimen(s_ref, ref, xylem, given);
  t.modulus_reference = info_ref.affine_axial_modulus;
  const double kL_ref = info_ref.bond_kn * ref.layer_pitch;  // k_n x the axial bond length

  BondSpec trial = given.scaled_to(p.sites.front().radius);
  trial.reference_radius = 0;  // already scaled
  sim::Simulation s_fine;
  build_specimen(s_fine, p, 1.0, 0.0, xylem, trial);
  const double h = p.layer_thickness, neck = setup.dogbone.neck_length;
  const double rn = 0.5 * setup.dogbone.neck_diameter;
  t.modulus_neck = affine_axial_modulus_in(s_fine.bond_model, s_fine.state, -0.5 * neck + h, 0.5 * neck - h,
                                           sim::kPi * rn * rn);
  if (!(t.modulus_neck > 0)) throw sim::UserError("dog-bone neck too short to carry the bond values over (no bonds)");
  const double f = t.modulus_reference / t.modulus_neck;
  t.bond = trial;
  t.bond.kn *= f;
  t.bond.ks *= f;
  const double strength = (t.bond.kn * h) / kL_ref;
  t.bond.sigma_max *= strength;
  t.bond.tau_max *= strength;
  return t;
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
  const Transfer t = transfer_to_dogbone(setup, p);
  // (no affine modulus over the whole specimen: the bonds span shoulders and neck alike)
  rig.specimen = build_specimen(s, p, d.volume(), 0.0, setup.materials, t.bond);
  rig.specimen.affine_axial_modulus = t.modulus_reference;  // the neck's, after the transfer
  rig.notes = "bond values carried to the dog-bone lattice: k_n, k_s x " +
              std::to_string(t.bond.kn / setup.bond.kn) + ", strengths x " +
              std::to_string(t.bond.sigma_max / setup.bond.sigma_max) + " (affine neck modulus before: " +
              std::to_string(t.modulus_neck) + " Pa, reference " + std::to_string(t.modulus_reference) + " Pa)";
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
