#pragma once
// The bench bodies' mass properties from their meshes (sim/mass_properties.hpp) at the steel's
// density, where the scenario does not give them: the cutter's mass and inertia from its mesh
// and the parts riding with it (the driven pulley with the shaft), the carriage's mass from the
// parts riding with it (carriage and clamp), and the motor rotor's inertia plus the driver
// pulley's. The pulleys turn about the bench frame's x (the cutter's axis at no tilt).
#include <vector>

#include "machine/bench.hpp"
#include "machine/bench_parts.hpp"

namespace machine {

struct GivenMasses {
  bool cutter_mass = false, cutter_inertia = false, carriage_mass = false;
};

// Sets b's cutter_mass, cutter_inertia, carriage_mass (when a part rides the carriage) and
// motor.rotor_inertia.
void apply_mesh_masses(BenchSpec& b, const sim::TriangleMesh& cutter_mesh, const std::vector<BenchPart>& parts,
                       double density, const GivenMasses& given);

}  // namespace machine
