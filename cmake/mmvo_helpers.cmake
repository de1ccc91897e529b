# mmvo_library(NAME SOURCES ... DEPS ...): one static library per module, include root = repo.
function(mmvo_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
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
  endforeach()
endfunction()
