mmvo_library(sim_testing SOURCES test_scenarios.cc DEPS sim_scenario)
