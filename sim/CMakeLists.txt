# sim: the DEM engine. Depends on Eigen, FCL, HDF5, OpenMP; never on stem/ or machine/.
add_library(stemcut_sim STATIC
  material.cpp particles.cpp neighbor_grid.cpp bonds.cpp bond_kernel.cpp bond_kernel_avx2.cpp bond_kernel_avx512.cpp curve_csv.cpp triangle_mesh.cpp mass_properties.cpp bond_components.cpp walls.cpp revolution.cpp
  simulation.cpp selective_mass_scaling.cpp simulation_neighbours.cpp simulation_contacts.cpp simulation_clamps.cpp simulation_integration.cpp simulation_coast.cpp h5_output.cpp mesh_io.cpp units.cpp format.cpp large_pages.cpp)
target_include_directories(stemcut_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stemcut_sim PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE fcl hdf5::hdf5 assimp::assimp)

# The bond kernel's three builds (sim/bond_kernel.hpp): the same operations in the same order, no
# fused multiply-add, so that they agree bit for bit; the wide ones run only where the CPU has them.
set_source_files_properties(bond_kernel.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
set_source_files_properties(bond_kernel_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-ffp-contract=off")
set_source_files_properties(bond_kernel_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-ffp-contract=off")
