find_package(benchmark REQUIRED)
add_executable(gridnav_bench planners_bench.cpp)
target_link_libraries(gridnav_bench PRIVATE gridnav_plan gridnav_io benchmark::benchmark
                      gridnav_warnings)
target_compile_definitions(gridnav_bench PRIVATE GRIDNAV_SHARED_DATA="${GRIDNAV_SHARED_DATA}")

add_executable(gridnav_dwa_bench dwa_bench.cpp)
target_link_libraries(gridnav_dwa_bench PRIVATE gridnav_control benchmark::benchmark
                      gridnav_warnings)
