# CTest script: no source file but optimizers/pagmo_adapter.cpp includes a pagmo header. Another
# unit that did would be compiled with -march=native and emit its own inline destructors of
# pagmo's cmaes and xnes (Eigen members), which the linker may keep in place of the adapter's:
# a crash in free() (optimizers/pagmo_adapter.cpp, docs/optimizers.md, pagmo's alignment trap).
#   cmake -DSOURCE_DIR=... -P check_includes.cmake
set(allowed "optimizers/pagmo_adapter.cpp")
set(offenders "")
set(adapter_includes 0)
foreach(dir plant controllers optimizers problems campaign cli bench reports util tests)
  file(GLOB_RECURSE sources RELATIVE ${SOURCE_DIR} ${SOURCE_DIR}/${dir}/*.h
       ${SOURCE_DIR}/${dir}/*.hpp ${SOURCE_DIR}/${dir}/*.cpp ${SOURCE_DIR}/${dir}/*.cc)
  foreach(source ${sources})
    file(STRINGS ${SOURCE_DIR}/${source} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]pagmo/")
    if(lines)
      if(source STREQUAL allowed)
        list(LENGTH lines adapter_includes)
      else()
        list(APPEND offenders ${source})
      endif()
    endif()
  endforeach()
endforeach()
if(offenders)
  message(FATAL_ERROR "only ${allowed} may include pagmo headers; also found in: ${offenders}")
endif()
# The scan itself works: it finds the adapter's own includes.
if(adapter_includes EQUAL 0)
  message(FATAL_ERROR "found no pagmo include in ${allowed}: is the check looking in the right place?")
endif()
message(STATUS "pagmo headers: ${adapter_includes} includes, all in ${allowed}")
