mmvo_test(paper_scenarios_test SOURCES paper_scenarios_test.cc
  DEPS sim_dataset opencv_core opencv_features2d)
mmvo_test(cli_test SOURCES cli_test.cc DEPS mmvo_io nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE MMVO_BINARY="$<TARGET_FILE:mmvo>")
add_dependencies(cli_test mmvo)
mmvo_test(layering_test SOURCES layering_test.cc DEPS)

# Longer suites, outside the default run (tools/test.sh runs -L 'unit|gate').
# paper: writes the whole of sequence I (2100 stereo frames, about 3 minutes on 2 cores) and
# checks the dataset is complete.
add_test(NAME simulate_paper_seq1
  COMMAND ${CMAKE_COMMAND} -DMMVO=$<TARGET_FILE:mmvo>
          -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/paper/seq1_l_shaped_static.yaml
          -DOUT=${CMAKE_BINARY_DIR}/paper_seq1 -DFRAMES=2100
          -P ${PROJECT_SOURCE_DIR}/tests/simulate_and_count.cmake)
set_tests_properties(simulate_paper_seq1 PROPERTIES LABELS paper TIMEOUT 1800)
# bench: the render benchmark end to end (its figures are read, not asserted).
add_test(NAME bench_render
  COMMAND mmvo bench render ${PROJECT_SOURCE_DIR}/scenarios/paper/seq3_l_shaped_one_box.yaml
          --frames 30 --first-frame 300 --json ${CMAKE_BINARY_DIR}/bench_render.json)
set_tests_properties(bench_render PROPERTIES LABELS bench TIMEOUT 900)
mmvo_library(eval_testing SOURCES synthetic_estimate.cc DEPS mmvo_io)
add_executable(make_synthetic_estimate make_synthetic_estimate.cc)
target_link_libraries(make_synthetic_estimate PRIVATE eval_testing)
mmvo_test(eval_end_to_end_test SOURCES eval_end_to_end_test.cc
  DEPS mmvo_eval eval_testing sim_dataset sim_testing)
# report: the HTML report of mmvo eval renders in headless Chromium (tools/setup.sh --browser).
add_test(NAME eval_report_chromium
  COMMAND ${CMAKE_COMMAND} -DMMVO=$<TARGET_FILE:mmvo>
          -DMAKE_ESTIMATE=$<TARGET_FILE:make_synthetic_estimate>
          -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/paper/seq3_l_shaped_one_box.yaml
          -DWORK=${CMAKE_BINARY_DIR}/report_test
          -P ${PROJECT_SOURCE_DIR}/tests/report_chromium.cmake)
