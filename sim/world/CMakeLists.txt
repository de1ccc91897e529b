mmvo_library(sim_world
  SOURCES mesh.cc polyline.cc floor_outline.cc world_builder.cc props.cc validate.cc
  DEPS sim_scenario sim_texture sim_motion PkgConfig::POLYCLIPPING)
mmvo_test(world_test SOURCES world_test.cc DEPS sim_world sim_testing)
