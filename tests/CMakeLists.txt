find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(quadtune-tests
  test_spec_reference.cpp
  test_cli.cpp
  test_optimizer_suite.cpp
  test_fpa.cpp)
target_link_libraries(quadtune-tests PRIVATE quadtune quadtune_flags GTest::gtest_main)
target_include_directories(quadtune-tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(quadtune-tests PRIVATE
  QUADTUNE_CLI="$<TARGET_FILE:quadtune_cli>")
gtest_discover_tests(quadtune-tests DISCOVERY_TIMEOUT 60)
