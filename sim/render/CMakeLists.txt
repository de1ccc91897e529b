mmvo_library(sim_render
  SOURCES embree_scene.cc lidar.cc lighting.cc sensor.cc shading.cc
          stereo_renderer.cc
  DEPS sim_world sim_texture sim_scenario mmvo_io mmvo_geometry embree TBB::tbb)
mmvo_test(render_test SOURCES render_test.cc DEPS sim_source sim_testing ${OpenCV_LIBS})
mmvo_test(lidar_test SOURCES lidar_test.cc DEPS sim_source sim_testing)
mmvo_test(shading_test SOURCES shading_test.cc DEPS sim_source sim_testing)

# The batched shading is vectorised by the compiler: -fno-trapping-math lets it evaluate both
# sides of a select and -fno-math-errno lets sqrt be one instruction (no floating-point traps
# are enabled and errno is never read, so no result changes); contraction stays off so every
# lane computes the one-hit code's bits on any CPU.
set_source_files_properties(lighting.cc sensor.cc shading.cc stereo_renderer.cc
  PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno;-ffp-contract=off")
