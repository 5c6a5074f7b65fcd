# CTest script: the layer rule of docs/design.md section 2. Every #include "quadtune/FOLDER/..."
# (or, for the tests', benchmarks' and bindings' own folders, "FOLDER/...") in a project folder must name a folder that its layer may include, so that
# no include runs back up a layer: plant <- controllers <- problems <- campaign <- cli, optimizers/
# knowing none of them, reports/ reading result files only.
#   cmake -DSOURCE_DIR=... -P check_layers.cmake
# With -DSELF_TEST=ON it checks itself: a copy of one file given an include that breaks the rule
# must be refused, and the untouched tree accepted.

cmake_minimum_required(VERSION 3.22)
get_filename_component(SOURCE_DIR "${SOURCE_DIR}" ABSOLUTE)

# Each folder and the project folders it may include (besides itself).
set(may_include_util "")
set(may_include_plant util)
set(may_include_controllers plant util)
set(may_include_optimizers util)
set(may_include_problems plant controllers optimizers util)
set(may_include_campaign problems plant controllers optimizers util)
set(may_include_reports util)
set(may_include_cli campaign problems plant controllers optimizers reports util)
set(may_include_python cli campaign problems plant controllers optimizers reports util)
set(may_include_benchmarks campaign problems plant controllers optimizers util)
set(layers util plant controllers optimizers problems campaign reports cli python benchmarks)
# Folders that may include anything (the tests) are not checked.

# Checks the tree below `root`; sets `${out_offences}` to the offending "file:line: include"
# entries and `${out_count}` to the number of project includes read.
function(check_tree root out_offences out_count)
  set(offences "")
  set(count 0)
  foreach(layer ${layers})
    file(GLOB_RECURSE sources RELATIVE ${root} ${root}/${layer}/*.h ${root}/${layer}/*.hpp
         ${root}/${layer}/*.cpp ${root}/${layer}/*.cc ${root}/${layer}/*.in)
    set(allowed ${layer} ${may_include_${layer}})
    foreach(source ${sources})
      file(STRINGS ${root}/${source} lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
      foreach(line IN LISTS lines)
        if(NOT line MATCHES "#[ \t]*include[ \t]*\"(quadtune/)?([a-z_]+)/")
          continue()
        endif()
        set(folder ${CMAKE_MATCH_2})
        if(NOT folder IN_LIST layers AND NOT folder STREQUAL "tests")
          continue()  # not a project folder (say "xsimd/..." or "nlohmann/...")
        endif()
        math(EXPR count "${count} + 1")
        if(NOT folder IN_LIST allowed)
          string(STRIP "${line}" line)
          list(APPEND offences "${source}: ${line} (${layer}/ may include ${allowed})")
        endif()
      endforeach()
    endforeach()
  endforeach()
  set(${out_offences} "${offences}" PARENT_SCOPE)
  set(${out_count} ${count} PARENT_SCOPE)
endfunction()

if(SELF_TEST)
  # A copy of the tree's plant/ and optimizers/, one optimizer header given a problems/ include.
  set(copy ${WORK_DIR}/layers-self-test)
  file(REMOVE_RECURSE ${copy})
  file(COPY ${SOURCE_DIR}/plant ${SOURCE_DIR}/optimizers DESTINATION ${copy})
  check_tree(${copy} clean count)
  if(clean OR count EQUAL 0)
    message(FATAL_ERROR "self test: the copied folders should pass with includes read (${count}): ${clean}")
  endif()
  file(APPEND ${copy}/optimizers/problem.h "\n#include \"quadtune/problems/tuning_problem.h\"\n")
  check_tree(${copy} dirty count)
  if(NOT dirty MATCHES "optimizers/problem.h: #include \"quadtune/problems/tuning_problem.h\"")
    message(FATAL_ERROR "self test: an optimizer including problems/ was not refused: '${dirty}'")
  endif()
  file(REMOVE_RECURSE ${copy})
  message(STATUS "layers self test: a breaking include is refused, the untouched folders pass")
  return()
endif()

check_tree(${SOURCE_DIR} offences count)
if(offences)
  list(JOIN offences "\n  " text)
  message(FATAL_ERROR "includes that run back up a layer (docs/design.md section 2):\n  ${text}")
endif()
if(count LESS 100)
  message(FATAL_ERROR "read only ${count} project includes: is the check looking in the right place?")
endif()
message(STATUS "layers: ${count} project includes, none running back up a layer")
