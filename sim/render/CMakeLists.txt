mmvo_library(sim_render
  SOURCES embree_scene.cc lidar.cc lighting.cc sensor.cc stereo_renderer.cc
  DEPS sim_world sim_scenario mmvo_io mmvo_geometry embree TBB::tbb)
mmvo_test(render_test SOURCES render_test.cc DEPS sim_source sim_testing ${OpenCV_LIBS})
mmvo_test(lidar_test SOURCES lidar_test.cc DEPS sim_source sim_testing)
