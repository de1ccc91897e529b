mmvo_library(sim_texture
  SOURCES texture.cc mip_texture.cc canvas.cc print_primitives.cc generators_surfaces.cc
          generators_print.cc noise.cc
  DEPS Eigen3::Eigen TBB::tbb)
mmvo_test(texture_test SOURCES texture_test.cc DEPS sim_texture opencv_core opencv_features2d
  LABELS unit)

# ns per Sample; a benchmark binary, not a ctest.
add_executable(texture_bench texture_bench.cc)
target_link_libraries(texture_bench PRIVATE sim_texture benchmark::benchmark)

# Writes each kind as seen flat-on from 1 m (PNG) and prints its FAST corner count: for tuning
# and documentation, not a test.
add_executable(texture_preview texture_preview.cc)
target_link_libraries(texture_preview PRIVATE sim_texture mmvo_io opencv_core opencv_features2d)

# SampleBatch is vectorised by the compiler; see sim/render/CMakeLists.txt for the flags.
set_source_files_properties(mip_texture.cc
  PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno;-ffp-contract=off")
