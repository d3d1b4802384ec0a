find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(gridnav_tests
  core/grid_test.cpp
  core/distance_field_test.cpp
  plan/jump_scanner_test.cpp
  plan/planner_test.cpp
  plan/property_test.cpp
  io/movingai_test.cpp
  io/formats_test.cpp)
# White-box tests of internal pieces (the jump scanner) see src/plan.
target_include_directories(gridnav_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/plan)
target_link_libraries(gridnav_tests PRIVATE gridnav_plan gridnav_io GTest::gtest_main
                      gridnav_warnings)
target_compile_definitions(gridnav_tests PRIVATE
  GRIDNAV_SHARED_DATA="${GRIDNAV_SHARED_DATA}"
  GRIDNAV_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(gridnav_tests DISCOVERY_TIMEOUT 60)
