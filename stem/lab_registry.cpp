#include "stem/lab_registry.hpp"

#include "stem/bending_test.hpp"
#include "stem/compression_test.hpp"
#include "stem/shear_test.hpp"
#include "stem/tension_test.hpp"

namespace stem {

const std::vector<LabTestInfo>& lab_tests() {
  static const std::vector<LabTestInfo> tests = {
      {LabTest::bending, "three_point_bending", "bending", build_bending_rig, describe_bending_rig, false, "", "", "", 3,
       "beam theory at the fixed 80 mm span: F = 4 M / S with M ~ D^3 (the model is not run at other diameters)"},
      {LabTest::compression, "radial_compression", "compression", build_compression_rig, describe_compression_rig, false,
       "compression_diameter_mm", "compression_force_N", "", 1,
       "similarity: the lattice scaled whole, the segment's 20 mm length kept (force per length ~ D)"},
      {LabTest::tension, "axial_tension", "tension", build_tension_rig, describe_tension_rig, true,
       "tension_neck_diameter_mm", "tension_force_N", "tension_length_mm", 2,
       "similarity: the dog-bone scaled whole with its neck (stress x area ~ D^2)"},
      {LabTest::shear, "shear_fracture", "shear", build_shear_rig, describe_shear_rig, false, "shear_diameter_mm",
       "shear_force_N", "", 2, "similarity: the lattice scaled whole (stress x section ~ D^2)"},
  };
  return tests;
}

const LabTestInfo& lab_test_info(LabTest t) {
  for (const auto& i : lab_tests())
    if (i.kind == t) return i;
  throw std::logic_error("lab test missing from the registry");
}

const LabTestInfo* find_lab_test(const std::string& name) {
  for (const auto& i : lab_tests())
    if (name == i.name) return &i;
  return nullptr;
}

}  // namespace stem
