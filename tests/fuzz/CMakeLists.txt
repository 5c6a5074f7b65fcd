# libFuzzer targets for every parser of a user's file or argument (scripts/fuzz.sh builds them with
# clang in their own build folder; configure with -DQUADTUNE_FUZZ=ON). Only the sources the
# parsers need are compiled, with ASan and UBSan: the optimizers (for --option and the config's
# options), the config parser, the results and settings readers, the gains parser and the report's
# two readers. No plant, so the build takes about a minute on two cores.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "QUADTUNE_FUZZ needs clang (libFuzzer): CXX=clang++-14")
endif()
set(fuzz_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
add_library(quadtune_fuzz_parsers STATIC
  ${QUADTUNE_OPTIMIZER_SOURCES}
  ${PROJECT_SOURCE_DIR}/controllers/gains.cpp
  ${PROJECT_SOURCE_DIR}/problems/model_settings.cpp
  ${PROJECT_SOURCE_DIR}/problems/flight_conditions.cpp
  ${PROJECT_SOURCE_DIR}/plant/prefilter_integration.cpp
  ${PROJECT_SOURCE_DIR}/plant/reference_table.cpp
  ${PROJECT_SOURCE_DIR}/plant/trajectory.cpp
  ${PROJECT_SOURCE_DIR}/campaign/campaign_config.cpp
  ${PROJECT_SOURCE_DIR}/campaign/results_file.cpp
  ${PROJECT_SOURCE_DIR}/reports/campaign_data.cpp
  ${PROJECT_SOURCE_DIR}/reports/held_out_data.cpp
  ${PROJECT_SOURCE_DIR}/reports/mo_data.cpp
  ${PROJECT_SOURCE_DIR}/reports/benchmark_data.cpp)
target_include_directories(quadtune_fuzz_parsers PUBLIC ${QUADTUNE_BUILD_INCLUDE_DIR} ${PROJECT_SOURCE_DIR})
target_include_directories(quadtune_fuzz_parsers SYSTEM PUBLIC ${QUADTUNE_XSIMD_INCLUDE_DIRS})
target_link_libraries(quadtune_fuzz_parsers PUBLIC nlohmann_json::nlohmann_json Threads::Threads)
target_compile_features(quadtune_fuzz_parsers PUBLIC cxx_std_20)
target_compile_options(quadtune_fuzz_parsers PUBLIC -O1 -ffp-contract=off ${fuzz_flags}
  -fsanitize=fuzzer-no-link)
target_link_options(quadtune_fuzz_parsers PUBLIC ${fuzz_flags})

add_custom_target(quadtune_fuzz_targets)
foreach(target campaign_config results_jsonl campaign_json benchmark_json gains settings option)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE QUADTUNE_LIBFUZZER)
  target_link_libraries(fuzz_${target} PRIVATE quadtune_fuzz_parsers)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  add_dependencies(quadtune_fuzz_targets fuzz_${target})
endforeach()
