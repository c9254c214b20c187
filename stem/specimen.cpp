#include "stem/specimen.hpp"

#include <algorithm>

namespace stem {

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
  s.bonds.init(s.bond_model, s.state);
  info.particles = s.model.size();
  info.layers = p.layers;
  info.per_layer = p.per_layer;
  return info;
}

}  // namespace stem
