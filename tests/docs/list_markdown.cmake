# The tables of docs/optimizers.md and docs/problems.md are `quadtune list --markdown`'s, block for
# block (docs/development.md, "Generated tables"), and `list --markdown` refuses bad input with one
# line and status 2.
#
#   cmake -DQUADTUNE=build/quadtune -DSOURCE_DIR=. [-DCOMPARE=OFF] [-DUPDATE=ON] [-DWORK_DIR=DIR]
#         -P tests/docs/list_markdown.cmake
#
# COMPARE=OFF checks the bad input only (a build without NLopt, Ceres or pagmo lists fewer
# optimizers than the docs describe). UPDATE=ON rewrites the docs' blocks from the tool instead of
# failing.

cmake_minimum_required(VERSION 3.22)

if(NOT DEFINED COMPARE)
  set(COMPARE ON)
endif()
if(NOT WORK_DIR)
  set(WORK_DIR ${CMAKE_CURRENT_BINARY_DIR}/list-markdown)
endif()

# Bad input: status 2, one line on stderr, nothing on stdout.
foreach(arguments "--markdown;extra" "--markdown;--markdown" "--markdown=maybe" "--markdown;--json")
  execute_process(COMMAND ${QUADTUNE} list ${arguments} RESULT_VARIABLE status
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(STRIP "${err}" err)
  string(FIND "${err}" "\n" newline)
  if(NOT status EQUAL 2 OR NOT out STREQUAL "" OR err STREQUAL "" OR NOT newline EQUAL -1)
    message(FATAL_ERROR "quadtune list ${arguments}: expected status 2 and one line on stderr, "
                        "got status ${status}, stdout '${out}', stderr '${err}'")
  endif()
endforeach()

execute_process(COMMAND ${QUADTUNE} list --markdown RESULT_VARIABLE status OUTPUT_VARIABLE tool
                ERROR_VARIABLE err)
if(NOT status EQUAL 0 OR NOT err STREQUAL "")
  message(FATAL_ERROR "quadtune list --markdown: status ${status}, stderr '${err}'")
endif()

# The block NAME of `text`, marker lines included, into `out` ("" when there is none).
function(markdown_block text name out)
  set(begin "<!-- BEGIN quadtune list --markdown: ${name} -->")
  set(end "<!-- END quadtune list --markdown: ${name} -->")
  string(FIND "${text}" "${begin}" first)
  string(FIND "${text}" "${end}" last)
  if(first EQUAL -1 OR last LESS first)
    set(${out} "" PARENT_SCOPE)
    return()
  endif()
  string(LENGTH "${end}" end_length)
  math(EXPR length "${last} + ${end_length} - ${first}")
  string(SUBSTRING "${text}" ${first} ${length} block)
  set(${out} "${block}" PARENT_SCOPE)
endfunction()

# Which file holds which block. Every block the tool prints must have a place.
set(blocks optimizers problems scenarios settings)
set(file_optimizers docs/optimizers.md)
set(file_problems docs/problems.md)
set(file_scenarios docs/problems.md)
set(file_settings docs/problems.md)

string(REGEX MATCHALL "<!-- BEGIN quadtune list --markdown: [a-z_]+ -->" printed "${tool}")
foreach(marker IN LISTS printed)
  string(REGEX REPLACE ".*: ([a-z_]+) -->" "\\1" name "${marker}")
  if(NOT name IN_LIST blocks)
    message(FATAL_ERROR "quadtune list --markdown prints a block '${name}' that no docs file holds "
                        "(tests/docs/list_markdown.cmake names where each block goes)")
  endif()
endforeach()

if(NOT COMPARE)
  message(STATUS "bad input checked; tables not compared (this build lacks an optional backend)")
  return()
endif()

find_program(DIFF diff)
file(MAKE_DIRECTORY ${WORK_DIR})
set(failures "")
foreach(name IN LISTS blocks)
  set(path ${SOURCE_DIR}/${file_${name}})
  markdown_block("${tool}" ${name} expected)
  if(expected STREQUAL "")
    message(FATAL_ERROR "quadtune list --markdown printed no '${name}' block")
  endif()
  file(READ ${path} doc)
  markdown_block("${doc}" ${name} actual)
  if(actual STREQUAL "")
    message(FATAL_ERROR "${file_${name}} has no '${name}' block between the markers "
                        "'<!-- BEGIN quadtune list --markdown: ${name} -->' and '<!-- END ... -->'")
  endif()
  if(actual STREQUAL expected)
    continue()
  endif()
  if(UPDATE)
    string(REPLACE "${actual}" "${expected}" doc "${doc}")
    file(WRITE ${path} "${doc}")
    message(STATUS "${file_${name}}: the '${name}' block rewritten from quadtune list --markdown")
    continue()
  endif()
  file(WRITE ${WORK_DIR}/${name}.docs.md "${actual}\n")
  file(WRITE ${WORK_DIR}/${name}.tool.md "${expected}\n")
  # The diff goes to the test's output as it is (message() would re-wrap its lines).
  if(DIFF)
    execute_process(COMMAND ${DIFF} -u ${name}.docs.md ${name}.tool.md WORKING_DIRECTORY ${WORK_DIR})
  endif()
  string(APPEND failures "${file_${name}}: the '${name}' block differs from quadtune list "
                         "--markdown (the diff above: - the docs, + the tool)\n")
endforeach()
if(NOT failures STREQUAL "")
  message(FATAL_ERROR "${failures}Rewrite the tables from the tool: cmake -DQUADTUNE=${QUADTUNE} "
                      "-DSOURCE_DIR=${SOURCE_DIR} -DUPDATE=ON -P ${CMAKE_CURRENT_LIST_FILE}")
endif()
