#include "stem/specimen.hpp"

#include "stem/lattice_transfer.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace stem {

double affine_axial_modulus(const sim::BondModel& b, const sim::ParticleState& s, double volume) {
  double sum = 0;
  for (int k = 0; k < b.size(); ++k) {
    const sim::Vec3 d = s.x[b.j[k]] - s.x[b.i[k]];
    const double L2 = d.squaredNorm(), nx2 = d.x() * d.x() / L2;
    sum += b.area(k) * L2 * (b.kn[k] * nx2 * nx2 + b.ks[k] * nx2 * (1 - nx2));
  }
  return sum / volume;
}

double affine_axial_modulus_in(const sim::BondModel& b, const sim::ParticleState& s, double x_lo, double x_hi,
                               double section_area) {
  double sum = 0;
  for (int k = 0; k < b.size(); ++k) {
    const sim::Vec3 &xi = s.x[b.i[k]], &xj = s.x[b.j[k]];
    if (xi.x() < x_lo || xi.x() > x_hi || xj.x() < x_lo || xj.x() > x_hi) continue;
    const sim::Vec3 d = xj - xi;
    const double L2 = d.squaredNorm(), nx2 = d.x() * d.x() / L2;
    sum += b.area(k) * L2 * (b.kn[k] * nx2 * nx2 + b.ks[k] * nx2 * (1 - nx2));
  }
  return sum / (section_area * (x_hi - x_lo));
}

BondSpec BondSpec::scaled_to(double r) const {
  BondSpec b = *this;
  if (!(reference_radius > 0) || !(r > 0)) return b;
  const double f = r / reference_radius;
  b.kn /= f;
  b.ks /= f;
  if (reading == DiskReading::absolute_radius) b.disk *= f;
  return b;
}

std::vector<int> join_spheres(const sim::Simulation& s, const Packing& p) {
  std::vector<char> on_join(p.sites.size(), 0);
  for (int b = 0; b < s.bond_model.size(); ++b) {
    const int i = s.bond_model.i[b], j = s.bond_model.j[b];
    if (p.sites[i].band != p.sites[j].band) on_join[i] = on_join[j] = 1;
  }
  std::vector<int> out;
  for (size_t k = 0; k < on_join.size(); ++k)
    if (on_join[k]) out.push_back(static_cast<int>(k));
  return out;
}

SpecimenInfo build_cylinder_specimen(sim::Simulation& s, const CylinderSpec& geo,
                                     const MaterialSpec& mat, const BondSpec& bond) {
  const double area = sim::kPi * 0.25 * geo.diameter * geo.diameter;
  const Packing p = pack_cylinder(geo);
  if (!p.has_band()) return build_specimen(s, p, area * geo.length, area, mat, bond);
  const BandBonds band = band_bonds(geo, mat, bond);
  SpecimenInfo info = build_specimen(s, p, area * geo.length, area, mat, bond, &band);
  info.band = describe_band(p, band);
  info.band_warning = band_toughness_warning(bond, band.toughness_factor);
  // the joins are x interface_factor stiffer than the band's own bonds, and the band's spheres
  // on them would set the stable step of the whole stem (x 0.58 with 6 rings): their mass is
  // raised to the band's own limit instead (docs/stem.md, "The join's mass")
  if (geo.band.join_mass_scaled) s.selective_mass_scaling = join_spheres(s, p);
  return info;
}

