# CTest script: install quadtune into a staging prefix, build tests/out_of_tree against it with
# find_package(quadtune CONFIG), and run its optimizer on sphere:5. With -DBUILD_TREE=ON the
# project finds the build tree's package instead (-Dquadtune_DIR=BUILD_DIR), without installing.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... [-DBUILD_TREE=ON] -P run_test.cmake
# The project includes quadtune exactly as the README's example does.
file(STRINGS ${SOURCE_DIR}/../../README.md readme_includes REGEX "^#include <quadtune/")
file(READ ${SOURCE_DIR}/main.cpp main_text)
if(NOT readme_includes)
  message(FATAL_ERROR "README.md shows no #include <quadtune/...>")
endif()
foreach(line IN LISTS readme_includes)
  string(REGEX REPLACE "[ \t]*//.*$" "" include "${line}")
  string(FIND "${main_text}" "${include}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the README's '${include}' is not in tests/out_of_tree/main.cpp")
  endif()
endforeach()
if(BUILD_TREE)
  set(find_quadtune -Dquadtune_DIR=${BUILD_DIR})
else()
  include(${CMAKE_CURRENT_LIST_DIR}/../stage_install.cmake)
  quadtune_stage_install(${BUILD_DIR} ${WORK_DIR})
  set(find_quadtune -DCMAKE_PREFIX_PATH=${WORK_DIR}/stage)
endif()
# A sanitized quadtune needs its runtime linked into the user's program too.
set(link_flags "")
if(SANITIZE)
  set(link_flags "-fsanitize=address,undefined")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build
                        ${find_quadtune} -DCMAKE_BUILD_TYPE=Release
                        "-DCMAKE_EXE_LINKER_FLAGS=${link_flags}"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "configuring the out-of-tree project failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build -j2
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "building the out-of-tree project failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${WORK_DIR}/build/my-quadtune tune --optimizer compass --problem sphere:5
                        --budget 2000 --seed 1 --json
                RESULT_VARIABLE status OUTPUT_VARIABLE record ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "my-quadtune failed: ${err}")
endif()
string(JSON best_f GET "${record}" best_f)
string(JSON optimizer GET "${record}" optimizer)
string(JSON evaluations GET "${record}" evaluations)
message(STATUS "out-of-tree ${optimizer} on sphere:5: best_f = ${best_f} in ${evaluations} evaluations")
if(NOT optimizer STREQUAL "compass" OR best_f GREATER 1e-12 OR evaluations GREATER 2000)
  message(FATAL_ERROR "unexpected result: ${record}")
endif()
