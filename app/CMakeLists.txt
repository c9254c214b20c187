# app: the stemcut command-line program.
add_library(stemcut_app STATIC scenario_reader.cpp lab_scenario.cpp commands.cpp physical_tests.cpp validate.cpp doe.cpp calibration_runs.cpp calibrate.cpp joint.cpp sweep.cpp compare.cpp plot_script.cpp wood.cpp gap.cpp)
# validate draws its plots with scripts/plot_validation.py of this source tree
target_compile_definitions(stemcut_app PRIVATE STEMCUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(stemcut_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stemcut_app PUBLIC stemcut_stem stemcut_machine stemcut_calibration tomlplusplus::tomlplusplus)
add_executable(stemcut main.cpp)
target_link_libraries(stemcut PRIVATE stemcut_app CLI11::CLI11)
set_target_properties(stemcut PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
