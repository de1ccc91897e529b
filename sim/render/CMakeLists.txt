mmvo_library(sim_render
  SOURCES embree_scene.cc lighting.cc sensor.cc stereo_renderer.cc
  DEPS sim_world mmvo_io embree TBB::tbb)
mmvo_test(render_test SOURCES render_test.cc DEPS sim_dataset sim_testing ${OpenCV_LIBS})
