#include "stem/specimen.hpp"

#include <algorithm>

namespace stem {

double affine_axial_modulus(const sim::BondModel& b, const sim::ParticleState& s, double volume) {
  double sum = 0;
  for (int k = 0; k < b.size(); ++k) {
    const sim::Vec3 d = s.x[b.j[k]] - s.x[b.i[k]];
    const double L2 = d.squaredNorm(), nx2 = d.x() * d.x() / L2;
    sum += b.area[k] * L2 * (b.kn[k] * nx2 * nx2 + b.ks[k] * nx2 * (1 - nx2));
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
    sum += b.area[k] * L2 * (b.kn[k] * nx2 * nx2 + b.ks[k] * nx2 * (1 - nx2));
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

SpecimenInfo build_cylinder_specimen(sim::Simulation& s, const CylinderSpec& geo,
                                     const MaterialSpec& mat, const BondSpec& bond) {
  const double area = sim::kPi * 0.25 * geo.diameter * geo.diameter;
  return build_specimen(s, pack_cylinder(geo), area * geo.length, area, mat, bond);
}

SpecimenInfo build_specimen(sim::Simulation& s, const Packing& p, double v_stem, double section_area,
                            const MaterialSpec& mat, const BondSpec& bond_given) {
  if (p.sites.empty()) throw sim::UserError("the specimen packing holds no sphere");
  const BondSpec bond = bond_given.scaled_to(p.sites.front().radius);
  const int m_stem = s.materials.add(mat.stem);
  const int m_steel = s.materials.add(mat.steel);
  s.materials.set_pair(m_stem, m_stem, mat.stem_stem);
  s.materials.set_pair(m_stem, m_steel, mat.stem_steel);
  SpecimenInfo info;
  info.stem_mass = mat.stem.density * v_stem;
  info.particle_density = mat.mass_from_bulk ? mat.stem.density * v_stem / p.sphere_volume()
                                             : mat.stem.density;
  info.z_min = 1e300;
  info.z_max = -1e300;
  for (size_t k = 0; k < p.sites.size(); ++k) {
    const auto& site = p.sites[k];
    s.model.add(static_cast<std::int64_t>(k), site.radius, info.particle_density, m_stem, site.tissue);
    info.z_min = std::min(info.z_min, site.x.z() - site.radius);
    info.z_max = std::max(info.z_max, site.x.z() + site.radius);
  }
  s.state.resize(s.model.size());
  for (size_t k = 0; k < p.sites.size(); ++k) s.state.x[k] = p.sites[k].x;
  if (!(bond.contact_radius_factor >= 1.0))
    throw sim::UserError("bond contact radius factor must be at least 1");
  info.bonds = sim::create_bonds(
      s.bond_model, s.model, s.state, bond.contact_radius_factor, [&](int a, int b) {
        return sim::BondParams{bond.kn, bond.ks, bond.sigma_max, bond.tau_max,
                               bond.disk_radius(s.model.radius[a], s.model.radius[b])};
      });
  s.bond_model.set_damping(bond.damping_ratio, s.model);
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

}  // namespace stem
