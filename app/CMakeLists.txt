# app: the stemcut command-line program.
add_library(stemcut_app STATIC result_files.cpp scenario_reader.cpp lab_scenario.cpp commands.cpp format.cpp bench_scale.cpp physical_tests.cpp validate.cpp doe.cpp calibration_runs.cpp calibrate.cpp joint.cpp sweep.cpp compare.cpp plot_script.cpp wood.cpp gap.cpp gap_setup.cpp gap_report.cpp gap_selftest.cpp)
# validate draws its plots with scripts/plot_validation.py of this source tree
target_compile_definitions(stemcut_app PRIVATE STEMCUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(stemcut_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stemcut_app PUBLIC stemcut_stem stemcut_machine stemcut_calibration tomlplusplus::tomlplusplus)
add_executable(stemcut main.cpp)
target_link_libraries(stemcut PRIVATE stemcut_app CLI11::CLI11)
set_target_properties(stemcut PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The physics fingerprint (cmake/fingerprint.cmake): every source a `stemcut validate` child runs,
# that is the engine, the specimens and rigs, the bench and the app's run and validate code, but
# not the study commands that only read simulations (gap, calibrate, joint, sweep, compare, doe, wood).
file(GLOB_RECURSE STEMCUT_PHYSICS_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/sim/*.cpp ${PROJECT_SOURCE_DIR}/sim/*.hpp ${PROJECT_SOURCE_DIR}/stem/*.cpp
     ${PROJECT_SOURCE_DIR}/stem/*.hpp ${PROJECT_SOURCE_DIR}/machine/*.cpp ${PROJECT_SOURCE_DIR}/machine/*.hpp
     ${PROJECT_SOURCE_DIR}/calibration/csv.cpp ${PROJECT_SOURCE_DIR}/calibration/csv.hpp
     ${PROJECT_SOURCE_DIR}/app/*.cpp ${PROJECT_SOURCE_DIR}/app/*.hpp)
list(FILTER STEMCUT_PHYSICS_SOURCES EXCLUDE REGEX "/app/(gap[a-z_]*|calibrate|joint|sweep|compare|doe|wood)\\.(cpp|hpp)$")
list(SORT STEMCUT_PHYSICS_SOURCES)
string(REPLACE ";" "\n" _fp_lines "${STEMCUT_PHYSICS_SOURCES}")
file(WRITE ${PROJECT_BINARY_DIR}/generated/physics_sources.txt "${_fp_lines}\n")
set(_fp_extra "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_BUILD_TYPE} ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}")
add_custom_command(
  OUTPUT ${PROJECT_BINARY_DIR}/generated/physics_fingerprint.hpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${PROJECT_BINARY_DIR}/generated/physics_fingerprint.hpp
          -DLIST=${PROJECT_BINARY_DIR}/generated/physics_sources.txt -DROOT=${PROJECT_SOURCE_DIR} "-DEXTRA=${_fp_extra}"
          -P ${PROJECT_SOURCE_DIR}/cmake/fingerprint.cmake
  DEPENDS ${STEMCUT_PHYSICS_SOURCES} ${PROJECT_SOURCE_DIR}/cmake/fingerprint.cmake
  COMMENT "physics fingerprint")
add_custom_target(stemcut_physics_fingerprint DEPENDS ${PROJECT_BINARY_DIR}/generated/physics_fingerprint.hpp)
add_dependencies(stemcut_app stemcut_physics_fingerprint)
target_include_directories(stemcut_app PRIVATE ${PROJECT_BINARY_DIR}/generated)
