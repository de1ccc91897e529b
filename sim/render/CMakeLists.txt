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

# The packet shading is built for AVX2 and for baseline x86-64 and picks one at run time; on an
# AVX2 machine the tests above only reach the AVX2 code. These run the same bit-for-bit tests on
# an emulated CPU without AVX (qemu-user, installed by tools/setup.sh), so the baseline code is
# checked against the one-hit formulas too.
find_program(QEMU_X86_64 qemu-x86_64)
if(QEMU_X86_64)
  add_test(NAME shading_baseline_cpu_test
    COMMAND ${QEMU_X86_64} -cpu Nehalem $<TARGET_FILE:shading_test>
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME texture_baseline_cpu_test
    COMMAND ${QEMU_X86_64} -cpu Nehalem $<TARGET_FILE:texture_test>
            --gtest_filter=*BatchedSamplesEqualSingleOnes*:*LanesOfSeveralTextures*
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(shading_baseline_cpu_test texture_baseline_cpu_test
    PROPERTIES LABELS unit TIMEOUT 600)
else()
  message(WARNING "qemu-x86_64 not found: the baseline-CPU shading tests are left out "
                  "(tools/setup.sh installs qemu-user)")
endif()
