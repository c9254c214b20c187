# calibration: designs, response surfaces with ANOVA, optimisation to a target (above sim/ and
# stem/; it uses neither yet: the statistics stand alone).
add_library(stemcut_calibration STATIC sample_correlation.cpp design.cpp response_surface.cpp optimise.cpp job_queue.cpp joint_fit.cpp
            csv.cpp measured_data.cpp curve_features.cpp gap_map.cpp effects.cpp diagnosis.cpp simulator_spread.cpp synthetic_data.cpp findings.cpp gap_power.cpp)
target_include_directories(stemcut_calibration PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stemcut_calibration PUBLIC Eigen3::Eigen Boost::headers NLopt::nlopt PRIVATE libcsv::csv)
