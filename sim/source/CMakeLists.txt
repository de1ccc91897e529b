# The simulated world over time (FrameSource): world, motions, geometry checks and renderers,
# shared by the dataset writer, the benchmarks and the tests.
mmvo_library(sim_source
  SOURCES frame_source.cc
  DEPS sim_render sim_physics sim_world sim_motion sim_scenario mmvo_geometry)
