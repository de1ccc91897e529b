mmvo_library(sim_testing SOURCES test_scenarios.cc DEPS mmvo_geometry)
