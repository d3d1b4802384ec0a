cmake_minimum_required(VERSION 3.22)
project(gridnav VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRIDNAV_BUILD_APPS "Build the gridnav command-line tool" ON)
option(GRIDNAV_BUILD_TESTS "Build the tests" ON)
option(GRIDNAV_BUILD_BENCH "Build the benchmarks" ON)
option(GRIDNAV_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(GRIDNAV_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

set(GRIDNAV_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "The shared benchmark data (Moving AI, BARN, MRPB)")

add_library(gridnav_warnings INTERFACE)
target_compile_options(gridnav_warnings INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12 reports a false -Wrestrict inside libstdc++'s std::string operator+ at -O2/-O3
# (GCC bug 105651); it names no line of ours.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(gridnav_warnings INTERFACE -Wno-restrict)
endif()
if(GRIDNAV_FUZZ)
  # Instrument the library code the fuzzers reach, not only the fuzz targets.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GRIDNAV_SANITIZE)
  target_compile_options(gridnav_warnings INTERFACE -fsanitize=address,undefined
                                                    -fno-omit-frame-pointer)
  target_link_options(gridnav_warnings INTERFACE -fsanitize=address,undefined)
endif()

# core: the grid, the distance field; the standard library only.
add_library(gridnav_core
  src/core/grid.cpp
  src/core/distance_field.cpp
  src/core/occupancy.cpp
  src/core/clearance.cpp)
target_include_directories(gridnav_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(gridnav_core PRIVATE gridnav_warnings)

# plan: the global planners.
add_library(gridnav_plan
  src/plan/planner.cpp
  src/plan/search_common.cpp
  src/plan/jump_scanner.cpp
  src/plan/jps_search.cpp
  src/plan/astar.cpp
  src/plan/jps.cpp
  src/plan/bijps.cpp)
target_link_libraries(gridnav_plan PUBLIC gridnav_core PRIVATE gridnav_warnings)

# smooth: B-splines and the collision-aware path smoother.
add_library(gridnav_smooth
  src/smooth/bspline.cpp
  src/smooth/smoother.cpp)
target_link_libraries(gridnav_smooth PUBLIC gridnav_core PRIVATE gridnav_warnings)

# control: the robot model and DWA.
add_library(gridnav_control
  src/control/diff_drive.cpp
  src/control/dwa.cpp)
target_link_libraries(gridnav_control PUBLIC gridnav_core PRIVATE gridnav_warnings)

# sim: the world, the navigator (Algorithm 1) and episodes.
add_library(gridnav_sim
  src/sim/world.cpp
  src/sim/navigator.cpp
  src/sim/episode.cpp
  src/sim/dynamic_worlds.cpp)
target_link_libraries(gridnav_sim PUBLIC gridnav_plan gridnav_smooth gridnav_control
                      PRIVATE gridnav_warnings)

# io: map readers and writers.
find_package(yaml-cpp REQUIRED)
add_library(gridnav_io
  src/io/error.cpp
  src/io/text.cpp
  src/io/movingai.cpp
  src/io/ascii.cpp
  src/io/npy.cpp
  src/io/pgm.cpp
  src/io/rosmap.cpp
  src/io/map_loader.cpp
  src/io/dwa_params.cpp
  src/io/scenario.cpp
  src/io/mrpb.cpp
  src/io/yaml_nodes.cpp)
target_link_libraries(gridnav_io PUBLIC gridnav_core gridnav_control gridnav_sim PRIVATE yaml-cpp gridnav_warnings)

find_package(nlohmann_json REQUIRED)
# report: results and traces as JSON.
# render: pictures with Cairo (PNG and SVG).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# The replay page's HTML, compiled in as a raw string (re-read when the file changes).
file(READ src/report/replay.html GRIDNAV_REPLAY_HTML)
configure_file(src/report/replay_page.inc.in ${CMAKE_CURRENT_BINARY_DIR}/generated/replay_page.inc @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS src/report/replay.html)
add_library(gridnav_report src/report/trace.cpp src/report/render.cpp src/report/replay.cpp)
target_include_directories(gridnav_report PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(gridnav_report PUBLIC gridnav_io gridnav_sim
                      PRIVATE nlohmann_json::nlohmann_json PkgConfig::CAIRO gridnav_warnings)

if(GRIDNAV_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  find_package(fmt REQUIRED)
  find_package(Threads REQUIRED)
  add_executable(gridnav
    apps/gridnav/main.cpp
    apps/gridnav/cmd_plan.cpp
    apps/gridnav/cmd_bench.cpp
    apps/gridnav/cmd_bench_smooth.cpp
    apps/gridnav/cmd_simulate.cpp
    apps/gridnav/cmd_bench_barn.cpp
    apps/gridnav/cmd_bench_mrpb.cpp
    apps/gridnav/cmd_bench_dynamic.cpp
    apps/gridnav/cmd_render.cpp
    apps/gridnav/cmd_paper.cpp
    apps/gridnav/paper.cpp
    apps/gridnav/common.cpp)
  target_link_libraries(gridnav PRIVATE gridnav_report gridnav_plan gridnav_smooth gridnav_control gridnav_io CLI11::CLI11
                        nlohmann_json::nlohmann_json fmt::fmt Threads::Threads gridnav_warnings)
endif()

if(GRIDNAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(GRIDNAV_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(GRIDNAV_FUZZ)
  add_subdirectory(fuzz)
endif()
