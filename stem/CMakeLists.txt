# stem: the specimen (packing, tissues, CKS defaults) and the virtual lab tests.
add_library(stemcut_stem STATIC packing.cpp dogbone.cpp specimen.cpp lattice_transfer.cpp curve_analysis.cpp section_quality.cpp fixtures.cpp
  lab_registry.cpp grain.cpp tissue.cpp lattice_moduli.cpp wood_derivation.cpp virtual_lattice_test.cpp
  lab_test.cpp bending_test.cpp compression_test.cpp tension_test.cpp shear_test.cpp)
target_link_libraries(stemcut_stem PUBLIC stemcut_sim)
