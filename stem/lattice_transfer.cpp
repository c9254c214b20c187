#include "stem/lattice_transfer.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/format.hpp"
#include "stem/grain.hpp"
#include "stem/lattice_moduli.hpp"

namespace stem {

namespace {

// The most loaded bond's affine stress per unit macroscopic stress, for the three loads that
// set the wood set's strengths (docs/parameters.md, "The wood set"): a fibre bond's normal
// stress k_n L (n.eps.n) under an axial strain, its shear stress k_s L |eps n - (n.eps.n) n| under
// an LT shear, and an across bond's normal stress under a transverse strain; each over the
// lattice's own affine modulus for that load (E_L, G_LT, E_T). Bonds with both ends in x_lo..x_hi.
struct BondLevers {
  double fibre_tension = 0, fibre_shear = 0, across_tension = 0;
};

BondLevers bond_levers(const sim::BondModel& b, const sim::ParticleState& s, double x_lo, double x_hi,
                       double section_area) {
  const LatticeModuli m = affine_moduli(b, s, x_lo, x_hi, section_area);
  const Eigen::Matrix3d axial = unit_strain(0, 0), shear = unit_strain(0, 1), transverse = unit_strain(1, 1);
  BondLevers r;
  for (int k = 0; k < b.size(); ++k) {
    const sim::Vec3 &xi = s.x[b.i[k]], &xj = s.x[b.j[k]];
    if (xi.x() < x_lo || xi.x() > x_hi || xj.x() < x_lo || xj.x() > x_hi) continue;
    const sim::Vec3 d = xj - xi;
    const double L = d.norm();
    const Eigen::Vector3d n = d / L;
    const GrainFamily f = grain_family(b.grain_angle[k]);
    if (f == GrainFamily::along) {
      r.fibre_tension = std::max(r.fibre_tension, b.kn[k] * L * n.dot(axial * n) / m.E_L);
      const Eigen::Vector3d en = shear * n;
      r.fibre_shear = std::max(r.fibre_shear, b.ks[k] * L * (en - n.dot(en) * n).norm() / m.G_LT);
    } else if (f == GrainFamily::across) {
      r.across_tension = std::max(r.across_tension, b.kn[k] * L * n.dot(transverse * n) / m.E_T);
    }
  }
  return r;
}

}  // namespace

MaterialSpec xylem_only(const MaterialSpec& m) {
  MaterialSpec x = m;
  x.tissues = TissueSet{};
  x.tissues.xylem = m.tissues.xylem;
  return x;
}

LatticeTransfer carry_to_lattice(const BondSpec& given, const MaterialSpec& reference_materials,
                                 const Packing& fine, double x_lo, double x_hi, double section_area) {
  LatticeTransfer t;
  CylinderSpec ref;  // the standard stem's packing
  if (given.reference_radius > 0) ref.particle_radius = given.reference_radius;
  ref.length = 20 * ref.layer_pitch;
  sim::Simulation s_ref;
  const SpecimenInfo info_ref = build_cylinder_specimen(s_ref, ref, reference_materials, given);
  t.modulus_reference = info_ref.affine_axial_modulus;
  t.reference_kL = info_ref.bond_kn * ref.layer_pitch;  // k_n x the axial bond length

  BondSpec trial = given.scaled_to(fine.sites.front().radius);
  trial.reference_radius = 0;  // already scaled
  sim::Simulation s_fine;
  build_specimen(s_fine, fine, 1.0, 0.0, reference_materials, trial);
  t.modulus_fine = affine_axial_modulus_in(s_fine.bond_model, s_fine.state, x_lo, x_hi, section_area);
  if (!(t.modulus_fine > 0)) throw sim::UserError("the finer lattice's slab holds no bond to carry the values over");
  const double match = t.modulus_reference / t.modulus_fine;
  t.bond = trial;
  t.bond.kn *= match;
  t.bond.ks *= match;
  t.strength_factor = (t.bond.kn * fine.layer_thickness) / t.reference_kL;
  t.bond.sigma_max *= t.strength_factor;
  t.bond.tau_max *= t.strength_factor;
  t.stiffness_factor = t.bond.kn / given.kn;  // on the given values, radius scaling included
  return t;
}

LatticeTransfer carry_to_lattice_moduli(const BondSpec& given, const MaterialSpec& reference_materials,
                                        const Packing& fine, double x_lo, double x_hi, double section_area) {
  LatticeTransfer t = carry_to_lattice(given, reference_materials, fine, x_lo, x_hi, section_area);
  // the reference's moduli, over the span of its sphere centres (as its affine axial modulus)
  CylinderSpec ref;
  if (given.reference_radius > 0) ref.particle_radius = given.reference_radius;
  ref.length = 20 * ref.layer_pitch;
  sim::Simulation s_ref;
  build_cylinder_specimen(s_ref, ref, reference_materials, given);
  double lo = 1e300, hi = -1e300;
  for (const auto& x : s_ref.state.x) { lo = std::min(lo, x.x()); hi = std::max(hi, x.x()); }
  const double ref_area = sim::kPi * 0.25 * ref.diameter * ref.diameter;
  const LatticeModuli target = affine_moduli(s_ref.bond_model, s_ref.state, lo - 1e-12, hi + 1e-12, ref_area);
  // the fine lattice's moduli for factors exp(u) on (k_n, k_s, the across ratios)
  BondSpec base = given.scaled_to(fine.sites.front().radius);
  base.reference_radius = 0;
  auto with = [&](const Eigen::Vector3d& u) {
    BondSpec q = base;
    q.kn *= std::exp(u[0]);
    q.ks *= std::exp(u[1]);
    q.grain.kn.ratio = std::min(1.0, q.grain.kn.ratio * std::exp(u[2]));
    q.grain.ks.ratio = std::min(1.0, q.grain.ks.ratio * std::exp(u[2]));
    return q;
  };
  auto residual = [&](const Eigen::Vector3d& u) {
    sim::Simulation sf;
    build_specimen(sf, fine, 1.0, 0.0, reference_materials, with(u));
    const LatticeModuli m = affine_moduli(sf.bond_model, sf.state, x_lo, x_hi, section_area);
    return Eigen::Vector3d(std::log(m.E_L / target.E_L), std::log(m.E_T / target.E_T), std::log(m.G_LT / target.G_LT));
  };
  Eigen::Vector3d u(std::log(t.bond.kn / base.kn), std::log(t.bond.ks / base.ks), 0.0);
  Eigen::Vector3d r = residual(u);
  for (int it = 0; it < 30 && r.cwiseAbs().maxCoeff() > 1e-9; ++it) {
    Eigen::Matrix3d J;
    for (int c = 0; c < 3; ++c) {
      Eigen::Vector3d v = u;
      v[c] += 1e-4;
      J.col(c) = (residual(v) - r) / 1e-4;
    }
    u -= J.fullPivLu().solve(r);
    r = residual(u);
  }
  if (!(r.cwiseAbs().maxCoeff() < 1e-6))
    throw sim::UserError("the refined band's lattice cannot take the stem's moduli E_L, E_T and G_LT (misfit " +
                         std::to_string(r.cwiseAbs().maxCoeff()) + " in log; an across-grain ratio would exceed 1)");
  t.bond = with(u);
  // the strengths: each scaled so that the band's most loaded bond breaks at the reference's
  // macroscopic stress for the load that sets it (bond_levers; the virtual lattice test of both
  // lattices agrees within 9 %: docs/parameters.md, "The refined band")
  sim::Simulation s_band;
  build_specimen(s_band, fine, 1.0, 0.0, reference_materials, t.bond);
  const BondLevers lr = bond_levers(s_ref.bond_model, s_ref.state, lo - 1e-12, hi + 1e-12, ref_area);
  const BondLevers lb = bond_levers(s_band.bond_model, s_band.state, x_lo, x_hi, section_area);
  if (!(lr.fibre_tension > 0 && lr.fibre_shear > 0 && lr.across_tension > 0 && lb.fibre_tension > 0 &&
        lb.fibre_shear > 0 && lb.across_tension > 0))
    throw sim::UserError("the refined band's lattice lacks a bond family (along or across the grain) to carry the strengths to");
  t.strength_factor = lb.fibre_tension / lr.fibre_tension;
  t.shear_strength_factor = lb.fibre_shear / lr.fibre_shear;
  t.across_strength_factor = lb.across_tension / lr.across_tension;
  t.bond.sigma_max = given.sigma_max * t.strength_factor;
  t.bond.tau_max = given.tau_max * t.shear_strength_factor;
  t.bond.grain.sigma.ratio = std::min(1.0, given.grain.sigma.ratio * t.across_strength_factor / t.strength_factor);
  t.stiffness_factor = t.bond.kn / given.kn;
  t.shear_stiffness_factor = t.bond.ks / given.ks;
  t.across_ratio_factor = t.bond.grain.kn.ratio / given.grain.kn.ratio;
  t.E_L = target.E_L;
  t.E_T = target.E_T;
  t.G_LT = target.G_LT;
  t.fine_E_L = target.E_L * std::exp(r[0]);
  t.fine_E_T = target.E_T * std::exp(r[1]);
  t.fine_G_LT = target.G_LT * std::exp(r[2]);
  return t;
}

BandBonds band_bonds(const CylinderSpec& geo, const MaterialSpec& mat, const BondSpec& given) {
  const Packing joined = pack_cylinder(geo);
  if (!joined.has_band()) throw std::logic_error("band_bonds: the stem has no refined band");
  BandBonds b;
  b.band_layer_pitch = joined.band_layer_pitch;
  // the band's own lattice, long enough for a slab between its first and last layer centres
  // whose bonds are all inside (the band's neighbours reach one layer), of the xylem alone as
  // the dog-bone's: the transfer is a property of the lattice, not of the tissues
  Packing lattice;
  const int layers = 12;
  const double R = 0.5 * geo.diameter, h = joined.band_layer_pitch;
  add_polar_layers(lattice, -0.5 * layers * h, layers, h, joined.band_pitch, geo.band.rings, joined.band_radius,
                   -1.0, 1e300, false);
  lattice.layer_thickness = h;
  const double first = -0.5 * layers * h + 0.5 * h, last = first + (layers - 1) * h;
  b.band = carry_to_lattice_moduli(given, xylem_only(mat), lattice, first - 1e-9 * h, last + 1e-9 * h,
                                   sim::kPi * R * R);
  // the balance of the affine strain energy under an axial strain, joined against uniform:
  // sum_coarse + sum_band + f sum_interface = sum_uniform, of the xylem alone as the band's own
  // transfer above: the join is a property of the two lattices, and each join bond then takes its
  // spheres' tissue factors as every other bond does. (Balanced on the tissues, a bark much softer
  // than the wood made f negative: the band's polar rings put the phloem's inner edge up to half a
  // band pitch further out than the coarse ring does, so the band's section held more wood than the
  // one it replaced and the joins would have had to be negative springs; a 0.05 x phloem could not
  // be cut at all. With the tissues' factors at 1, as in every parameter set shipped, f is the same
  // number either way.) (Both k_n and k_s of the joins take f:
  // a second factor to balance the LT shear as well comes out negative, the joins' oblique bonds
  // carrying shear through k_n alone; the joined stem then stores more shear energy than the
  // uniform one, stated by shear_energy_ratio.)
  sim::Simulation s_joined, s_uniform;
  const double area = sim::kPi * R * R;
  const MaterialSpec wood = xylem_only(mat);
  build_specimen(s_joined, joined, area * geo.length, area, wood, given, &b);
  CylinderSpec uniform = geo;
  uniform.band = BandSpec{};
  build_cylinder_specimen(s_uniform, uniform, wood, given);
  const Eigen::Matrix3d strains[2] = {unit_strain(0, 0), unit_strain(0, 1)};
  double sum_uniform[2] = {0, 0}, sum_rest[2] = {0, 0}, sum_joins[2] = {0, 0};
  const auto& bm = s_joined.bond_model;
  for (int e = 0; e < 2; ++e) {
    for (int k = 0; k < s_uniform.bond_model.size(); ++k)
      sum_uniform[e] += affine_bond_energy(s_uniform.bond_model, s_uniform.state, k, strains[e]);
    for (int k = 0; k < bm.size(); ++k) {
      const bool joins = joined.sites[bm.i[k]].band != joined.sites[bm.j[k]].band;
      (joins ? sum_joins : sum_rest)[e] += affine_bond_energy(bm, s_joined.state, k, strains[e]);
      if (joins && e == 0) ++b.interface_bonds;
    }
  }
  if (b.interface_bonds == 0)
    throw sim::UserError("the refined band does not bond to the coarse stem (no sphere pair within " +
                         std::to_string(given.contact_radius_factor) + " x the sum of their radii)");
  const double f = (sum_uniform[0] - sum_rest[0]) / sum_joins[0];
  if (!(f > 0))
    throw sim::UserError("the refined band's own bonds are already stiffer than the stem they replace (interface "
                         "factor " + std::to_string(f) + "): widen the band");
  b.interface_factor = f;
  b.toughness_factor = geo.band.match_fracture_energy ? geo.particle_radius / joined.band_radius : 1.0;
  b.shear_energy_ratio = (sum_rest[1] + f * sum_joins[1]) / sum_uniform[1];
  return b;
}

std::string band_toughness_warning(const BondSpec& given, double toughness_factor) {
  const double lambda_T = given.softening * given.grain.softening.ratio;
  if (!(toughness_factor > 1) || !(lambda_T > 1)) return "";
  return "warning: the refined band follows the crack band rule (stem.band_fracture_energy = \"matched\") on a "
         "stem whose splits soften (across-grain softening ratio lambda_T " + sim::fmt("%.3g", lambda_T) +
         "), so the band's splits soften over " + sim::fmt("%.3g", lambda_T * toughness_factor) +
         " x their elastic opening: a band that ductile was measured to crush instead of splitting (lambda_T 8, "
         "17.7 in the band: compression 18 % above the coarse stem and no split; docs/machine.md, \"What that "
         "check confounds, and the band's own response\"); stem.band_fracture_energy = \"brittle\" keeps the "
         "given lambda_T in the band";
}

std::string describe_band(const Packing& p, const BandBonds& b) {
  std::ostringstream o;
  o.precision(4);
  o << "refined band x " << p.band_lo * 1e3 << " to " << p.band_hi * 1e3 << " mm: " << p.band_layers
    << " layers of " << p.band_per_layer << " spheres of " << p.band_radius * 1e3 << " mm (pitch "
    << p.band_pitch * 1e3 << " mm across, " << p.band_layer_pitch * 1e3 << " mm along); band bonds k_n x "
    << b.band.stiffness_factor << ", k_s x " << b.band.shear_stiffness_factor << ", across-grain stiffness ratios x "
    << b.band.across_ratio_factor << "; strengths: fibre tension x " << b.band.strength_factor << ", fibre shear x "
    << b.band.shear_strength_factor << ", across tension x " << b.band.across_strength_factor << " of the given values"
    << "; its affine moduli E_L " << b.band.fine_E_L / 1e9 << ", E_T " << b.band.fine_E_T / 1e9 << ", G_LT "
    << b.band.fine_G_LT / 1e9 << " GPa (the stem's lattice: " << b.band.E_L / 1e9 << ", " << b.band.E_T / 1e9 << ", "
    << b.band.G_LT / 1e9 << "); " << b.interface_bonds << " bonds join it to the stem at x " << b.interface_factor
    << " of the band's stiffness (of the xylem alone, the joined stem's affine axial stiffness = the uniform stem's; its LT shear "
    << "stiffness x " << b.shear_energy_ratio << ")"
    << (b.toughness_factor != 1 ? "; its bonds soften to " + sim::fmt("%.4g", b.toughness_factor) +
                                      " x the given softening ratio (the coarse stem's fracture energy: the crack band rule)"
                                : std::string("; its bonds break as the given ones do (stem.band_fracture_energy = \"brittle\")"));
  // The outer surfaces, band and coarse: the polar rings reach the stem's radius all round, the
  // O-grid's outer cells do not, so a plate or a loading nose across both meets the band first
  // (docs/machine.md, "What that check confounds").
  double band_y = 0, band_z = 0, coarse_y = 0, coarse_z = 0;
  for (const auto& st : p.sites) {
    double& y = st.band ? band_y : coarse_y;
    double& z = st.band ? band_z : coarse_z;
    y = std::max(y, std::abs(st.x.y()) + st.radius);
    z = std::max(z, std::abs(st.x.z()) + st.radius);
  }
  o << "; its surface reaches " << band_y * 1e3 << " mm from the axis along y and " << band_z * 1e3
    << " mm along z, the coarse stem's " << coarse_y * 1e3 << " and " << coarse_z * 1e3 << " mm";
  return o.str();
}

}  // namespace stem
