add_executable(stemcut_tests
  test_main.cpp test_hertz.cpp test_tangential.cpp test_rolling_resistance.cpp test_bond.cpp test_bond_softening.cpp test_bond_rate.cpp test_csv.cpp test_result_files.cpp test_beam.cpp
  test_energy.cpp test_grid.cpp test_rebuild_clearance.cpp test_mesh.cpp test_stem.cpp test_scenario.cpp test_machine.cpp
  test_balance.cpp test_lab.cpp test_refined_band.cpp test_doe.cpp test_joint.cpp test_job_queue.cpp test_cutter.cpp test_bench.cpp
  test_coupling.cpp test_cutting.cpp test_mass_properties.cpp test_clamp.cpp
  test_section_quality.cpp test_grain.cpp test_gap.cpp test_diagnosis.cpp test_simulator_spread.cpp test_findings.cpp test_mass_scaling.cpp
  test_spin_rebuild.cpp test_coast.cpp test_allocation.cpp test_bond_kernel.cpp test_studies.cpp test_run_stamp.cpp test_large_pages.cpp)
target_link_libraries(stemcut_tests PRIVATE stemcut_studies stemcut_scenario stemcut_machine Catch2::Catch2)
# Tests read scenarios/ relative to the repository root.
# --warn NoTests: a ctest entry whose name matches no test case fails instead of passing empty
# (a ';' in a test case's name splits it into two such entries: keep ';' out of the names).
catch_discover_tests(stemcut_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} EXTRA_ARGS --warn NoTests)
# The hidden coupled cutting tests (tests/test_cutting.cpp), some 2 min on one core: label `slow`.
add_test(NAME slow.cutting_thin_wood_stem COMMAND stemcut_tests "[cutting]" WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(slow.cutting_thin_wood_stem PROPERTIES LABELS slow)
# The study's bending test through a refined band against the uniform stem (tests/test_refined_band.cpp), some 4 min.
add_test(NAME slow.bending_through_a_refined_band COMMAND stemcut_tests "[band][slow]" WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(slow.bending_through_a_refined_band PROPERTIES LABELS slow)

# The command line end to end: a reduced run, its files read back by independent readers.
set(TINY_OUT ${PROJECT_BINARY_DIR}/test_out/tiny_bending)
add_test(NAME cli.run_tiny_bending
  COMMAND ${PROJECT_BINARY_DIR}/stemcut run scenarios/tests/reduced/bending.toml --out ${TINY_OUT}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.run_tiny_bending PROPERTIES FIXTURES_SETUP tiny_run
  PASS_REGULAR_EXPRESSION "peak force.*fractured: yes")
add_test(NAME output.h5py_reads_layout COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_output.py ${TINY_OUT})
set_tests_properties(output.h5py_reads_layout PROPERTIES FIXTURES_REQUIRED tiny_run)
add_test(NAME output.h5dump_reads_layout COMMAND h5dump -H ${TINY_OUT}/run.h5)
set_tests_properties(output.h5dump_reads_layout PROPERTIES FIXTURES_REQUIRED tiny_run
  PASS_REGULAR_EXPRESSION "DATASET \"bond_breaks\".*DATASET \"curve\"")
# Density scaling of the dog-bone (docs/engine.md, "Density scaling"): the reduced tension run at
# s = 4 passes the rate check (the half-speed peak within 2 %, the true-inertia peak within 1 %:
# exit 0), and at s = 64 the same check fails (exit 1) and says which limit it missed.
add_test(NAME cli.scaled_tension_passes_the_rate_check
  COMMAND ${PROJECT_BINARY_DIR}/stemcut run scenarios/tests/reduced/tension.toml --set solver.mass_scaling=4 --rate-check
          --threads 1 --out ${PROJECT_BINARY_DIR}/test_out/tension_scaled_4
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.scaled_tension_passes_the_rate_check PROPERTIES
  PASS_REGULAR_EXPRESSION "QUASI-STATIC.*SCALING HARMLESS")
add_test(NAME cli.overscaled_tension_fails_the_rate_check
  COMMAND sh -c "'${PROJECT_BINARY_DIR}/stemcut' run scenarios/tests/reduced/tension.toml --set solver.mass_scaling=64 --rate-check \
                 --threads 1 --out '${PROJECT_BINARY_DIR}/test_out/tension_scaled_64'; echo \"exit $?\""
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.overscaled_tension_fails_the_rate_check PROPERTIES
  PASS_REGULAR_EXPRESSION "scaling changes the result: lower solver.mass_scaling.*exit 1")
add_test(NAME cli.bad_unit_is_one_clear_error
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "bad_unit.toml: key 'test.speed' = 'fast': 'fast' does not start with a number"
          ${PROJECT_BINARY_DIR}/stemcut run ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_unit.toml
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.missing_scenario_is_one_clear_error
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "no_such.toml: cannot open"
          ${PROJECT_BINARY_DIR}/stemcut run no_such.toml
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# a value the command line does not allow: the same one error and exit 2 (not CLI11's own codes)
add_test(NAME cli.bench_unknown_bond_stores_is_one_clear_error
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "bond-stores: bogus not in .automatic,cached,streamed."
          ${PROJECT_BINARY_DIR}/stemcut bench --bond-stores bogus
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.bench_large_pages_without_scale_is_one_clear_error
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "bench --large-pages: only with --scale"
          ${PROJECT_BINARY_DIR}/stemcut bench --large-pages off
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.unknown_option_is_one_clear_error
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "The following argument was not expected: --no-such-option"
          ${PROJECT_BINARY_DIR}/stemcut run scenarios/bending.toml --no-such-option
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# stemcut validate end to end on the reduced scenarios, every physical specimen included, plots too.
set(VAL_OUT ${PROJECT_BINARY_DIR}/test_out/validate)
add_test(NAME cli.validate_reduced_per_specimen
  COMMAND ${PROJECT_BINARY_DIR}/stemcut validate --scenarios scenarios/tests/reduced
          --reference scenarios/reference/table7_physical_tests.csv --per-specimen --threads 1 --out ${VAL_OUT}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.validate_reduced_per_specimen PROPERTIES FIXTURES_SETUP validate_run
  PASS_REGULAR_EXPRESSION "Specimen by specimen.*wrote")
add_test(NAME output.validate_tables_and_plots COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_validate.py ${VAL_OUT})
set_tests_properties(output.validate_tables_and_plots PROPERTIES FIXTURES_REQUIRED validate_run)
# A table saved by a spreadsheet (CR LF line endings) reads as any other.
add_test(NAME cli.doe_fit_reads_a_crlf_table
  COMMAND ${PROJECT_BINARY_DIR}/stemcut doe fit ${CMAKE_CURRENT_SOURCE_DIR}/data/doe_table_crlf.csv --response force --model linear
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.doe_fit_reads_a_crlf_table PROPERTIES PASS_REGULAR_EXPRESSION "A +2\\.1250")

# stemcut gap end to end on the reduced scenarios and the study's measured data; then resumed
# from its cache (nothing simulated again), and a bad measured file refused before any run.
set(GAP_OUT ${PROJECT_BINARY_DIR}/test_out/gap)
add_test(NAME cli.gap_reduced_map
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_gap_runs_twice.sh ${PROJECT_BINARY_DIR}/stemcut scenarios/tests/gap_map_reduced.toml ${GAP_OUT}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.gap_reduced_map PROPERTIES FIXTURES_SETUP gap_run
  PASS_REGULAR_EXPRESSION "1/1\\] base done.*The largest gaps.*1/1\\] base already done \\(resumed\\).*wrote")
add_test(NAME output.gap_map_reads_back COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_gap.py ${GAP_OUT})
set_tests_properties(output.gap_map_reads_back PROPERTIES FIXTURES_REQUIRED gap_run)
# The job-list route: the base model written as a job list, run by the shell as GNU parallel or a
# Slurm array would, then collected by the same command.
set(GAP_JL ${PROJECT_BINARY_DIR}/test_out/gap_job_list)
add_test(NAME cli.gap_job_list_runs_and_collects
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_gap_job_list.sh ${PROJECT_BINARY_DIR}/stemcut ${GAP_JL}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.gap_job_list_runs_and_collects PROPERTIES
  PASS_REGULAR_EXPRESSION "1 of 1 validations to do, written to.*The largest gaps.*wrote")
# The whole diagnosis (the effect library's level simulations, the fits, the simulator's check),
# run twice: the second re-simulates nothing. Then the blind self-test on the same cache, its
# ten cases (none and each of the nine effects): the right effect first in at least 9 of 10
# (the issue's target; docs/gap.md), the no-effect case "none", and the files read back.
# The file measures the simulator's own spread: 21 simulations of the base and the levels, 4 spread runs.
set(GAP_DIAG ${PROJECT_BINARY_DIR}/test_out/gap_diagnosis)
add_test(NAME cli.gap_reduced_diagnosis
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_gap_runs_twice.sh ${PROJECT_BINARY_DIR}/stemcut scenarios/tests/gap_reduced.toml ${GAP_DIAG}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.gap_reduced_diagnosis PROPERTIES FIXTURES_SETUP gap_diagnosis
  PASS_REGULAR_EXPRESSION "25/25\\] .* done.*answer: .*effects.csv.*already done \\(resumed\\).*answer: ")
add_test(NAME output.gap_diagnosis_reads_back COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_diagnosis.py ${GAP_DIAG})
set_tests_properties(output.gap_diagnosis_reads_back PROPERTIES FIXTURES_REQUIRED gap_diagnosis)
add_test(NAME cli.gap_selftest_reduced
  COMMAND ${PROJECT_BINARY_DIR}/stemcut gap selftest scenarios/tests/gap_reduced.toml --cases 10 --seed 1
          --out ${GAP_DIAG}/selftest --cache ${GAP_DIAG}/cache
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.gap_selftest_reduced PROPERTIES FIXTURES_REQUIRED gap_diagnosis
  PASS_REGULAR_EXPRESSION "case 1: truth none -> answer none \\(right\\).*right effect first: (9|10) of 10")
add_test(NAME cli.gap_selftest_reduced_scatter
  COMMAND ${PROJECT_BINARY_DIR}/stemcut gap selftest scenarios/tests/gap_reduced_scatter.toml --cases 2 --seed 1
          --out ${PROJECT_BINARY_DIR}/test_out/gap_scatter/selftest --cache ${PROJECT_BINARY_DIR}/test_out/gap_scatter/cache
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# A fresh draw of a scattered model is not a gap: case 1 (no effect, ten specimens each their own
# draw) must be answered none against the model's mean.
set_tests_properties(cli.gap_selftest_reduced_scatter PROPERTIES
  PASS_REGULAR_EXPRESSION "case 1: truth none -> answer none \\(right\\).*right effect first: 2 of 2")
# The cutting bench as a fifth test of the diagnosis (gap.cutting): the reduced cut beside the
# reduced lab tests, run twice (the second finds the cuts and validations in the cache), the map
# and the report read back.
set(GAP_CUT ${PROJECT_BINARY_DIR}/test_out/gap_cutting)
add_test(NAME cli.gap_cutting_reduced
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_gap_runs_twice.sh ${PROJECT_BINARY_DIR}/stemcut scenarios/tests/gap_cutting_reduced.toml ${GAP_CUT}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.gap_cutting_reduced PROPERTIES FIXTURES_SETUP gap_cutting
  PASS_REGULAR_EXPRESSION "5 test\\(s\\) \\(bending, compression, tension, shear, cutting\\).*base cutting done.*answer: .*base cutting already done \\(resumed\\).*answer: ")
add_test(NAME output.gap_cutting_reads_back COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_gap_cutting.py ${GAP_CUT})
set_tests_properties(output.gap_cutting_reads_back PROPERTIES FIXTURES_REQUIRED gap_cutting)
add_test(NAME cli.gap_cutting_job_list_and_resume
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_gap_cut_job_list.sh ${PROJECT_BINARY_DIR}/stemcut ${PROJECT_BINARY_DIR}/test_out/gap_cutting_job_list
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.gap_cutting_job_list_and_resume PROPERTIES
  PASS_REGULAR_EXPRESSION "4 of 4 runs \\(validations and cuts\\) to do, written to.*base cutting already done \\(resumed\\).*answer: .*the base's cut taken away.*\\] base already done \\(resumed\\).*\\] base cutting done.*answer: ")
# The self-test with the cut among its tests: the no-effect case and a tester's lag (which the
# cut does not show) answered right, the base and its level shared with the run above.
add_test(NAME cli.gap_selftest_cutting_reduced
  COMMAND ${PROJECT_BINARY_DIR}/stemcut gap selftest scenarios/tests/gap_cutting_reduced.toml --cases 2 --seed 1
          --out ${GAP_CUT}/selftest --cache ${GAP_CUT}/cache
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.gap_selftest_cutting_reduced PROPERTIES FIXTURES_REQUIRED gap_cutting
  PASS_REGULAR_EXPRESSION "case 1: truth none -> answer none \\(right\\).*case 2: truth sensor_lowpass .*answer sensor_lowpass \\(right\\).*the cut: scenarios/tests/reduced/cutting.toml")
foreach(bad IN ITEMS "missing|gap.cutting' = .*cuting.toml: no such cutting scenario"
                     "bad_set|gap.cutting_set' = stem.band_rings 6: each entry KEY=VALUE"
                     "unknown_key|key 'stem.band_ringz' = 6: unknown key")
  string(REPLACE "|" ";" parts "${bad}")
  list(GET parts 0 name)
  list(GET parts 1 re)
  add_test(NAME cli.gap_cutting_${name}_is_one_clear_error
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "${re}"
            ${PROJECT_BINARY_DIR}/stemcut gap ${CMAKE_CURRENT_SOURCE_DIR}/data/gap_cutting_${name}.toml --measured scenarios/measured/cao2024
            --out ${PROJECT_BINARY_DIR}/test_out/gap_cutting_${name} --cache ${PROJECT_BINARY_DIR}/test_out/gap_cutting_${name}/cache
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
# The rate of loading's keys come together: a sensitivity without its reference time is one error.
add_test(NAME cli.rate_of_loading_without_reference_time_is_one_clear_error
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "key 'rate_of_loading.reference_time': missing \\(required\\)"
          ${PROJECT_BINARY_DIR}/stemcut run scenarios/tests/reduced/cutting.toml --set rate_of_loading.sensitivity=0.1
          --out ${PROJECT_BINARY_DIR}/test_out/rate_incomplete
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The single-shear reading's files resolve (scenarios/single_shear/: links to the lab tests, its
# shear, the joint file and its factors): the joint writes its design's job list.
add_test(NAME cli.single_shear_joint_writes_its_job_list
  COMMAND ${PROJECT_BINARY_DIR}/stemcut joint scenarios/single_shear/joint.toml
          --job-list ${PROJECT_BINARY_DIR}/test_out/single_shear_joint/jobs.txt --out ${PROJECT_BINARY_DIR}/test_out/single_shear_joint
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.single_shear_joint_writes_its_job_list PROPERTIES
  PASS_REGULAR_EXPRESSION "9 of 9 validations of the four tests to do, written to")
# The single-shear file stays the double shear's copy but for its planes and speed.
add_test(NAME output.single_shear_scenario_matches_the_double_shear
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_single_shear_copy.sh
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The shear fixture's planes: 1 or 2, anything else one error naming the key.
add_test(NAME cli.shear_planes_3_is_one_clear_error
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "key 'test.shear_planes' = 3: out of range: must be an integer from 1 to 2"
          ${PROJECT_BINARY_DIR}/stemcut run scenarios/tests/reduced/shear.toml --set test.shear_planes=3
          --out ${PROJECT_BINARY_DIR}/test_out/shear_planes_3
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.gap_unknown_effect_is_one_clear_error
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "gap_unknown_effect.toml: effects.try: unknown effect 'bark' \\(the library: anisotropy"
          ${PROJECT_BINARY_DIR}/stemcut gap ${CMAKE_CURRENT_SOURCE_DIR}/data/gap_unknown_effect.toml --measured scenarios/measured/cao2024
          --out ${PROJECT_BINARY_DIR}/test_out/gap_bad_effect --cache ${PROJECT_BINARY_DIR}/test_out/gap_bad_effect/cache
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.gap_spread_of_one_run_is_one_clear_error
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "gap_spread_one_run.toml: spread.runs = 1: a spread needs at least 2 runs"
          ${PROJECT_BINARY_DIR}/stemcut gap ${CMAKE_CURRENT_SOURCE_DIR}/data/gap_spread_one_run.toml --measured scenarios/measured/cao2024
          --out ${PROJECT_BINARY_DIR}/test_out/gap_bad_spread --cache ${PROJECT_BINARY_DIR}/test_out/gap_bad_spread/cache
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.gap_selftest_draws_above_specimens_is_one_clear_error
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "gap_selftest_draws_too_many.toml: selftest.draws = 6: at most selftest.specimens"
          ${PROJECT_BINARY_DIR}/stemcut gap selftest ${CMAKE_CURRENT_SOURCE_DIR}/data/gap_selftest_draws_too_many.toml --cases 2
          --out ${PROJECT_BINARY_DIR}/test_out/gap_bad_draws --cache ${PROJECT_BINARY_DIR}/test_out/gap_bad_draws/cache
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.gap_unknown_test_is_one_clear_error
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "measured_unknown_test/specimens.csv:3: column 'test': 'three_point_bend' is not a test"
          ${PROJECT_BINARY_DIR}/stemcut gap scenarios/tests/gap_reduced.toml --measured ${CMAKE_CURRENT_SOURCE_DIR}/data/measured_unknown_test
          --out ${PROJECT_BINARY_DIR}/test_out/gap_bad --cache ${PROJECT_BINARY_DIR}/test_out/gap_bad/cache
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.parameter_file_with_other_tables_is_one_clear_error
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "bad_parameters.toml: table 'test': a parameter file holds only the tables \\[bond\\]"
          ${PROJECT_BINARY_DIR}/stemcut validate --parameters ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_parameters.toml
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.bad_value_in_parameter_file_names_that_file
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "bad_parameter_value.toml: key 'bond.normal_stiffness'"
          ${PROJECT_BINARY_DIR}/stemcut validate --parameters ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_parameter_value.toml
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

add_test(NAME cli.validate_only_unknown_test_is_one_clear_error
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "validate --only: 'cutting' is not a lab test \\(bending, compression, tension, shear\\)"
          ${PROJECT_BINARY_DIR}/stemcut validate --only cutting --out ${PROJECT_BINARY_DIR}/test_out/validate_only_bad
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The isotropic lattice is unchanged by the wood code: its reduced compression curve, byte for byte,
# against the one the code before the change wrote (tests/data/reference/README.md).
set(ISO_OUT ${PROJECT_BINARY_DIR}/test_out/isotropic_compression)
add_test(NAME regression.isotropic_compression_curve_is_unchanged
  COMMAND sh -c "'${PROJECT_BINARY_DIR}/stemcut' run scenarios/tests/reduced/isotropic_compression.toml --threads 1 --out '${ISO_OUT}' >/dev/null && cmp '${ISO_OUT}/curve.csv' '${CMAKE_CURRENT_SOURCE_DIR}/data/reference/isotropic_reduced_compression_curve.csv'"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The bond outputs, stiffnesses and dampers in single precision (sim/bonds.hpp) moved the stored
# curve by round-off only: today's within 1e-6 of the peak of the one the all-double code wrote
# (8.05e-9 when the change was made; tests/data/reference/README.md).
add_test(NAME regression.isotropic_compression_curve_within_round_off_of_the_double_outputs
  COMMAND sh -c "'${PROJECT_BINARY_DIR}/stemcut' run scenarios/tests/reduced/isotropic_compression.toml --threads 1 --out '${ISO_OUT}_vs_double' >/dev/null && /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/check_curves_close.py' '${ISO_OUT}_vs_double/curve.csv' '${CMAKE_CURRENT_SOURCE_DIR}/data/reference/isotropic_reduced_compression_curve_double_outputs.csv' 1e-6"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# `stemcut run --parameters`: the wood scenario with the isotropic parameter file laid over it is the
# isotropic scenario, byte for byte (the same stored curve as above).
set(ISO_PAR_OUT ${PROJECT_BINARY_DIR}/test_out/isotropic_compression_by_parameters)
add_test(NAME cli.run_with_a_parameter_file_is_that_scenario
  COMMAND sh -c "'${PROJECT_BINARY_DIR}/stemcut' run scenarios/tests/reduced/compression.toml --parameters scenarios/parameters/isotropic.toml --threads 1 --out '${ISO_PAR_OUT}' >/dev/null 2>&1 && cmp '${ISO_PAR_OUT}/curve.csv' '${CMAKE_CURRENT_SOURCE_DIR}/data/reference/isotropic_reduced_compression_curve.csv'"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The stem as wood: a bad grain ratio, Hankinson exponent, Weibull shape, softening or compressive strength ratio or friction angle is one clear error naming
# the file and the key, before any output exists.
foreach(case IN ITEMS "bad_grain_ratio|bond.across_grain.normal_strength_ratio' = 1.5: out of range: must be > 0 and <= 1"
                      "bad_hankinson_exponent|bond.hankinson_exponent.shear_strength' = 0: out of range: must be > 0"
                      "bad_weibull_shape|tissue.phloem.weibull_shape' = -2: out of range: must be > 0"
                      "bad_softening_ratio|bond.softening_ratio' = 0.5: out of range: must be >= 1 and <= 20"
                      "bad_across_grain_softening|bond.across_grain.softening_ratio' = 6: out of range: must be >= 1 and <= 4"
                      "bad_compressive_strength_ratio|bond.compressive_strength_ratio' = -1: out of range: must be >= 0 and <= 20"
                      "bad_friction_angle|bond.friction_angle' = '75 deg': out of range: must be >= 0 rad and < 1.0472 rad"
                      "bad_crushing_plateau|bond.crushing' = plateau: a crushing plateau needs its stress")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 message)
  set(out_dir ${PROJECT_BINARY_DIR}/test_out/${name})
  add_test(NAME cli.${name}_is_one_clear_error
    COMMAND sh -c "rm -rf '${out_dir}' && sh '${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh' \"${name}.toml: key '${message}\" \
                   '${PROJECT_BINARY_DIR}/stemcut' validate --parameters '${CMAKE_CURRENT_SOURCE_DIR}/data/${name}.toml' \
                   --scenarios scenarios/tests/reduced --reference scenarios/reference/table7_physical_tests.csv --out '${out_dir}' && test ! -e '${out_dir}'"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()

# stemcut doe: the study's Box-Behnken table through the command line, and its files.
add_test(NAME cli.doe_fit_table3
  COMMAND ${PROJECT_BINARY_DIR}/stemcut doe fit scenarios/reference/table3_box_behnken.csv --response FB_N
          --out ${PROJECT_BINARY_DIR}/test_out/doe_table3
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.doe_fit_table3 PROPERTIES FIXTURES_SETUP doe_run
  PASS_REGULAR_EXPRESSION "ks\\*Rb +1317\\.69.*R\\^2 0\\.9879")
add_test(NAME output.doe_files_have_table5_names
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_doe_names.py
          ${PROJECT_BINARY_DIR}/test_out/doe_table3)
set_tests_properties(output.doe_files_have_table5_names PROPERTIES FIXTURES_REQUIRED doe_run)
add_test(NAME cli.doe_missing_response_is_one_clear_error
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "table3_box_behnken.csv: no column 'FB' \\(the --response column\\)"
          ${PROJECT_BINARY_DIR}/stemcut doe fit scenarios/reference/table3_box_behnken.csv --response FB
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# stemcut calibrate on the reduced scenarios: the sequence, resume, a failed run, the job list.
add_test(NAME cli.calibrate_reduced_resume_and_job_list
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_calibrate.sh ${PROJECT_BINARY_DIR}/stemcut ${PROJECT_BINARY_DIR}/test_out/calibrate
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# stemcut joint on the reduced scenarios: design, surrogates, the optima simulated, resume,
# a failed run excluded, the job list; and a weight on an unpublished slope is one clear error.
add_test(NAME cli.joint_reduced_resume_and_job_list
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_joint.sh ${PROJECT_BINARY_DIR}/stemcut ${PROJECT_BINARY_DIR}/test_out/joint
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.joint_weight_on_unpublished_slope_is_one_clear_error
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh
          "joint_bad_weight.toml: weights.tension_slope: no physical slope is published for that test"
          ${PROJECT_BINARY_DIR}/stemcut joint ${CMAKE_CURRENT_SOURCE_DIR}/data/joint_bad_weight.toml --out ${PROJECT_BINARY_DIR}/test_out/joint_bad
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Sweeps on real schedulers: the reduced calibration's job list as a Slurm job array on a
# single-node Slurm in a private network namespace, and under GNU parallel, both collected by
# `stemcut calibrate` (skipped where Slurm, parallel or a namespace is not available).
add_test(NAME cli.job_list_on_slurm_and_gnu_parallel
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_slurm_job_array.sh ${PROJECT_BINARY_DIR}/stemcut ${PROJECT_BINARY_DIR}/test_out/slurm
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.job_list_on_slurm_and_gnu_parallel PROPERTIES SKIP_RETURN_CODE 77)

# stemcut sweep on the reduced bending test: every run, the table, the crossing of the target.
add_test(NAME cli.sweep_reduced
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_sweep.sh ${PROJECT_BINARY_DIR}/stemcut ${PROJECT_BINARY_DIR}/test_out/sweep
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# A coupled cutting run end to end on the reduced scenario (a thin stem, fast feed): it
# completes, cuts (bonds break) and writes its tables; a missing cutter mesh is one clear error.
add_test(NAME cli.cutting_reduced_runs_and_cuts
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_cutting.sh ${PROJECT_BINARY_DIR}/stemcut ${PROJECT_BINARY_DIR}/test_out/cutting
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# Coasting in a cut: the reduced cut from 1 mm away coasts part of its approach and cuts within
# 0.1 % of the same run stepped throughout.
add_test(NAME cli.cutting_reduced_coasts_its_approach_to_the_same_cut
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_coast_cut.sh ${PROJECT_BINARY_DIR}/stemcut ${PROJECT_BINARY_DIR}/test_out/cutting_coast
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.cutting_reduced_with_band_severs_at_the_blade
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_band_cut.sh ${PROJECT_BINARY_DIR}/stemcut ${PROJECT_BINARY_DIR}/test_out/cutting_band
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.cutting_unparted_has_no_faces
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_unparted_cut.sh ${PROJECT_BINARY_DIR}/stemcut ${PROJECT_BINARY_DIR}/test_out/cutting_unparted
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME output.cutting_h5py_reads_layout
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_output.py ${PROJECT_BINARY_DIR}/test_out/cutting)
set_tests_properties(cli.cutting_reduced_runs_and_cuts PROPERTIES FIXTURES_SETUP cutting_run)
set_tests_properties(output.cutting_h5py_reads_layout PROPERTIES FIXTURES_REQUIRED cutting_run
  ENVIRONMENT "EXPECT_PARTS=cutter,frame,rail_left,rail_right,carriage,clamp,driven_pulley,driver_pulley,belt")
# The reduced runs' results held against stored values (tests/data/stored_results.csv): a change
# that moves a peak by more than 1 % fails here until the stored value is updated on purpose.
add_test(NAME regression.reduced_results_match_stored
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_stored_results.py ${CMAKE_CURRENT_SOURCE_DIR}/data/stored_results.csv ${PROJECT_BINARY_DIR}/test_out)
set_tests_properties(regression.reduced_results_match_stored PROPERTIES FIXTURES_REQUIRED "validate_run;cutting_run")
add_test(NAME cli.compare_reduced_table_findings_resume_and_job_list
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_compare.sh ${PROJECT_BINARY_DIR}/stemcut ${PROJECT_BINARY_DIR}/test_out/compare
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.compare_repeats_with_scatter_give_spreads_and_verdicts
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_compare_repeats.sh ${PROJECT_BINARY_DIR}/stemcut ${PROJECT_BINARY_DIR}/test_out/compare_repeats
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.compare_repeats_without_scatter_is_one_clear_error
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "compare_repeats_without_scatter.toml: key 'compare.repeats' = 3: repeats differ only in bond.scatter_seed, and .*cutting.toml .*has no strength scatter"
          ${PROJECT_BINARY_DIR}/stemcut compare ${CMAKE_CURRENT_SOURCE_DIR}/data/compare_repeats_without_scatter.toml
          --out ${PROJECT_BINARY_DIR}/test_out/compare_bad_repeats
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The fixture and the refined band against the blade's path (issue 14): one clear error each.
set(CUT_REDUCED ${PROJECT_SOURCE_DIR}/scenarios/tests/reduced/cutting.toml)
add_test(NAME cli.jaws_in_the_blade_path_is_one_clear_error
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "the clamp's jaws \\(to x -11.5 mm\\) reach the blade's path \\(from x -12 mm\\): the lever from the jaws to the blade must be positive"
          ${PROJECT_BINARY_DIR}/stemcut run ${CUT_REDUCED} --set "cutting.clamp_length=\"13.5 mm\"" --out ${PROJECT_BINARY_DIR}/test_out/jaws_in_path
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# A band into the jaws (nominally above them, from -14.95 mm; whole coarse layers take it to
# -15.82 mm, into the jaws to -15 mm): on compliant pads it runs, and the log gives the pads' springs
# by held volume (machine/fixture_clamp.hpp); and the stem on pads coasts to the blade (its one step
# taken as a drift, sim/simulation_coast.cpp: 4 s; stepped, 160 s)
set(PAD_JAWS_OUT ${PROJECT_BINARY_DIR}/test_out/band_in_compliant_jaws)
add_test(NAME cli.band_into_compliant_jaws_runs_and_says_so
  COMMAND sh -c "'${PROJECT_BINARY_DIR}/stemcut' run '${CUT_REDUCED}' --set 'stem.band_width=\"8.9 mm\"' --set cutting.clamp_stiffness_N_per_m=1e6 --set 'cutting.max_travel=\"0.05 mm\"' --out '${PAD_JAWS_OUT}' > '${PAD_JAWS_OUT}.log' 2>&1 && grep -q \"note: the jaws hold [0-9]* of the refined band's spheres; the pads' springs, a stiffness per unit of held volume, sum to [0-9.e+]* N/m\" '${PAD_JAWS_OUT}.log' && grep -q '^status,complete' '${PAD_JAWS_OUT}/summary.csv' && grep -q '^dem_steps_coasted,[1-9]' '${PAD_JAWS_OUT}/summary.csv'"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# ... and with rigid jaws it runs, saying that the jaws hold the band's spheres (a short run: 4 s)
set(RIGID_JAWS_OUT ${PROJECT_BINARY_DIR}/test_out/band_in_rigid_jaws)
add_test(NAME cli.band_into_rigid_jaws_runs_and_says_so
  COMMAND sh -c "'${PROJECT_BINARY_DIR}/stemcut' run '${CUT_REDUCED}' --set 'stem.band_width=\"8.9 mm\"' --set 'cutting.max_travel=\"0.05 mm\"' --out '${RIGID_JAWS_OUT}' > '${RIGID_JAWS_OUT}.log' 2>&1 && grep -q \"note: the jaws hold [0-9]* of the refined band's spheres\" '${RIGID_JAWS_OUT}.log' && grep -q '^status,complete' '${RIGID_JAWS_OUT}/summary.csv'"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.band_narrower_than_the_blade_is_one_clear_error
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "the refined band's breakable part \\(x -11.33 to -9.082 mm, two band layers inside its ends\\) must hold the blade's path through the stem \\(x -12 to -9 mm\\)"
          ${PROJECT_BINARY_DIR}/stemcut run ${CUT_REDUCED} --set "stem.band_width=\"2 mm\"" --out ${PROJECT_BINARY_DIR}/test_out/band_narrow
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME output.paraview_renders_the_reduced_cut
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_paraview.sh ${PROJECT_BINARY_DIR}/test_out/cutting
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(output.paraview_renders_the_reduced_cut PROPERTIES FIXTURES_REQUIRED cutting_run SKIP_RETURN_CODE 77)
add_test(NAME cli.breakmap_draws_the_maps
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_breakmap.sh ${PROJECT_BINARY_DIR}/stemcut ${PROJECT_BINARY_DIR}/test_out/cutting
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.breakmap_draws_the_maps PROPERTIES FIXTURES_REQUIRED cutting_run)
add_test(NAME output.cutting_h5dump_reads_breaks COMMAND h5dump -H -d /bond_breaks ${PROJECT_BINARY_DIR}/test_out/cutting/run.h5)
set_tests_properties(output.cutting_h5dump_reads_breaks PROPERTIES FIXTURES_REQUIRED cutting_run
  PASS_REGULAR_EXPRESSION "twist_term")
add_test(NAME cli.cutting_clamp_grip_surface_holds_the_outer_ring
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_clamp_grip.sh ${PROJECT_BINARY_DIR}/stemcut ${PROJECT_BINARY_DIR}/test_out grip
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.cutting_top_clamp_holds_the_free_end_too
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_clamp_grip.sh ${PROJECT_BINARY_DIR}/stemcut ${PROJECT_BINARY_DIR}/test_out top
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The cutting scenarios take the lab tests' parameter files (the joint set's reference_particle_radius
# included): the reduced cut runs to the end with it, and run.h5's scenario text records the overlay.
set(CUT_PAR_OUT ${PROJECT_BINARY_DIR}/test_out/cutting_joint_wood)
add_test(NAME cli.cutting_takes_the_joint_parameter_file
  COMMAND sh -c "'${PROJECT_BINARY_DIR}/stemcut' run scenarios/tests/reduced/cutting.toml --parameters scenarios/parameters/joint_wood.toml --threads 1 --out '${CUT_PAR_OUT}' >/dev/null 2>&1 && grep -q '^status,complete' '${CUT_PAR_OUT}/summary.csv' && h5dump -A '${CUT_PAR_OUT}/run.h5' | grep -q 'parameters from scenarios/parameters/joint_wood.toml'"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.cutting_top_clamp_past_the_cut_is_one_clear_error
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "key 'cutting.top_clamp_length': the top clamp must end above the cut plane"
          ${PROJECT_BINARY_DIR}/stemcut run scenarios/tests/reduced/cutting.toml --out ${PROJECT_BINARY_DIR}/test_out/top_bad --set "cutting.top_clamp_length=\"40 mm\""
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.compare_missing_scenario_is_one_clear_error
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "compare_missing_scenario.toml: key 'compare.scenario' = .*no_such_cutting.toml: no such scenario file"
          ${PROJECT_BINARY_DIR}/stemcut compare ${CMAKE_CURRENT_SOURCE_DIR}/data/compare_missing_scenario.toml --out ${PROJECT_BINARY_DIR}/test_out/compare_bad
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.cutting_missing_mesh_is_one_clear_error
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "cutting_missing_mesh.toml: key 'cutter.mesh' = .no_such_cutter.obj.: mesh file .*no_such_cutter.obj' does not exist"
          ${PROJECT_BINARY_DIR}/stemcut run ${CMAKE_CURRENT_SOURCE_DIR}/data/cutting_missing_mesh.toml
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Softening bonds: the damage of every bond in every snapshot of run.h5, and in the XDMF.
set(SOFT_OUT ${PROJECT_BINARY_DIR}/test_out/softening_bending)
add_test(NAME output.softening_damage_in_run_h5
  COMMAND sh -c "'${PROJECT_BINARY_DIR}/stemcut' run scenarios/tests/reduced/bending.toml --threads 1 --set bond.softening_ratio=2 --out '${SOFT_OUT}' >/dev/null && /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/check_softening_output.py' '${SOFT_OUT}'"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# scripts/cut_breaks.py (docs/machine.md's fixture table) on the reduced cut: one row, every column
# filled, the breaks counted at the blade (tests/check_output.py requires 80 % there).
add_test(NAME output.cut_breaks_tabulates_the_reduced_cut
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/cut_breaks.py reduced=${PROJECT_BINARY_DIR}/test_out/cutting)
set_tests_properties(output.cut_breaks_tabulates_the_reduced_cut PROPERTIES FIXTURES_REQUIRED cutting_run
  PASS_REGULAR_EXPRESSION "\\| reduced \\| [0-9.]+ N \\| [0-9.]+ N \\| [1-9][0-9]* \\| [0-9]+ \\((8[0-9]|9[0-9]|100) %\\) \\| -?[0-9.]+ \\| yes \\|")