SpecimenInfo build_specimen(sim::Simulation& s, const Packing& p, double v_stem, double section_area,
                            const MaterialSpec& mat, const BondSpec& bond_given, const BandBonds* band) {
  if (p.sites.empty()) throw sim::UserError("the specimen packing holds no sphere");
  if (p.has_band() && !band) throw std::logic_error("build_specimen: a banded packing needs its BandBonds");
  const SphereSite& coarse_site =
      *std::find_if(p.sites.begin(), p.sites.end(), [](const SphereSite& x) { return !x.band; });
  const BondSpec bond = bond_given.scaled_to(coarse_site.radius);
  // materials: the xylem (the stem's material) 0 and steel 1, as the fixtures expect
  // (stem/fixtures.hpp), then a material for each other tissue that has its own
  const int m_stem = s.materials.add(mat.stem);
  const int m_steel = s.materials.add(mat.steel);
  int tissue_material[3] = {m_stem, m_stem, m_stem};
  for (Tissue t : {Tissue::phloem, Tissue::pith}) {
    const auto& own = mat.tissues.of(t).material;
    if (!own) continue;
    sim::Material m = *own;
    m.name = mat.stem.name + "_" + tissue_name(t);
    tissue_material[t] = s.materials.add(m);
  }
  // every stem tissue touches the others with the stem's coefficients and steel with the
  // stem-steel ones
  std::vector<int> stem_materials{m_stem};
  for (int t : {1, 2})
    if (tissue_material[t] != m_stem) stem_materials.push_back(tissue_material[t]);
  for (int a : stem_materials) {
    for (int b : stem_materials) s.materials.set_pair(a, b, mat.stem_stem);
    s.materials.set_pair(a, m_steel, mat.stem_steel);
  }
  SpecimenInfo info;
  info.stem_mass = mat.stem.density * v_stem;
  // "bulk": every sphere's density is its tissue's x (the solid's volume / the spheres'); with a
  // refined band, the band and the coarse stem each weigh what their own volume of stem weighs
  // (the band's lattice fills space more densely)
  double v_spheres = p.sphere_volume();  // once: per sphere it made the build O(N^2)
  double band_fill = 1;                  // the band's (solid / spheres) over the coarse stem's
  if (p.has_band()) {
    double v_band_spheres = 0;
    for (const auto& x : p.sites)
      if (x.band) v_band_spheres += 4.0 / 3.0 * sim::kPi * x.radius * x.radius * x.radius;
    const double v_band = section_area * (p.band_hi - p.band_lo);
    const double coarse_fill = (v_stem - v_band) / (v_spheres - v_band_spheres);
    band_fill = v_band / v_band_spheres / coarse_fill;
    v_spheres -= v_band_spheres;
    v_stem -= v_band;
  }
  info.band_fill = band_fill;
  auto sphere_density = [&](double rho) { return mat.mass_from_bulk ? rho * v_stem / v_spheres : rho; };
  info.particle_density = sphere_density(mat.stem.density);
  info.z_min = 1e300;
  info.z_max = -1e300;
  s.model.reserve(s.model.size() + static_cast<int>(p.sites.size()));
  for (size_t k = 0; k < p.sites.size(); ++k) {
    const auto& site = p.sites[k];
    const int m = tissue_material[site.tissue];
    const double rho = sphere_density(s.materials[m].density) * (site.band && mat.mass_from_bulk ? band_fill : 1.0);
    s.model.add(static_cast<std::int64_t>(k), site.radius, rho, m, site.tissue);
    info.z_min = std::min(info.z_min, site.x.z() - site.radius);
    info.z_max = std::max(info.z_max, site.x.z() + site.radius);
  }
  s.state.resize(s.model.size());
  for (size_t k = 0; k < p.sites.size(); ++k) s.state.x[k] = p.sites[k].x;
  if (!(bond.contact_radius_factor >= 1.0))
    throw sim::UserError("bond contact radius factor must be at least 1");
  const sim::Vec3 axis = sim::Vec3::UnitX();  // the grain: every packing's axis is x
  // a pair's values: the coarse stem's, the band's, or the band's x the interface factors
  // (stem/lattice_transfer.hpp)
  struct Factors { double kn = 1, ks = 1, strength = 1; };
  // the band's join zone: the joins and every bond of the band's first and last layer stay
  // elastic (the two lattices meet there, and the meeting concentrates stress that the stem does
  // not have: docs/parameters.md, "The join zone never breaks")
  auto in_join_zone = [&](int a) {
    return p.sites[a].band && (p.sites[a].layer == 0 || p.sites[a].layer == p.band_layers - 1);
  };
  auto values_for = [&](int a, int b) -> std::pair<const BondSpec*, Factors> {
    if (!band || (!p.sites[a].band && !p.sites[b].band)) return {&bond, {}};
    if (p.sites[a].band && p.sites[b].band)
      return {&band->band.bond, {1, 1, in_join_zone(a) || in_join_zone(b) ? kJoinZoneStrengthFactor : 1.0}};
    return {&band->band.bond, {band->interface_factor, band->interface_factor, kJoinZoneStrengthFactor}};
  };
  info.bonds = sim::create_bonds(
      s.bond_model, s.model, s.state, bond.contact_radius_factor, [&](int a, int b) {
        const auto [spec, factors] = values_for(a, b);
        const BondSpec& v = *spec;
        const double theta = grain_angle(s.state.x[b] - s.state.x[a], axis);
        const Tissue ta = static_cast<Tissue>(s.model.tag[a]), tb = static_cast<Tissue>(s.model.tag[b]);
        const TissueSpec &sa = mat.tissues.of(ta), &sb = mat.tissues.of(tb);
        const TissueBondFactors f = bond_factors_between(sa.bond, sb.bond);
        const GrainSpec& g = v.grain;  // the band's lattice has its own across-grain stiffness ratios
        sim::BondParams q{g.kn.at(v.kn, theta) * f.kn * factors.kn, g.ks.at(v.ks, theta) * f.ks * factors.ks,
                          g.sigma.at(v.sigma_max, theta) * f.sigma * factors.strength,
                          g.tau.at(v.tau_max, theta) * f.tau * factors.strength,
                          g.disk.at(v.disk_radius(s.model.radius[a], s.model.radius[b]), theta), theta};
        // the band's own bonds soften by the crack band rule (BandBonds::toughness_factor)
        // (lambda by Hankinson between the grain's lambda_L and lambda_T, as the other properties)
        q.softening = g.softening.at(bond.softening, theta) *
                      (band && p.sites[a].band && p.sites[b].band ? band->toughness_factor : 1.0);
        // scatter with the wider spread of the two tissues (the smaller Weibull shape)
        double m = sa.weibull_shape > 0 ? sa.weibull_shape : sb.weibull_shape;
        if (sb.weibull_shape > 0) m = std::min(m, sb.weibull_shape);
        if (m > 0) {  // one factor on both strengths: a flaw weakens the bond in every mode
          const double x = weibull_strength_factor(m, bond.scatter_seed, s.model.id[a], s.model.id[b]);
          q.sigma_max *= x;
          q.tau_max *= x;
        }
        q.sigma_c_max = bond.compressive_strength_ratio * q.sigma_max;
        return q;
      });
  s.bond_model.set_damping(bond.damping_ratio, s.model);
  s.bond_model.tan_friction = std::tan(bond.friction_angle);
  s.bond_model.crush_plateau = bond.crush_plateau;
  s.bonds.init(s.bond_model, s.state);
  info.particles = s.model.size();
  double x_lo = 1e300, x_hi = -1e300;
  for (const auto& x : s.state.x) { x_lo = std::min(x_lo, x.x()); x_hi = std::max(x_hi, x.x()); }
  const double span_volume = section_area * (x_hi - x_lo);
  info.affine_axial_modulus = span_volume > 0 ? affine_axial_modulus(s.bond_model, s.state, span_volume) : 0.0;
  info.particle_radius = p.sites.front().radius;
  info.bond_kn = bond.kn;
  info.bond_ks = bond.ks;
  info.bond_sigma_max = bond.sigma_max;
  info.bond_tau_max = bond.tau_max;
  info.bond_disk_radius = bond.disk_radius(info.particle_radius, info.particle_radius);
  info.layers = p.layers;
  info.per_layer = p.per_layer;
  return info;
}

