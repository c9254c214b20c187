# studies: what the commands do, one function each (studies/studies.hpp): a run, the validation,
# the calibrations, the sweep, the comparison of edges, the wood derivation, the gap diagnosis;
# their child runs, job lists, reports and result files.
add_library(stemcut_studies STATIC lab_run.cpp result_files.cpp validate.cpp calibration_runs.cpp calibrate.cpp joint.cpp
            sweep.cpp compare.cpp plot_script.cpp wood.cpp gap.cpp gap_setup.cpp gap_report.cpp gap_selftest.cpp run_stamp.cpp)
# the plots are drawn by scripts/*.py of this source tree
target_compile_definitions(stemcut_studies PRIVATE STEMCUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(stemcut_studies PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stemcut_studies PUBLIC stemcut_scenario stemcut_stem stemcut_machine stemcut_calibration)

# The physics fingerprint (cmake/fingerprint.cmake): every source a `stemcut validate` child runs,
# that is the engine, the specimens and rigs, the bench, the scenario readers, the front door and
# the run and validate studies, but not the studies that only read simulations (gap, calibrate,
# joint, sweep, compare, wood) nor the DOE tools.
file(GLOB_RECURSE STEMCUT_PHYSICS_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/sim/*.cpp ${PROJECT_SOURCE_DIR}/sim/*.hpp ${PROJECT_SOURCE_DIR}/stem/*.cpp
     ${PROJECT_SOURCE_DIR}/stem/*.hpp ${PROJECT_SOURCE_DIR}/machine/*.cpp ${PROJECT_SOURCE_DIR}/machine/*.hpp
     ${PROJECT_SOURCE_DIR}/calibration/csv.cpp ${PROJECT_SOURCE_DIR}/calibration/csv.hpp
     ${PROJECT_SOURCE_DIR}/scenario/*.cpp ${PROJECT_SOURCE_DIR}/scenario/*.hpp
     ${PROJECT_SOURCE_DIR}/studies/*.cpp ${PROJECT_SOURCE_DIR}/studies/*.hpp
     ${PROJECT_SOURCE_DIR}/app/*.cpp ${PROJECT_SOURCE_DIR}/app/*.hpp)
list(FILTER STEMCUT_PHYSICS_SOURCES EXCLUDE REGEX "/studies/(gap[a-z_]*|calibrate|joint|sweep|compare|wood)\\.(cpp|hpp)$")
list(FILTER STEMCUT_PHYSICS_SOURCES EXCLUDE REGEX "/app/doe\\.cpp$")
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
add_dependencies(stemcut_studies stemcut_physics_fingerprint)
target_include_directories(stemcut_studies PRIVATE ${PROJECT_BINARY_DIR}/generated)
