find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(quadtune-tests
  test_spec_reference.cpp
  test_physics.cpp
  test_prefilter.cpp
  test_dual_scalar.cpp
  test_divergence.cpp
  test_gains_settings.cpp
  test_cli.cpp
  test_optimizer_suite.cpp
  test_optimizer_interface.cpp
  test_pso.cpp
  test_bat.cpp
  test_ga.cpp
  test_quadrotor_tuning.cpp
  test_campaign.cpp
  test_fpa.cpp
  test_batch_fitness.cpp
  test_one_arithmetic.cpp
  test_reference_table_cache.cpp
  test_single_flight.cpp
  test_statistics.cpp
  test_significance.cpp
  test_optimizer_cost.cpp
  test_report_page.cpp
  test_runtime_profiles.cpp
  test_report.cpp
  test_cmaes.cpp
  test_lshade.cpp

  test_guarantees.cpp
  test_fuzz_corpora.cpp
  fuzz/fuzz_registry.cpp fuzz/fuzz_campaign_config.cpp fuzz/fuzz_results_jsonl.cpp
  fuzz/fuzz_campaign_json.cpp fuzz/fuzz_benchmark_json.cpp fuzz/fuzz_gains.cpp fuzz/fuzz_settings.cpp
  fuzz/fuzz_option.cpp
  test_realism.cpp

  test_export.cpp
  test_dfo_profiles.cpp
  test_reference_optima.cpp
  test_lane_sharing.cpp
  test_variants.cpp
  test_robust_problem.cpp
  test_robust_scenarios.cpp
  test_held_out.cpp
  test_evaluation_memory.cpp
  test_robustness_report.cpp
  test_backend_modules.cpp
  test_pareto.cpp
  test_multi_objective_suite.cpp
  test_multi_objective_problems.cpp
  test_multi_objective_campaign.cpp)
if(QUADTUNE_WITH_CERES)
  target_sources(quadtune-tests PRIVATE test_ceres.cpp test_quadrotor_derivatives.cpp)
endif()
if(QUADTUNE_WITH_NLOPT)
  target_sources(quadtune-tests PRIVATE test_nlopt.cpp)
endif()
if(QUADTUNE_WITH_PAGMO)
  target_sources(quadtune-tests PRIVATE test_pagmo.cpp)
endif()
target_link_libraries(quadtune-tests PRIVATE quadtune quadtune_reports quadtune_flags
  GTest::gtest_main)
