# `cmake --install BUILD_DIR` into a fresh staging prefix WORK_DIR/stage, for the CTest scripts
# that test the installed quadtune (tests/out_of_tree/run_test.cmake,
# python/tests/run_installed.cmake).
function(quadtune_stage_install build_dir work_dir)
  file(REMOVE_RECURSE ${work_dir})
  execute_process(COMMAND ${CMAKE_COMMAND} --install ${build_dir} --prefix ${work_dir}/stage
                  RESULT_VARIABLE status OUTPUT_QUIET)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "cmake --install failed")
  endif()
endfunction()
