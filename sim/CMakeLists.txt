# sim: the DEM engine. Depends on Eigen, FCL, HDF5, OpenMP; never on stem/ or machine/.
add_library(stemcut_sim STATIC
  material.cpp particles.cpp neighbor_grid.cpp bonds.cpp triangle_mesh.cpp mass_properties.cpp bond_components.cpp walls.cpp revolution.cpp
  simulation.cpp h5_output.cpp mesh_io.cpp units.cpp)
target_include_directories(stemcut_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stemcut_sim PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE fcl hdf5::hdf5 assimp::assimp)

