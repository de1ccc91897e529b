# The scenario generator (mmvo generate): seeded corridors of a shape with movers of given kinds.
mmvo_library(sim_generate
  SOURCES scenario_generator.cc corridor_layout.cc mover_drafts.cc
  DEPS sim_source sim_physics sim_world sim_motion sim_scenario mmvo_io)
mmvo_test(generate_test SOURCES scenario_generator_test.cc DEPS sim_generate sim_dataset)
