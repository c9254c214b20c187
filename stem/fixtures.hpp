#pragma once
// Steel fixture walls shared by the lab-test rigs.
#include <memory>
#include <string>

#include "sim/walls.hpp"

namespace stem {

constexpr int kSteel = 1;  // material index of steel (build_specimen adds stem 0, steel 1)

// A rod (analytic cylinder) with its axis along y.
sim::Wall rod_wall(const std::string& name, const sim::Vec3& at, double radius, double half_length);
// A flat plate (analytic plane) through `at` whose contact side faces `normal`.
sim::Wall plate_wall(const std::string& name, const sim::Vec3& at, const sim::Vec3& normal);
// A closed box (triangle mesh, FCL contact) centred at `centre`.
sim::Wall box_wall(const std::string& name, const sim::Vec3& centre, const sim::Vec3& half_extents);

}  // namespace stem
