# mmvo check: a scenario's expectations judged (simulate, run, evaluate); above sim and mmvo.
mmvo_library(tools_check
  SOURCES scenario_check.cc
  DEPS sim_dataset sim_scenario mmvo_pipeline mmvo_eval mmvo_io nlohmann_json::nlohmann_json)
mmvo_test(check_test SOURCES scenario_check_test.cc DEPS tools_check)
