# No tracked file points outside the repository (docs/development.md, "No path outside the
# repository"): code, messages, CMake, tests and docs cite docs/ and the tree's own files, never a
# specification, a research note or an issue tracker that a clone does not have.
#
#   cmake -DSOURCE_DIR=. [-DGIT=git] -P tests/docs/no_outside_paths.cmake
#
# Outside a git checkout (a source tarball, say) there is no list of tracked files: it says so and
# passes as skipped (the test's SKIP_REGULAR_EXPRESSION is "SKIPPED:").

cmake_minimum_required(VERSION 3.22)

if(NOT GIT)
  find_program(GIT git)
endif()
if(NOT GIT)
  message("SKIPPED: no git program, so no list of tracked files")
  return()
endif()
execute_process(COMMAND ${GIT} rev-parse --show-toplevel WORKING_DIRECTORY ${SOURCE_DIR}
                RESULT_VARIABLE status OUTPUT_VARIABLE top ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
get_filename_component(source "${SOURCE_DIR}" REALPATH)
if(NOT status EQUAL 0)
  message("SKIPPED: ${SOURCE_DIR} is not a git checkout")
  return()
endif()
get_filename_component(top "${top}" REALPATH)
if(NOT top STREQUAL source)
  message("SKIPPED: ${SOURCE_DIR} is not the top of a git checkout (that is ${top})")
  return()
endif()

execute_process(COMMAND ${GIT} -c core.quotepath=off ls-files WORKING_DIRECTORY ${SOURCE_DIR}
                RESULT_VARIABLE status OUTPUT_VARIABLE listing ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "git ls-files failed: ${err}")
endif()
string(REPLACE "\n" ";" files "${listing}")

# What points outside: the shared specification folder and its files, research notes, the
# machine's work folder, an issue tracker. Written so that this file does not match itself.
set(outside_words
  "\\.\\./shared" "/wor[k]/" "shared/(spec|notes|fixtures|seed|hooks)" "shared note[s]"
  "(MODEL|DESIGN|INTERFACES)[.]md" "\\.\\./see[d]/" "the issue[s]" "[Ii]ssue [0-9]+"
  "steering reference")
list(JOIN outside_words "|" pattern)

get_filename_component(self "${CMAKE_CURRENT_LIST_FILE}" REALPATH)
set(found "")
set(count 0)
foreach(file IN LISTS files)
  set(path ${SOURCE_DIR}/${file})
  get_filename_component(real "${path}" REALPATH)
  if(file STREQUAL "" OR NOT EXISTS "${path}" OR IS_DIRECTORY "${path}" OR real STREQUAL self)
    continue()
  endif()
  math(EXPR count "${count} + 1")
  file(STRINGS "${path}" lines REGEX "${pattern}")
  foreach(line IN LISTS lines)
    string(STRIP "${line}" line)
    string(APPEND found "  ${file}: ${line}\n")
  endforeach()
endforeach()
if(NOT found STREQUAL "")
  message(FATAL_ERROR "tracked files name a path or a tracker outside the repository (cite docs/ "
                      "instead, e.g. docs/model.md section 9.1):\n${found}")
endif()
message(STATUS "${count} tracked files read; none points outside the repository")
