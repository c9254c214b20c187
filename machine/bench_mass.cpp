#include "machine/bench_mass.hpp"

#include "sim/mass_properties.hpp"

namespace machine {

void apply_mesh_masses(BenchSpec& b, const sim::TriangleMesh& cutter_mesh, const std::vector<BenchPart>& parts,
                       double rho, const GivenMasses& given) {
  auto axial = [](const sim::MassProperties& m, const sim::Vec3& a) { return a.dot(m.inertia * a); };
  const sim::MassProperties cm = sim::mass_properties(cutter_mesh);
  double cutter_mass = rho * cm.volume, cutter_inertia = rho * axial(cm, sim::Vec3::UnitZ()), carriage_mass = 0;
  double rotor_inertia = b.motor.rotor_inertia;
  bool carriage_meshed = false;
  for (const auto& part : parts) {
    const sim::MassProperties m = sim::mass_properties(*part.mesh);
    if (part.rides == Rides::cutter) {
      cutter_mass += rho * m.volume;
      cutter_inertia += rho * axial(m, sim::Vec3::UnitX());
    } else if (part.rides == Rides::motor) {
      rotor_inertia += rho * axial(m, sim::Vec3::UnitX());
    } else if (part.rides == Rides::carriage) {
      carriage_mass += rho * m.volume;
      carriage_meshed = true;
    }
  }
  if (!given.cutter_mass) b.cutter_mass = cutter_mass;
  if (!given.cutter_inertia) b.cutter_inertia = cutter_inertia;
  if (!given.carriage_mass && carriage_meshed) b.carriage_mass = carriage_mass;
  b.motor.rotor_inertia = rotor_inertia;
}

}  // namespace machine
