# The report page renders in headless Chromium: simulate a few frames, make a synthetic
# estimate, write the report, screenshot it and check the screenshot has content.
# Needs Chromium (tools/setup.sh --browser).
find_program(CHROMIUM NAMES chromium chromium-browser)
if(NOT CHROMIUM)
  message(FATAL_ERROR "chromium not found: run tools/setup.sh --browser")
endif()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${MMVO} simulate ${SCENARIO} -o ${WORK}/dataset --frames 8
                RESULT_VARIABLE status OUTPUT_QUIET)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "mmvo simulate failed (${status})")
endif()
execute_process(COMMAND ${MAKE_ESTIMATE} ${WORK}/dataset ${WORK}/estimate RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "make_synthetic_estimate failed (${status})")
endif()
execute_process(COMMAND ${MMVO} eval ${WORK}/dataset ${WORK}/estimate --report ${WORK}/report
                RESULT_VARIABLE status OUTPUT_QUIET)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "mmvo eval --report failed (${status})")
endif()
# The flags keep Chromium off the network, which this machine does not have.
execute_process(COMMAND ${CHROMIUM} --headless --no-sandbox --disable-gpu --disable-quic
                        --no-first-run --disable-background-networking --disable-component-update
                        --disable-sync --user-data-dir=${WORK}/profile --window-size=1000,1900
                        --screenshot=${WORK}/report.png file://${WORK}/report/index.html
                RESULT_VARIABLE status OUTPUT_QUIET ERROR_QUIET TIMEOUT 120)
if(NOT EXISTS ${WORK}/report.png)
  message(FATAL_ERROR "Chromium wrote no screenshot (status ${status})")
endif()
file(SIZE ${WORK}/report.png size)
# A blank 1000x1900 page compresses to a few kilobytes; plots and images make far more.
if(size LESS 50000)
  message(FATAL_ERROR "screenshot is only ${size} bytes: the page did not render its content")
endif()
message(STATUS "report rendered: ${WORK}/report.png, ${size} bytes")
