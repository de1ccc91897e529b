# mmvo_library(NAME SOURCES ... DEPS ...): one static library per module, include root = repo.
function(mmvo_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
endfunction()

# Scales the TIMEOUT of every test of the current directory by MMVO_TIMEOUT_SCALE (sanitized
# builds run several times slower).
function(mmvo_scale_timeouts)
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(test ${tests})
    get_test_property(${test} TIMEOUT timeout)
    if(timeout)
      math(EXPR timeout "${timeout} * ${MMVO_TIMEOUT_SCALE}")
      set_tests_properties(${test} PROPERTIES TIMEOUT ${timeout})
    endif()
  endforeach()
endfunction()

# Schedules mmvo_scale_timeouts at the end of the current directory, once (every function
# here that adds a test calls it; so must a CMakeLists.txt that adds tests otherwise only).
function(mmvo_defer_timeout_scaling)
  get_property(scheduled DIRECTORY PROPERTY MMVO_TIMEOUT_SCALING)
  if(NOT scheduled AND NOT MMVO_TIMEOUT_SCALE EQUAL 1)
    set_property(DIRECTORY PROPERTY MMVO_TIMEOUT_SCALING 1)
    cmake_language(DEFER CALL mmvo_scale_timeouts)
  endif()
endfunction()

# mmvo_test(NAME SOURCES ... DEPS ... LABELS ... [TIMEOUT s]): one ctest entry per test binary.
function(mmvo_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
  mmvo_defer_timeout_scaling()
endfunction()

# mmvo_add_scenario_tests(DIR LABEL [TIMEOUT s]): one ctest entry per scenario under DIR (its
# .yaml files, not recursing) that has an expect: block, running `mmvo check` on it; the test
# fails when a bound fails (docs/scenarios.md#expectations). Adding a gate is adding a file
# (re-run cmake to pick up a new one).
function(mmvo_add_scenario_tests dir label)
  cmake_parse_arguments(ARG "" "TIMEOUT" "" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 1800)
  endif()
  file(GLOB scenarios CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/${dir}/*.yaml")
  list(SORT scenarios)
  foreach(file ${scenarios})
    file(STRINGS "${file}" expect REGEX "^expect:")
    if(NOT expect)
      continue()
    endif()
    get_filename_component(name "${file}" NAME_WE)
    add_test(NAME scenario_${name} COMMAND mmvo check "${file}"
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(scenario_${name} PROPERTIES LABELS "${label}" TIMEOUT ${ARG_TIMEOUT})
    mmvo_defer_timeout_scaling()
  endforeach()
endfunction()
