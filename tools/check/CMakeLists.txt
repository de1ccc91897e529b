# mmvo check: a scenario's expectations judged (simulate, run, evaluate); above sim and mmvo.
mmvo_library(tools_check
  SOURCES scenario_check.cc rendered_images.cc
  DEPS sim_dataset sim_source sim_scenario mmvo_pipeline mmvo_eval mmvo_io TBB::tbb
       nlohmann_json::nlohmann_json)
mmvo_test(check_test SOURCES scenario_check_test.cc rendered_images_test.cc DEPS tools_check sim_testing)
