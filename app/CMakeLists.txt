# app: the stemcut command line, the front door only: it parses the arguments (CLI11), calls one
# function of studies/ (or its own mesh, break-map, benchmark and DOE commands) and prints.
add_library(stemcut_app STATIC commands.cpp bench_scale.cpp doe.cpp)
target_include_directories(stemcut_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stemcut_app PUBLIC stemcut_studies stemcut_scenario stemcut_machine stemcut_calibration)
add_executable(stemcut main.cpp operator_new.cpp)
target_link_libraries(stemcut PRIVATE stemcut_app CLI11::CLI11)
set_target_properties(stemcut PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
