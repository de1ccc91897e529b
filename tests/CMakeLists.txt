mmvo_test(paper_scenarios_test SOURCES paper_scenarios_test.cc
  DEPS sim_dataset opencv_core opencv_features2d)
mmvo_test(cli_test SOURCES cli_test.cc DEPS)
target_compile_definitions(cli_test PRIVATE MMVO_BINARY="$<TARGET_FILE:mmvo>")
add_dependencies(cli_test mmvo)
mmvo_test(layering_test SOURCES layering_test.cc DEPS)
