cmake_minimum_required(VERSION 3.22)
project(quadtune VERSION 0.1.0 LANGUAGES CXX)

# quadtune: a benchmark suite for optimizers that tune a quadrotor's decentralized PID.
# Layers (see docs/design.md section 2): plant/ <- controllers/ <- problems/ <- campaign/ <- cli/;
# optimizers/ knows none of them, reports/ reads only result files; benchmarks/ is quadtune-bench.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(QUADTUNE_WERROR "Treat compiler warnings as errors" OFF)
option(QUADTUNE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(QUADTUNE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(QUADTUNE_BUILD_BENCHMARKS "Build the Google Benchmark binary quadtune-bench" ON)
option(QUADTUNE_FUZZ "The libFuzzer targets of tests/fuzz/ (clang; scripts/fuzz.sh)" OFF)
# The fitness is the suite's hot loop, and the Jet and SIMD paths need the machine's full vector
# width (AVX-512 here): on by default for this benchmark tool, off for a portable binary. Results
# do not change with it, since FMA contraction is off and no fast-math is used.
option(QUADTUNE_NATIVE "Compile for this machine's instruction set (-march=native)" ON)
# Parsing nlohmann/json is most of a typical file's compile (75% of optimizers/random_search.cpp's
# at -O3), and GoogleTest is the tests': precompiled once per target, they cut the cold build's
# time (CI builds twice from scratch). Off checks that every file includes what it uses.
option(QUADTUNE_PRECOMPILED_HEADERS "Precompile nlohmann/json and GoogleTest per target" ON)
option(QUADTUNE_WITH_NLOPT "The nlopt:<ALGORITHM> optimizers (Debian libnlopt-cxx-dev)" ON)
option(QUADTUNE_WITH_CERES "The ceres optimizers and automatic derivatives (Debian libceres-dev)" ON)
option(QUADTUNE_WITH_PAGMO "The pagmo:<algorithm> optimizers (Debian libpagmo-dev)" ON)
# Off by default, since MPI is a heavy dependency; scripts/build.sh (and so CI) turns it on.
option(QUADTUNE_WITH_MPI
  "quadtune campaign under mpirun spreads the cells over the ranks (Debian libopenmpi-dev)" OFF)
# The quadtune tool loads Ceres, pagmo and MPI when first used, from modules of its own
# (cli/backend_modules.h): linked at start-up they cost every process about 14 ms here. Off links
# them into the tool, as into every other program.
option(QUADTUNE_TOOL_MODULES "The quadtune tool loads its Ceres, pagmo and MPI backends on demand" ON)
# The Python package (python/, docs/python.md): the bindings and the python:MODULE:FUNCTION
# optimizers. AUTO builds it when Python's headers, numpy and pybind11 are found (Debian
# python3-dev, python3-numpy, pybind11-dev), ON requires them, OFF leaves it out.
set(QUADTUNE_WITH_PYTHON AUTO CACHE STRING "The Python package quadtune: AUTO, ON or OFF")
set_property(CACHE QUADTUNE_WITH_PYTHON PROPERTY STRINGS AUTO ON OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
# xsimd (header-only, Debian libxsimd-dev) for the batched fitness. Only its include directory is
# used: Debian's xsimd target also links a library "xtl" that xsimd 8 does not need.
find_package(xsimd 8 REQUIRED)
get_target_property(QUADTUNE_XSIMD_INCLUDE_DIRS xsimd INTERFACE_INCLUDE_DIRECTORIES)
if(QUADTUNE_WITH_NLOPT)
  find_package(NLopt REQUIRED)
endif()
if(QUADTUNE_WITH_CERES)
  find_package(Ceres REQUIRED)
endif()
if(QUADTUNE_WITH_PAGMO)
  find_package(pagmo 2.18 REQUIRED)
  # Linked from Debian's static archive beside the shared library, where there is one: the shared
  # library's static initialisers build pagmo's CEC 2013/2014 benchmark data (14 MB, 4,100 page
  # faults), about 90 ms of every `quadtune` process here, `simulate` and `--help` included, which
  # quadtune never reads; from the archive the linker takes only the objects that quadtune calls.
  # The installed package still names Pagmo::pagmo, so its users get their own pagmo.
  get_target_property(QUADTUNE_PAGMO_SHARED Pagmo::pagmo IMPORTED_LOCATION_NONE)
  string(REGEX REPLACE "\\.so[.0-9]*$" ".a" QUADTUNE_PAGMO_ARCHIVE "${QUADTUNE_PAGMO_SHARED}")
  if(QUADTUNE_PAGMO_SHARED AND EXISTS "${QUADTUNE_PAGMO_ARCHIVE}" AND TARGET TBB::tbb)
    set_target_properties(Pagmo::pagmo PROPERTIES IMPORTED_LOCATION_NONE "${QUADTUNE_PAGMO_ARCHIVE}")
    set_property(TARGET Pagmo::pagmo APPEND PROPERTY INTERFACE_LINK_LIBRARIES TBB::tbb)
    message(STATUS "pagmo: linking ${QUADTUNE_PAGMO_ARCHIVE}")
  endif()
endif()
if(QUADTUNE_WITH_MPI)
  # Only MPI's C API is used; FindMPI needs the C compiler to find it.
  enable_language(C)
  find_package(MPI REQUIRED COMPONENTS C)
endif()

set(QUADTUNE_PYTHON OFF)
if(QUADTUNE_SANITIZE AND NOT QUADTUNE_WITH_PYTHON STREQUAL "OFF")
  # python3 cannot load an extension built with AddressSanitizer (its runtime must come first).
  message(STATUS "Python package: off under QUADTUNE_SANITIZE")
elseif(NOT QUADTUNE_WITH_PYTHON STREQUAL "OFF")
  # Debian's interpreter, whose numpy and pybind11 are Debian packages, rather than another
  # python3 earlier on PATH (a pyenv shim); -DPython3_EXECUTABLE=... chooses another.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 3.9 COMPONENTS Interpreter Development.Module NumPy)
  if(Python3_FOUND AND Python3_NumPy_FOUND)
    find_package(pybind11 2.10 CONFIG)
  endif()
  if(Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND)
    set(QUADTUNE_PYTHON ON)
    # The library is linked into the extension module, a shared object.
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    message(STATUS "Python package: on (${Python3_EXECUTABLE}, numpy ${Python3_NumPy_VERSION}, "
                   "pybind11 ${pybind11_VERSION})")
  elseif(QUADTUNE_WITH_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "QUADTUNE_WITH_PYTHON=ON needs Python 3 with its headers, numpy and "
                        "pybind11 (Debian python3-dev python3-numpy pybind11-dev)")
  else()
    message(STATUS "Python package: off (needs python3-dev, python3-numpy and pybind11-dev)")
  endif()
endif()

# Flags shared by every quadtune target.
add_library(quadtune_flags INTERFACE)
target_compile_options(quadtune_flags INTERFACE -Wall -Wextra
  # Math functions never set errno, so sqrt() compiles to one instruction. Results are unchanged.
  -fno-math-errno
  # No fused multiply-add contraction: the same seed gives the same run on every target.
  -ffp-contract=off
  # GCC's SLP vectorizer packs four of the scalar closed loop's state loads into one vector load
  # right after an RK4 stage stored them one by one, a store-forwarding stall: with the stages'
  # right-hand side inlined (ClosedLoop::rates), a `step` evaluation took 2.85 ms with it and
  # 2.55 ms without. Loop vectorization is unaffected, and so are results.
  $<$<CXX_COMPILER_ID:GNU>:-fno-tree-slp-vectorize>)
if(QUADTUNE_NATIVE)
  target_compile_options(quadtune_flags INTERFACE -march=native)
endif()
# The normal equations' inner loop wants the SLP vectoriser back (optimizers/gram_accumulation.h):
# it packs the unrolled products of each Jacobian row, 8.8x faster for n = 12, the same bits.
set_source_files_properties(optimizers/gram_accumulation.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-ftree-slp-vectorize>")
if(QUADTUNE_WERROR)
  target_compile_options(quadtune_flags INTERFACE -Werror)
endif()
if(QUADTUNE_SANITIZE)
  # The instrumented build is for finding faults, not for speed: -O1 compiles in about 60% of
  # the time of -O3, and the suite still runs in minutes.
  string(REPLACE "-O3" "-O1" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")
  target_compile_options(quadtune_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                  -fno-sanitize-recover=all)
  target_link_options(quadtune_flags INTERFACE -fsanitize=address,undefined)
  # GCC 12's flow analysis under the sanitizers reports std::regex's own std::function members
  # as maybe-uninitialized (libstdc++ headers); the Release build keeps the warning.
  target_compile_options(quadtune_flags INTERFACE -Wno-maybe-uninitialized)
endif()

# The precompiled headers of `target` (QUADTUNE_PRECOMPILED_HEADERS). GCC refuses a header
# precompiled under other options, so the files compiled with options of their own (another
# -march, -O1 -fno-inline) parse theirs.
function(quadtune_precompile_headers target)
  if(NOT QUADTUNE_PRECOMPILED_HEADERS)
    return()
  endif()
  target_precompile_headers(${target} PRIVATE ${ARGN})
  get_target_property(sources ${target} SOURCES)
  foreach(source IN LISTS sources)
    get_source_file_property(options ${source} COMPILE_OPTIONS)
    if(options)
      set_source_files_properties(${source} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
    endif()
  endforeach()
endfunction()

include(cmake/GitRevision.cmake)
include(GNUInstallDirs)

# The optimizer layer's own sources (no NLopt, Ceres or pagmo): the library's, and those the
# fuzz targets' parsers compile (tests/fuzz/CMakeLists.txt).
set(QUADTUNE_OPTIMIZER_SOURCES
  optimizers/problem.cpp
  optimizers/summary.cpp
  optimizers/context.cpp
  optimizers/external_work.cpp
  optimizers/point_checks.cpp
  optimizers/evaluation_memory.cpp
  optimizers/minimize.cpp
  optimizers/registry.cpp
  optimizers/observers.cpp
  optimizers/test_functions.cpp
  optimizers/builtin_optimizers.cpp
  optimizers/linked_backends.cpp
  optimizers/random_search.cpp
  optimizers/pso.cpp
  optimizers/bat.cpp
  optimizers/genetic_algorithm.cpp
  optimizers/levy.cpp
  optimizers/fpa.cpp
  optimizers/fpa_yang.cpp
  optimizers/ellipsoid.cpp
  optimizers/symmetric_eigen.cpp
  optimizers/cmaes_state.cpp
  optimizers/cmaes_boundary.cpp
  optimizers/cmaes_termination.cpp
  optimizers/cmaes.cpp
  optimizers/lshade_memory.cpp
  optimizers/lshade.cpp
  optimizers/pareto.cpp
  optimizers/pareto_archive.cpp
  optimizers/multi_objective_problem.cpp
  optimizers/multi_objective_context.cpp
  optimizers/mo_test_functions.cpp
  optimizers/nsga2.cpp
  optimizers/scalarised.cpp)
list(TRANSFORM QUADTUNE_OPTIMIZER_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/)

add_library(quadtune
  plant/trajectory.cpp
  plant/prefilter_integration.cpp
  plant/reference_table.cpp
  plant/reference_stream.cpp
  plant/reference_table_cache.cpp
  controllers/gains.cpp
  ${QUADTUNE_OPTIMIZER_SOURCES}
  problems/model_settings.cpp
  problems/variants.cpp
  problems/robust_problem.cpp
  problems/tuning_problem.cpp
  problems/quadrotor_batch.cpp
  problems/variant_batch.cpp
  problems/held_out.cpp
  problems/problem_registry.cpp
  problems/mo_reference.cpp
  problems/multi_objective_problems.cpp
  campaign/result_record.cpp
  campaign/multi_objective_record.cpp
  campaign/tuning_run.cpp
  campaign/campaign_config.cpp
  campaign/campaign_config_problems.cpp
  campaign/campaign.cpp
  campaign/cell_pool.cpp
  campaign/shared_evaluator.cpp
  campaign/campaign_lock.cpp
  campaign/results_file.cpp
  problems/flight_recording.cpp
  problems/scenario_flight.cpp
  problems/flight_conditions.cpp
  problems/flight_metrics.cpp
  ${QUADTUNE_GIT_REVISION_SOURCE})
add_library(quadtune::quadtune ALIAS quadtune)
add_dependencies(quadtune quadtune_git_revision)
# Every header is included as <quadtune/FOLDER/...>, in the tree as installed (as pagmo's and
# Ceres' are): the build tree's include/quadtune/FOLDER links to the source folder, so that the
# library compiles against the same names its users write. Only the tests, benchmarks and Python
# bindings add the source root, for their own folders.
set(QUADTUNE_LIBRARY_FOLDERS plant controllers optimizers problems campaign cli reports util)
set(QUADTUNE_BUILD_INCLUDE_DIR ${CMAKE_CURRENT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${QUADTUNE_BUILD_INCLUDE_DIR}/quadtune)
foreach(folder IN LISTS QUADTUNE_LIBRARY_FOLDERS)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${folder}
       ${QUADTUNE_BUILD_INCLUDE_DIR}/quadtune/${folder} SYMBOLIC)
endforeach()
target_include_directories(quadtune PUBLIC
  $<BUILD_INTERFACE:${QUADTUNE_BUILD_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:include>)
find_package(Threads REQUIRED)
target_link_libraries(quadtune PUBLIC nlohmann_json::nlohmann_json Threads::Threads PRIVATE $<BUILD_INTERFACE:quadtune_flags>)
target_include_directories(quadtune SYSTEM PRIVATE ${QUADTUNE_XSIMD_INCLUDE_DIRS})
target_compile_features(quadtune PUBLIC cxx_std_20)
if(QUADTUNE_WITH_CERES)
  # One Jet size per file, so they compile in parallel.
  target_sources(quadtune PRIVATE problems/quadrotor_derivatives.cpp
    problems/quadrotor_derivatives_3.cpp problems/quadrotor_derivatives_12.cpp
    problems/quadrotor_derivatives_18.cpp optimizers/ceres_options.cpp
    optimizers/ceres_optimizer.cpp optimizers/difference_jacobian.cpp
    optimizers/residual_normal_equations.cpp optimizers/gram_accumulation.cpp)
  if(QUADTUNE_SANITIZE)
    # Under UBSan, GCC spends minutes on the inlined Jet simulations (over 4 minutes for
    # Jet<18> at -O3, 8 s with ASan alone); without inlining they take seconds, still fully
    # instrumented, and the derivative tests run at about the same speed.
    set_source_files_properties(problems/quadrotor_derivatives_3.cpp
      problems/quadrotor_derivatives_12.cpp problems/quadrotor_derivatives_18.cpp
      PROPERTIES COMPILE_OPTIONS "-O1;-fno-inline")
  endif()
  target_compile_definitions(quadtune PUBLIC QUADTUNE_HAVE_CERES)
  target_link_libraries(quadtune PUBLIC Ceres::ceres)
endif()
if(QUADTUNE_WITH_NLOPT)
  target_sources(quadtune PRIVATE optimizers/nlopt_optimizer.cpp)
  target_compile_definitions(quadtune PUBLIC QUADTUNE_HAVE_NLOPT)
  target_link_libraries(quadtune PUBLIC NLopt::nlopt)
endif()
if(QUADTUNE_WITH_PAGMO)
  target_sources(quadtune PRIVATE optimizers/pagmo_options.cpp optimizers/pagmo_mo_options.cpp
    optimizers/pagmo_adapter.cpp)
  # Every pagmo include is in pagmo_adapter.cpp, compiled as Debian's generic libpagmo is: without
  # AVX, so that Eigen allocates pagmo's cmaes and xnes members as libpagmo frees them (the last
  # -march wins). Under AddressSanitizer Eigen would switch to its own aligned allocator unless
  # told that malloc already aligns. See optimizers/pagmo_adapter.cpp.
  set_source_files_properties(optimizers/pagmo_adapter.cpp PROPERTIES
    COMPILE_OPTIONS "-march=x86-64-v2;-mno-avx")
  if(QUADTUNE_SANITIZE)
    set_source_files_properties(optimizers/pagmo_adapter.cpp PROPERTIES
      COMPILE_DEFINITIONS EIGEN_MALLOC_ALREADY_ALIGNED=1)
  endif()
  target_compile_definitions(quadtune PUBLIC QUADTUNE_HAVE_PAGMO)
  # PRIVATE: users compile against the pagmo-free header and only link libpagmo.
  target_link_libraries(quadtune PRIVATE Pagmo::pagmo)
endif()
if(QUADTUNE_WITH_MPI)
  # mpi.h stays inside campaign_mpi.cpp: users of the library need MPI to link, not to compile.
  target_sources(quadtune PRIVATE campaign/mpi_launcher.cpp campaign/campaign_mpi.cpp)
  target_compile_definitions(quadtune PUBLIC QUADTUNE_HAVE_MPI)
  target_link_libraries(quadtune PRIVATE MPI::MPI_C)
endif()

if(QUADTUNE_PYTHON)
  include(python/python_paths.cmake)
  target_sources(quadtune PRIVATE optimizers/python_optimizer.cpp optimizers/python_process.cpp)
  target_compile_definitions(quadtune PUBLIC QUADTUNE_HAVE_PYTHON)
  set_source_files_properties(optimizers/python_process.cpp PROPERTIES COMPILE_DEFINITIONS
    "QUADTUNE_PYTHON_EXECUTABLE=\"${Python3_EXECUTABLE}\";QUADTUNE_PYTHON_PACKAGE_DIR=\"${QUADTUNE_PYTHON_PACKAGE_DIR}\"")
endif()

# The reference optima (configs/reference_optima.json) compiled into the report library, so that
# neither the installed tool nor the tests look for a data file; editing the file reconfigures.
set(QUADTUNE_REFERENCE_OPTIMA_FILE ${CMAKE_CURRENT_SOURCE_DIR}/configs/reference_optima.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${QUADTUNE_REFERENCE_OPTIMA_FILE})
file(READ ${QUADTUNE_REFERENCE_OPTIMA_FILE} QUADTUNE_REFERENCE_OPTIMA_JSON)
set(QUADTUNE_REFERENCE_OPTIMA_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/generated/reference_optima_data.cpp)
configure_file(reports/reference_optima_data.cpp.in ${QUADTUNE_REFERENCE_OPTIMA_SOURCE} @ONLY)

# The frames of the multi-objective problems' hypervolumes (configs/mo_reference.json), compiled
# into the library the same way.
set(QUADTUNE_MO_REFERENCE_FILE ${CMAKE_CURRENT_SOURCE_DIR}/configs/mo_reference.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${QUADTUNE_MO_REFERENCE_FILE})
file(READ ${QUADTUNE_MO_REFERENCE_FILE} QUADTUNE_MO_REFERENCE_JSON)
set(QUADTUNE_MO_REFERENCE_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/generated/mo_reference_data.cpp)
configure_file(problems/mo_reference_data.cpp.in ${QUADTUNE_MO_REFERENCE_SOURCE} @ONLY)
target_sources(quadtune PRIVATE ${QUADTUNE_MO_REFERENCE_SOURCE})

# The report (docs/reports.md): its statistics and runtime profiles, reading the result files,
# the tables, findings, figures (gnuplot) and the HTML and Markdown writers. The standard library
# and nlohmann/json only, and no header of plant/, controllers/, optimizers/, problems/ or campaign/: the
# flights it plots come through reports/flight_traces.h, implemented in
# cli/report_flights.cpp.
add_library(quadtune_reports STATIC
  reports/statistics.cpp
  reports/significance.cpp
  reports/costs.cpp
  reports/document.cpp
  reports/first_screen.cpp
  reports/runtime_profiles.cpp
  reports/campaign_data.cpp
  reports/held_out_data.cpp
  reports/mo_data.cpp
  reports/mo_analysis.cpp
  reports/mo_sections.cpp
  reports/robustness.cpp
  reports/robustness_sections.cpp
  reports/benchmark_data.cpp
  reports/analysis.cpp
  reports/format.cpp
  reports/tables.cpp
  reports/findings.cpp
  reports/flights.cpp
  reports/gnuplot.cpp
  reports/figures.cpp
  reports/html_writer.cpp
  reports/markdown_writer.cpp
  reports/report.cpp
  reports/reference_optima.cpp
  reports/dfo_profiles.cpp
  reports/profile_sets.cpp
  reports/staging_dir.cpp
  reports/export.cpp
  reports/export_runs.cpp
  reports/ioh_export.cpp
  reports/coco_export.cpp
  reports/biobj_export.cpp
  reports/csv_export.cpp
  ${QUADTUNE_REFERENCE_OPTIMA_SOURCE})
add_library(quadtune::reports ALIAS quadtune_reports)
set_target_properties(quadtune_reports PROPERTIES EXPORT_NAME reports)
target_include_directories(quadtune_reports PUBLIC
  $<BUILD_INTERFACE:${QUADTUNE_BUILD_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(quadtune_reports PUBLIC nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:quadtune_flags>)
target_compile_features(quadtune_reports PUBLIC cxx_std_20)

# The command line as a library (quadtune::run_cli), so that out-of-tree programs can offer every
# subcommand for optimizers of their own.
add_library(quadtune_cli_library
  cli/cli.cpp
  cli/list_command.cpp
  cli/simulate_command.cpp
  cli/tune_command.cpp
  cli/campaign_command.cpp
  cli/report_command.cpp
  cli/stop_signals.cpp
  cli/export_command.cpp
  cli/variants_command.cpp
  cli/report_flights.cpp)
add_library(quadtune::cli ALIAS quadtune_cli_library)
set_target_properties(quadtune_cli_library PROPERTIES OUTPUT_NAME quadtune_cli EXPORT_NAME cli)
target_link_libraries(quadtune_cli_library PUBLIC quadtune quadtune_reports
  PRIVATE $<BUILD_INTERFACE:quadtune_flags> CLI11::CLI11 fmt::fmt)
# `quadtune --version` prints it.
target_compile_definitions(quadtune_cli_library PRIVATE QUADTUNE_VERSION="${PROJECT_VERSION}")

quadtune_precompile_headers(quadtune <nlohmann/json.hpp>)
quadtune_precompile_headers(quadtune_reports <nlohmann/json.hpp>)
quadtune_precompile_headers(quadtune_cli_library <nlohmann/json.hpp>)

add_executable(quadtune_cli cli/main.cpp)
set_target_properties(quadtune_cli PROPERTIES OUTPUT_NAME quadtune)
target_link_libraries(quadtune_cli PRIVATE quadtune_cli_library quadtune_flags)

# The tool's backend modules (QUADTUNE_TOOL_MODULES, cli/backend_modules.h): each compiles its
# backend's sources (`sources`, a list: ceres's adapter, its difference Jacobian and normal
# equations) again with its entry point (cli/module_entry.cpp), position-independent and with its
# symbols hidden but the entry point, beside the tool in the build tree and in lib/quadtune when
# installed. The tool installs tables that load them (cli/backend_loaders.cpp) and refers to no
# direct backend, so the archive's direct sources stay out of it, and --as-needed leaves their
# libraries out.
set(QUADTUNE_MODULES "")
function(quadtune_backend_module name sources)
  add_library(quadtune_${name}_module MODULE ${sources} cli/module_entry.cpp)
  set_target_properties(quadtune_${name}_module PROPERTIES PREFIX "" OUTPUT_NAME quadtune-${name}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  target_include_directories(quadtune_${name}_module PRIVATE
    $<TARGET_PROPERTY:quadtune,INTERFACE_INCLUDE_DIRECTORIES>)
  target_include_directories(quadtune_${name}_module SYSTEM PRIVATE ${QUADTUNE_XSIMD_INCLUDE_DIRS})
  target_compile_definitions(quadtune_${name}_module PRIVATE
    $<TARGET_PROPERTY:quadtune,INTERFACE_COMPILE_DEFINITIONS>)
  target_link_libraries(quadtune_${name}_module PRIVATE quadtune_flags nlohmann_json::nlohmann_json
    ${ARGN})
  string(TOUPPER ${name} upper)
  target_compile_definitions(quadtune_${name}_module PRIVATE QUADTUNE_${upper}_ENTRY)
  target_compile_definitions(quadtune_cli PRIVATE
    QUADTUNE_${upper}_MODULE="$<TARGET_FILE_NAME:quadtune_${name}_module>")
  add_dependencies(quadtune_cli quadtune_${name}_module)
  set(QUADTUNE_MODULES ${QUADTUNE_MODULES} quadtune_${name}_module PARENT_SCOPE)
endfunction()
if(QUADTUNE_TOOL_MODULES)
  target_sources(quadtune_cli PRIVATE cli/backend_modules.cpp cli/backend_loaders.cpp)
  target_compile_definitions(quadtune_cli PRIVATE QUADTUNE_TOOL_MODULES)
  target_link_libraries(quadtune_cli PRIVATE ${CMAKE_DL_LIBS})
  target_link_options(quadtune_cli PRIVATE LINKER:--as-needed
    LINKER:--dynamic-list=${PROJECT_SOURCE_DIR}/cli/tool_exports.list)
  set_property(TARGET quadtune_cli APPEND PROPERTY LINK_DEPENDS
    ${PROJECT_SOURCE_DIR}/cli/tool_exports.list)
  file(RELATIVE_PATH QUADTUNE_MODULE_DIR ${CMAKE_INSTALL_FULL_BINDIR}
    ${CMAKE_INSTALL_FULL_LIBDIR}/quadtune)
  set_source_files_properties(cli/backend_modules.cpp PROPERTIES
    COMPILE_DEFINITIONS QUADTUNE_MODULE_DIR="${QUADTUNE_MODULE_DIR}")
  if(QUADTUNE_WITH_CERES)
    quadtune_backend_module(ceres "optimizers/ceres_optimizer.cpp;optimizers/difference_jacobian.cpp;optimizers/residual_normal_equations.cpp;optimizers/gram_accumulation.cpp"
      Ceres::ceres)
  endif()
  if(QUADTUNE_WITH_PAGMO)
    # libpagmo.a is not position-independent, so the module links the shared libpagmo (whose
    # start-up costs it about 90 ms, once per process that runs a pagmo optimizer).
    quadtune_backend_module(pagmo optimizers/pagmo_adapter.cpp ${QUADTUNE_PAGMO_SHARED}
      Threads::Threads Boost::boost Boost::serialization Eigen3::Eigen)
    target_include_directories(quadtune_pagmo_module SYSTEM PRIVATE
      $<TARGET_PROPERTY:Pagmo::pagmo,INTERFACE_INCLUDE_DIRECTORIES>)
  endif()
  if(QUADTUNE_WITH_MPI)
    quadtune_backend_module(mpi campaign/campaign_mpi.cpp MPI::MPI_C)
  endif()
endif()

if(QUADTUNE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(quadtune-bench benchmarks/quadtune_bench.cpp)
  target_link_libraries(quadtune-bench PRIVATE quadtune quadtune_flags benchmark::benchmark)
  target_include_directories(quadtune-bench PRIVATE ${PROJECT_SOURCE_DIR})
  # The plain reference loop as a whole process, against `quadtune simulate` (benchmarks/plain_loop.h).
  add_executable(quadtune-plain-flight benchmarks/plain_flight.cpp)
  target_include_directories(quadtune-plain-flight PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(quadtune-plain-flight PRIVATE quadtune_flags)
  if(QUADTUNE_TOOL_MODULES)
    # The tool with its backends linked at start-up, as -DQUADTUNE_TOOL_MODULES=OFF builds it: the
    # yardstick of the modules' start-up saving (docs/benchmarks.md, start-up).
    add_executable(quadtune-linked cli/main.cpp)
    target_link_libraries(quadtune-linked PRIVATE quadtune_cli_library quadtune_flags)
  endif()
endif()

if(QUADTUNE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(QUADTUNE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(QUADTUNE_PYTHON)
  add_subdirectory(python)
endif()

# Installation: the libraries, their headers under include/quadtune, the tool and its modules,
# and a CMake package so that `find_package(quadtune CONFIG)` works from a user's own project.
include(CMakePackageConfigHelpers)
install(TARGETS quadtune quadtune_reports quadtune_cli_library quadtune_cli
  EXPORT quadtuneTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(QUADTUNE_MODULES)
  install(TARGETS ${QUADTUNE_MODULES} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/quadtune)
endif()
install(DIRECTORY ${QUADTUNE_LIBRARY_FOLDERS}
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/quadtune
  FILES_MATCHING PATTERN "*.h")
set(QUADTUNE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/quadtune)
install(EXPORT quadtuneTargets NAMESPACE quadtune:: DESTINATION ${QUADTUNE_CMAKE_DIR})
# The build tree is a package too (-Dquadtune_DIR=build): its targets file beside its config,
# with the build's own flags, which the libraries link privately (in an install they are not).
export(TARGETS quadtune quadtune_reports quadtune_cli_library quadtune_cli quadtune_flags
  NAMESPACE quadtune:: FILE ${CMAKE_CURRENT_BINARY_DIR}/quadtuneTargets.cmake)
configure_package_config_file(cmake/quadtuneConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/quadtuneConfig.cmake INSTALL_DESTINATION ${QUADTUNE_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/quadtuneConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES configs/reference_optima.json configs/mo_reference.json
  DESTINATION ${CMAKE_INSTALL_DATADIR}/quadtune)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/quadtuneConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/quadtuneConfigVersion.cmake DESTINATION ${QUADTUNE_CMAKE_DIR})