set_tests_properties(eval_report_chromium PROPERTIES LABELS report TIMEOUT 600)
mmvo_test(stereo_on_rendered_test SOURCES stereo_on_rendered_test.cc DEPS mmvo_frontend sim_dataset)
# Classic VO end to end (simulate, run, eval): gate = shortened static scenarios (default CI
# run, about a minute), paper = the whole of sequences I and II (about 10 minutes).
# The end-to-end helper of the pipeline gates.
add_library(simulate_run_evaluate STATIC simulate_run_evaluate.cc)
target_include_directories(simulate_run_evaluate PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(simulate_run_evaluate PUBLIC mmvo_pipeline mmvo_eval sim_dataset
  sim_scenario GTest::gtest)
add_executable(classic_vo_test classic_vo_test.cc)
target_link_libraries(classic_vo_test PRIVATE simulate_run_evaluate GTest::gtest
  GTest::gtest_main)
target_compile_definitions(classic_vo_test PRIVATE MMVO_TEST_OUTPUT="${CMAKE_BINARY_DIR}/classic_vo")
add_test(NAME classic_vo_gate COMMAND classic_vo_test --gtest_filter=Gate.*
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(classic_vo_gate PROPERTIES LABELS gate TIMEOUT 1200)
add_test(NAME classic_vo_paper COMMAND classic_vo_test --gtest_filter=Paper.*
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(classic_vo_paper PROPERTIES LABELS paper TIMEOUT 3600)
# Multi-motion VO end to end (simulate, run in mode multi, eval): gate = the start of sequence
# III and of V (default CI run, about a minute and a half).
add_executable(multi_motion_test multi_motion_test.cc)
target_link_libraries(multi_motion_test PRIVATE simulate_run_evaluate GTest::gtest
  GTest::gtest_main)
target_compile_definitions(multi_motion_test PRIVATE
  MMVO_TEST_OUTPUT="${CMAKE_BINARY_DIR}/multi_motion")
add_test(NAME multi_motion_gate COMMAND multi_motion_test --gtest_filter=Gate.*
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(multi_motion_gate PROPERTIES LABELS gate TIMEOUT 1200)
# Scenarios with an expect: block as tests (mmvo check): gate = the box crossing the view
# (about 40 s); paper = the whole of the five paper sequences in mode multi at the multi-motion
# acceptance (robot, and every mover's trajectory; about 25 minutes).
mmvo_add_scenario_tests(tests/data/scenarios gate TIMEOUT 1200)
mmvo_add_scenario_tests(scenarios/paper paper TIMEOUT 3600)
# Motion segmentation accuracy on the benchmark's synthetic cases (issue 5's acceptance).
mmvo_test(segmentation_gate_test SOURCES segmentation_gate_test.cc
  DEPS mmvo_bench sim_dataset sim_scenario LABELS gate TIMEOUT 900)
target_compile_definitions(segmentation_gate_test PRIVATE
  MMVO_TEST_OUTPUT="${CMAKE_BINARY_DIR}/segmentation_gate")
# Embree against OSMesa on views of every paper scenario (issue 6's cross-check).
mmvo_test(embree_osmesa_test SOURCES embree_osmesa_test.cc DEPS sim_dataset sim_scenario)
# stress: the traffic scenarios written in full (2280 frames each, with 10, 20 and 50 movers;
# about 2.5 minutes each on 2 cores). Their frames/s are in docs/simulator.md.
add_test(NAME simulate_stress_physics_boxes
  COMMAND ${CMAKE_COMMAND} -DMMVO=$<TARGET_FILE:mmvo>
          -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/stress/physics_boxes.yaml
          -DOUT=${CMAKE_BINARY_DIR}/stress_physics_boxes -DFRAMES=2280
          -P ${PROJECT_SOURCE_DIR}/tests/simulate_and_count.cmake)
set_tests_properties(simulate_stress_physics_boxes PROPERTIES LABELS stress TIMEOUT 1800)
foreach(movers 10 20 50)
  add_test(NAME simulate_stress_traffic_${movers}
    COMMAND ${CMAKE_COMMAND} -DMMVO=$<TARGET_FILE:mmvo>
            -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/stress/traffic_${movers}.yaml
            -DOUT=${CMAKE_BINARY_DIR}/stress_traffic_${movers} -DFRAMES=2280
            -P ${PROJECT_SOURCE_DIR}/tests/simulate_and_count.cmake)
  set_tests_properties(simulate_stress_traffic_${movers} PROPERTIES LABELS stress TIMEOUT 1800)
endforeach()

# Every scenario with expectations under scenarios/generated/ is a test of its own (mmvo check;
# about 2 minutes each): ctest -L generated.
mmvo_add_scenario_tests(scenarios/generated generated)
# fault: mmvo simulate and mmvo run killed with SIGKILL at seeded random moments leave no
# incomplete output and no stale partial folder after the next run (docs/reliability.md).
add_test(NAME fault_kill_writers
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/fault/kill_writers.sh $<TARGET_FILE:mmvo>
          ${PROJECT_SOURCE_DIR}/tests/data/scenarios/gate_l_turn_static.yaml
          ${CMAKE_BINARY_DIR}/fault_kill_writers 8)
set_tests_properties(fault_kill_writers PROPERTIES LABELS "unit;fault" TIMEOUT 600)
# fault: writers on a full disk (a 1 MiB tmpfs; root only, else skipped) exit 1 naming the file
# and keep the previous output.
add_test(NAME fault_full_disk
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/fault/full_disk.sh $<TARGET_FILE:mmvo>
          ${PROJECT_SOURCE_DIR}/tests/data/scenarios/gate_l_turn_static.yaml
          ${CMAKE_BINARY_DIR}/fault_full_disk)
set_tests_properties(fault_full_disk PROPERTIES LABELS "unit;fault" TIMEOUT 600
                     SKIP_RETURN_CODE 77)
# fault: mmvo run on damaged datasets (truncated or corrupt PNG, missing frame, bad times, zero
# or negative baseline) exits 2 naming the file and writes nothing.
add_test(NAME fault_bad_datasets
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/fault/bad_datasets.sh $<TARGET_FILE:mmvo>
          ${PROJECT_SOURCE_DIR}/tests/data/scenarios/gate_l_turn_static.yaml
          ${CMAKE_BINARY_DIR}/fault_bad_datasets)
set_tests_properties(fault_bad_datasets PROPERTIES LABELS "unit;fault" TIMEOUT 600)
