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

SpecimenInfo build_cylinder_specimen(sim::Simulation& s, const CylinderSpec& geo,
                                     const MaterialSpec& mat, const BondSpec& bond) {
  const Packing p = pack_cylinder(geo);
  const int m_stem = s.materials.add(mat.stem);
  const int m_steel = s.materials.add(mat.steel);
  s.materials.set_pair(m_stem, m_stem, mat.stem_stem);
  s.materials.set_pair(m_stem, m_steel, mat.stem_steel);
  SpecimenInfo info;
  const double v_stem = sim::kPi * 0.25 * geo.diameter * geo.diameter * geo.length;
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
  const double span_volume = sim::kPi * 0.25 * geo.diameter * geo.diameter * (x_hi - x_lo);
  info.affine_axial_modulus = x_hi > x_lo ? affine_axial_modulus(s.bond_model, s.state, span_volume) : 0.0;
  info.layers = p.layers;
  info.per_layer = p.per_layer;
  return info;
}

}  // namespace stem
