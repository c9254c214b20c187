# machine: the cutting bench as Bullet rigid bodies (issue 5). For now only the link target,
# so that the set-up and the build already prove Bullet (double precision) is found.
add_library(stemcut_machine STATIC bullet_precision.cpp cutter_mesh.cpp bench_parts.cpp induction_motor.cpp belt_drive.cpp bench.cpp coupling.cpp cutting_run.cpp fixture_clamp.cpp cut_pieces.cpp bench_mass.cpp)
target_include_directories(stemcut_machine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stemcut_machine PUBLIC PkgConfig::BULLET stemcut_sim stemcut_stem)
