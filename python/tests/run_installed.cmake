# CTest script: `cmake --install` into a staging prefix puts the package into that prefix's
# Debian Python path, where python3 imports it, and the staged tool finds it for its python: cells
# without any PYTHONPATH.
#   cmake -DBUILD_DIR=... -DWORK_DIR=... -DPYTHON=... -DPACKAGE_DIR=... -P run_installed.cmake
include(${CMAKE_CURRENT_LIST_DIR}/../../tests/stage_install.cmake)
quadtune_stage_install(${BUILD_DIR} ${WORK_DIR})
set(package ${WORK_DIR}/stage/${PACKAGE_DIR}/quadtune)
file(GLOB extension ${package}/_quadtune*.so)
foreach(file __init__.py _cell.py examples/scipy_de.py)
  if(NOT EXISTS ${package}/${file} OR NOT extension)
    message(FATAL_ERROR "the installed package lacks ${file} or its extension in ${package}")
  endif()
endforeach()
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${WORK_DIR}/stage/${PACKAGE_DIR}
          ${PYTHON} -c "import quadtune; assert quadtune.__file__.startswith('${package}'), quadtune.__file__; print(quadtune.Problem('sphere:2')([0.5, 0.0]))"
  WORKING_DIRECTORY ${WORK_DIR}  # not one with a quadtune/ of its own (python -c looks there first)
  RESULT_VARIABLE status OUTPUT_VARIABLE value ERROR_VARIABLE err)
string(STRIP "${value}" value)
if(NOT status EQUAL 0 OR NOT value STREQUAL "0.25")
  message(FATAL_ERROR "the installed package does not import: ${value} ${err}")
endif()
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env --unset=PYTHONPATH --unset=QUADTUNE_PYTHONPATH
          ${WORK_DIR}/stage/bin/quadtune tune --optimizer python:quadtune.examples.scipy_de:optimize
          --problem sphere:2 --budget 20 --json
  WORKING_DIRECTORY ${WORK_DIR}
  RESULT_VARIABLE status OUTPUT_VARIABLE record ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the installed tool's python: cell failed: ${err}")
endif()
string(JSON evaluations GET "${record}" evaluations)
if(NOT evaluations EQUAL 20)
  message(FATAL_ERROR "unexpected record: ${record}")
endif()
message(STATUS "installed into ${package}; its python: cell ran ${evaluations} evaluations")