BondCensus bond_census(const sim::Simulation& s) {
  BondCensus c;
  const auto& b = s.bond_model;
  // A join-zone bond's strength is a material's times kJoinZoneStrengthFactor: any strength above
  // that factor times 1 kPa (far below any wood's) is the join zone's.
  constexpr double kNeverBreaks = kJoinZoneStrengthFactor * 1e3;  // Pa
  int n[3] = {0, 0, 0}, n_breakable[3] = {0, 0, 0};
  for (int k = 0; k < b.size(); ++k) {
    const int f = static_cast<int>(grain_family(b.grain_angle[k]));
    ++c.by_family[f];
    int ta = s.model.tag[b.i[k]], tb = s.model.tag[b.j[k]];
    if (ta > tb) std::swap(ta, tb);
    if (ta < 3 && tb < 3) ++c.by_tissues[ta][tb];
    c.mean_kn[f] += b.kn[k];
    ++n[f];
    if (b.sigma_max[k] >= kNeverBreaks) {
      ++c.never_break;
      continue;
    }
    c.mean_sigma[f] += b.sigma_max[k];
    c.mean_tau[f] += b.tau_max[k];
    ++n_breakable[f];
  }
  for (int f = 0; f < 3; ++f) {
    if (n[f]) c.mean_kn[f] /= n[f];
    if (n_breakable[f]) { c.mean_sigma[f] /= n_breakable[f]; c.mean_tau[f] /= n_breakable[f]; }
  }
  return c;
}

std::string describe_census(const BondCensus& c) {
  std::ostringstream o;
  o.precision(4);
  o << "bond families:";
  for (int f = 0; f < 3; ++f) {
    if (!c.by_family[f]) continue;
    o << (f ? "; " : " ") << c.by_family[f] << " " << grain_family_name(static_cast<GrainFamily>(f))
      << " (mean k_n " << c.mean_kn[f] << " N/m^3, sigma " << c.mean_sigma[f] / 1e6 << " MPa, tau "
      << c.mean_tau[f] / 1e6 << " MPa)";
  }
  if (c.never_break)
    o << "; " << c.never_break << " of them in the refined band's join zone, which never breaks (not in the strengths' means)";
  o << "\nbonds by tissue pair:";
  bool first = true;
  for (int a = 0; a < 3; ++a)
    for (int b = a; b < 3; ++b) {
      if (!c.by_tissues[a][b]) continue;
      o << (first ? " " : ", ") << tissue_name(static_cast<Tissue>(a)) << "-" << tissue_name(static_cast<Tissue>(b))
        << " " << c.by_tissues[a][b];
      first = false;
    }
  return o.str();
}

}  // namespace stem
