mmvo_library(sim_dataset
  SOURCES frame_source.cc dataset_writer.cc lidar_writer.cc simulate.cc render_bench.cc
          occupancy_map.cc overview.cc cross_check.cc
  DEPS sim_render sim_raster sim_physics sim_world sim_motion sim_scenario mmvo_io nlohmann_json::nlohmann_json yaml-cpp TBB::tbb)
mmvo_test(simulate_test SOURCES simulate_test.cc DEPS sim_dataset sim_testing)