# The CLI tests run the built `quadtune`.
add_dependencies(quadtune-tests quadtune_cli)
target_include_directories(quadtune-tests PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(quadtune-tests SYSTEM PRIVATE ${QUADTUNE_XSIMD_INCLUDE_DIRS})
target_compile_definitions(quadtune-tests PRIVATE
  QUADTUNE_CLI="$<TARGET_FILE:quadtune_cli>" QUADTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  QUADTUNE_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}")
quadtune_precompile_headers(quadtune-tests <nlohmann/json.hpp> <gtest/gtest.h>)
gtest_discover_tests(quadtune-tests DISCOVERY_TIMEOUT 60)
# The report's tests run the quadtune tool, which must be built first.
add_dependencies(quadtune-tests quadtune_cli)

# An optimizer written out of tree against the installed package (docs/optimizers.md, out of tree).
add_test(NAME OutOfTree.CompassSearchOnSphere
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSANITIZE=${QUADTUNE_SANITIZE}
          -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/out_of_tree
          -P ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree/run_test.cmake)
set_tests_properties(OutOfTree.CompassSearchOnSphere PROPERTIES TIMEOUT 300)
# The same project against the build tree's package (-Dquadtune_DIR=build).
add_test(NAME OutOfTree.AgainstTheBuildTree
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSANITIZE=${QUADTUNE_SANITIZE}
          -DBUILD_TREE=ON -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/out_of_tree_build_tree
          -P ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree/run_test.cmake)
set_tests_properties(OutOfTree.AgainstTheBuildTree PROPERTIES TIMEOUT 300)

# Only optimizers/pagmo_adapter.cpp, compiled without AVX, may include pagmo (the Eigen alignment
# trap, optimizers/pagmo_optimizer.h).
# The layer rule (docs/design.md section 2) for every folder: no include runs back up a layer; and
# the check refuses a breaking include.
add_test(NAME Layers.NoIncludeRunsBackUpALayer
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.cmake)
add_test(NAME Layers.TheCheckRefusesABreakingInclude
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DSELF_TEST=ON
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.cmake)
add_test(NAME Pagmo.OnlyTheAdapterIncludesPagmo
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/pagmo/check_includes.cmake)
if(QUADTUNE_WITH_PAGMO)
  # ... and no other object linked with it defines the adapter's inline pagmo or Eigen code.
  add_test(NAME Pagmo.AdapterInlineCodeIsItsOwn
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
            "-DOBJECTS=$<JOIN:$<TARGET_OBJECTS:quadtune>,|>|$<JOIN:$<TARGET_OBJECTS:quadtune_cli_library>,|>|$<JOIN:$<TARGET_OBJECTS:quadtune-tests>,|>"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/pagmo/check_symbols.cmake)
endif()

# The tool starts without Ceres, pagmo or MPI, and its modules are beside it (cli/backend_modules.h).
if(QUADTUNE_TOOL_MODULES)
  find_program(QUADTUNE_READELF NAMES readelf REQUIRED)
  set(modules "")
  foreach(module ${QUADTUNE_MODULES})
    list(APPEND modules $<TARGET_FILE_NAME:${module}>)
  endforeach()
  add_test(NAME Tool.StartsWithoutTheBackendsLibraries
    COMMAND ${CMAKE_COMMAND} -DREADELF=${QUADTUNE_READELF} -DQUADTUNE=$<TARGET_FILE:quadtune_cli>
            "-DMODULES=$<JOIN:${modules},|>"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/tool/check_libraries.cmake)
endif()

# `quadtune campaign` under mpirun on two ranks against a single process, resume, and failures.
if(QUADTUNE_WITH_MPI)
  add_test(NAME Mpi.CampaignOnTwoRanks
    COMMAND ${CMAKE_COMMAND} -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DQUADTUNE=$<TARGET_FILE:quadtune_cli>
            -DSANITIZE=${QUADTUNE_SANITIZE} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/mpi
            -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi/run_test.cmake)
  set_tests_properties(Mpi.CampaignOnTwoRanks PROPERTIES TIMEOUT 600)
endif()

# The report opened in headless Chromium at 1400 px: every figure loads, no script error, nothing
# wider than the window; a screenshot of the first screen is kept in the build tree
# (tests/report-browser/first-screen.png).
find_program(QUADTUNE_CHROMIUM NAMES chromium chromium-browser google-chrome)
add_test(NAME Report.OpensInHeadlessChromium
  COMMAND ${CMAKE_COMMAND} -DQUADTUNE=$<TARGET_FILE:quadtune_cli> -DCHROMIUM=${QUADTUNE_CHROMIUM}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/report-browser
          -P ${CMAKE_CURRENT_SOURCE_DIR}/report/run_browser_test.cmake)
set_tests_properties(Report.OpensInHeadlessChromium PROPERTIES TIMEOUT 180
  SKIP_REGULAR_EXPRESSION "SKIPPED: no chromium")

# docs/optimizers.md and docs/problems.md hold `quadtune list --markdown`'s tables
# (docs/development.md, "Generated tables"); they describe a build with every optional backend.
if(QUADTUNE_WITH_NLOPT AND QUADTUNE_WITH_CERES AND QUADTUNE_WITH_PAGMO)
  set(QUADTUNE_COMPARE_DOCS ON)
else()
  set(QUADTUNE_COMPARE_DOCS OFF)
endif()
add_test(NAME Docs.TablesAreQuadtuneListMarkdown
  COMMAND ${CMAKE_COMMAND} -DQUADTUNE=$<TARGET_FILE:quadtune_cli> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DCOMPARE=${QUADTUNE_COMPARE_DOCS} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/docs
          -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/list_markdown.cmake)

# No tracked file names a path outside the repository (docs/development.md).
add_test(NAME Docs.NoPathOutsideTheRepository
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/no_outside_paths.cmake)
set_tests_properties(Docs.NoPathOutsideTheRepository PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
