# CTest script: the report of a small campaign opened in headless Chromium at 1400 px. Fails if any
# figure is missing or does not decode, if a script error occurs, or if anything is wider than the
# window with every section opened; the checks are injected into a copy of the page
# (check_page.js), since the report's own page holds no checking text or script. Keeps a
# screenshot of the first screen (1400 x 900) and of the whole page in WORK_DIR.
#   cmake -DQUADTUNE=... -DCHROMIUM=... -DWORK_DIR=... -P run_browser_test.cmake
if(NOT CHROMIUM OR NOT EXISTS "${CHROMIUM}")
  message("SKIPPED: no chromium (Debian package chromium) to open the report in")
  return()
endif()
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

function(run_checked)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err
                  TIMEOUT 120)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "exit status ${status}: ${ARGN}\n${out}\n${err}")
  endif()
  set(stdout "${out}" PARENT_SCOPE)
endfunction()

# Two optimizers with fpa, a joint and a per-loop problem, 2 seeds: a few seconds.
file(WRITE ${WORK_DIR}/config.json [=[
{"name": "browser check", "optimizers": [{"name": "fpa"}, {"name": "pso", "options": {"population": 8}}, {"name": "random"}],
 "problems": ["step", "loop:altitude"], "seeds": 2, "budget": 40, "seed": 5}
]=])
run_checked(${QUADTUNE} campaign ${WORK_DIR}/config.json --out ${WORK_DIR}/campaign --jobs 2 --quiet)
run_checked(${QUADTUNE} report ${WORK_DIR}/campaign --out ${WORK_DIR}/report --all-pairs)
string(STRIP "${stdout}" index)
if(NOT index STREQUAL "${WORK_DIR}/report/index.html" OR NOT EXISTS "${index}")
  message(FATAL_ERROR "quadtune report printed '${index}', not the path of its index.html")
endif()
file(READ ${index} html)
if(html MATCHES "<script" OR html MATCHES "Page check")
  message(FATAL_ERROR "the report's page holds a script or checking text")
endif()

# The checked copy beside the page, so that the figures' relative paths hold.
file(READ ${CMAKE_CURRENT_LIST_DIR}/check_page.js check_script)
string(REPLACE "</body>" "<script>\n${check_script}</script>\n</body>" checked "${html}")
file(WRITE ${WORK_DIR}/report/check.html "${checked}")

# A profile of its own, so parallel runs never share one; no first-run dialogs or network.
set(browser ${CHROMIUM} --headless --no-sandbox --disable-gpu --no-first-run
    --user-data-dir=${WORK_DIR}/profile --disable-background-networking
    --hide-scrollbars --window-size=1400,900 --virtual-time-budget=20000)
run_checked(${browser} --dump-dom "file://${WORK_DIR}/report/check.html")
set(dom "${stdout}")
string(REGEX MATCH "id=\"page-check\"[^>]*" check "${dom}")
if(NOT check)
  message(FATAL_ERROR "the checked page has no #page-check element after loading")
endif()
string(REGEX MATCH "data-status=\"([^\"]*)\"" status_attribute "${check}")
set(page_status "${CMAKE_MATCH_1}")
if(NOT page_status STREQUAL "ok")
  message(FATAL_ERROR "the page's check at 1400 px reports '${page_status}'")
endif()
string(REGEX MATCH "data-width=\"([0-9]+)\"" width_attribute "${check}")
if(NOT CMAKE_MATCH_1 EQUAL 1400)
  message(FATAL_ERROR "the window was ${CMAKE_MATCH_1} px wide, not 1400")
endif()
string(REGEX MATCH "data-images=\"([0-9]+)\"" images_attribute "${check}")
set(images "${CMAKE_MATCH_1}")
# Per problem: 2 ECDFs, convergence, box plot, data and performance profiles and the paper's 9
# figures; and the profiles over both problems: 32; and where the records carry held_out, a box
# plot of test-set J per problem.
string(REGEX MATCHALL "<img src=\"figures/[^\"]*-test-j.svg\"" test_j_images "${html}")
list(LENGTH test_j_images test_j_count)
math(EXPR expected_images "32 + ${test_j_count}")
if(NOT images EQUAL expected_images)
  message(FATAL_ERROR "the page loaded ${images} images, not ${expected_images}")
endif()

# The first screen as a reader sees it, and the whole page with its sections closed.
run_checked(${browser} --screenshot=${WORK_DIR}/first-screen.png "file://${index}")
file(SIZE ${WORK_DIR}/first-screen.png screenshot_size)
if(screenshot_size LESS 10000)
  message(FATAL_ERROR "the screenshot is only ${screenshot_size} bytes")
endif()
message(STATUS "Chromium at 1400 px loaded all ${images} figures with no script error and no "
               "overflow; first screen ${WORK_DIR}/first-screen.png")
