find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gridnav_tests
  core/grid_test.cpp)
target_link_libraries(gridnav_tests PRIVATE gridnav_plan gridnav_io GTest::gtest_main gridnav_warnings)
gtest_discover_tests(gridnav_tests DISCOVERY_TIMEOUT 60)
