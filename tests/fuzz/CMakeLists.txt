# One fuzz target per reader of outside input: fuzz_readers.cc with its reader chosen by
# MMVO_FUZZ_TARGET. With -DMMVO_FUZZ=ON (clang), libFuzzer executables fuzz_<target>
# (tools/fuzz.sh); otherwise fuzz_replay_<target>, which replays the seed corpus
# (corpus/<target>/) and the inputs of findings fixed (regressions/<target>/) as unit tests.
# The YAML keys' dictionary is yaml.dict.
set(MMVO_FUZZ_TARGETS tum kitti_poses times calib png8 png16 labels run_config correspondences
    scenario)
foreach(target ${MMVO_FUZZ_TARGETS})
  if(MMVO_FUZZ)
    set(exe fuzz_${target})
    add_executable(${exe} fuzz_readers.cc)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    set(exe fuzz_replay_${target})
    add_executable(${exe} fuzz_readers.cc replay_main.cc)
    add_test(NAME ${exe}
             COMMAND ${exe} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
                     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    set_tests_properties(${exe} PROPERTIES LABELS unit TIMEOUT 120)
    mmvo_defer_timeout_scaling()
  endif()
  target_compile_definitions(${exe} PRIVATE MMVO_FUZZ_TARGET="${target}")
  target_link_libraries(${exe} PRIVATE mmvo_io mmvo_pipeline mmvo_segmentation sim_scenario)
endforeach()
