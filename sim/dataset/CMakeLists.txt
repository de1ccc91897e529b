mmvo_library(sim_dataset
  SOURCES dataset_writer.cc lidar_writer.cc simulate.cc render_bench.cc
          occupancy_map.cc overview.cc cross_check.cc
  DEPS sim_source sim_render sim_raster sim_world sim_scenario mmvo_io mmvo_geometry nlohmann_json::nlohmann_json yaml-cpp TBB::tbb)
mmvo_test(simulate_test SOURCES simulate_test.cc cross_check_test.cc overview_test.cc
  calib_convention_test.cc DEPS sim_dataset sim_testing)
mmvo_test(dataset_files_test SOURCES dataset_writer_test.cc DEPS sim_dataset sim_testing)
