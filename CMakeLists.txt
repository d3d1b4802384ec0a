cmake_minimum_required(VERSION 3.22)
project(gridnav VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The libraries also go into the Python module (a shared object).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRIDNAV_BUILD_APPS "Build the gridnav command-line tool" ON)
option(GRIDNAV_BUILD_TESTS "Build the tests" ON)
option(GRIDNAV_BUILD_BENCH "Build the benchmarks" ON)
option(GRIDNAV_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(GRIDNAV_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(GRIDNAV_BUILD_PYTHON "Build the Python module (pybind11, for /usr/bin/python3)" ON)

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
  src/core/clearance.cpp
  src/core/atomic_file.cpp
  src/core/costmap.cpp
  src/core/footprint.cpp
  src/core/path_poses.cpp)
# gridnav/version.hpp: the project's version, generated into the build tree.
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/gridnav/version.hpp @ONLY)
target_include_directories(gridnav_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(gridnav_core PRIVATE $<BUILD_INTERFACE:gridnav_warnings>)

# plan: the global planners.
add_library(gridnav_plan
  src/plan/planner.cpp
  src/plan/search_common.cpp
  src/plan/jump_scanner.cpp
  src/plan/jump_table.cpp
  src/plan/subgoal.cpp
  src/plan/subgoal_graph.cpp
  src/plan/jps_search.cpp
  src/plan/astar.cpp
  src/plan/jps.cpp
  src/plan/bijps.cpp)
target_link_libraries(gridnav_plan PUBLIC gridnav_core PRIVATE $<BUILD_INTERFACE:gridnav_warnings>)

# smooth: B-splines and the collision-aware path smoother.
add_library(gridnav_smooth
  src/smooth/bspline.cpp
  src/smooth/smoother.cpp)
target_link_libraries(gridnav_smooth PUBLIC gridnav_core PRIVATE $<BUILD_INTERFACE:gridnav_warnings>)

# control: the robot model and DWA.
add_library(gridnav_control
  src/control/diff_drive.cpp
  src/control/dynamic_window.cpp
  src/control/contingency.cpp
  src/control/dwa.cpp
  src/control/dwa_params.cpp
  src/control/critics/heading.cpp
  src/control/critics/clearance.cpp
  src/control/critics/velocity.cpp
  src/control/critics/safety_penalty.cpp
  src/control/critics/mover_time.cpp
  src/control/critics/make_critics.cpp)
target_link_libraries(gridnav_control PUBLIC gridnav_core PRIVATE $<BUILD_INTERFACE:gridnav_warnings>)

# sim: the world, the navigator (Algorithm 1) and episodes.
add_library(gridnav_sim
  src/sim/world.cpp
  src/sim/sensor.cpp
  src/sim/forecast.cpp
  src/sim/tracker.cpp
  src/sim/navigator.cpp
  src/sim/spacetime.cpp
  src/sim/navigator_params.cpp
  src/sim/episode.cpp
  src/sim/encounters.cpp
  src/sim/dynamic_worlds.cpp)
target_link_libraries(gridnav_sim PUBLIC gridnav_plan gridnav_smooth gridnav_control
                      PRIVATE $<BUILD_INTERFACE:gridnav_warnings>)

# io: map readers and writers.
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)  # PNG maps (Debian: libspng-dev)
find_package(nlohmann_json REQUIRED)
add_library(gridnav_io
  src/io/error.cpp
  src/io/text.cpp
  src/io/movingai.cpp
  src/io/ascii.cpp
  src/io/npy.cpp
  src/io/pgm.cpp
  src/io/png.cpp
  src/io/rosmap.cpp
  src/io/map_loader.cpp
  src/io/mrpb.cpp
  src/io/barn.cpp
  src/io/yaml_nodes.cpp
  src/io/path_formats.cpp)
target_link_libraries(gridnav_io PUBLIC gridnav_core
                      PRIVATE yaml-cpp PkgConfig::SPNG $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
                              $<BUILD_INTERFACE:gridnav_warnings>)

# config: the DWA, navigator and scenario YAML (above io, control and sim).
add_library(gridnav_config src/config/dwa_params.cpp src/config/ros_params.cpp src/config/scenario.cpp)
target_link_libraries(gridnav_config PUBLIC gridnav_io gridnav_control gridnav_sim
                      PRIVATE yaml-cpp $<BUILD_INTERFACE:gridnav_warnings>)

# report: results and traces as JSON.
# render: pictures with Cairo (PNG and SVG).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# The replay page's HTML, compiled in as a raw string (re-read when the file changes).
file(READ src/report/replay.html GRIDNAV_REPLAY_HTML)
configure_file(src/report/replay_page.inc.in ${CMAKE_CURRENT_BINARY_DIR}/generated/replay_page.inc @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS src/report/replay.html)
# report: traces, summaries, statistics, encounters, the replay page (no Cairo).
add_library(gridnav_report src/report/trace.cpp src/report/replay.cpp src/report/stats.cpp src/report/encounters.cpp
                           src/report/tables.cpp src/report/claims.cpp
                           src/report/trace_reading.cpp)
target_include_directories(gridnav_report PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(gridnav_report PUBLIC gridnav_config gridnav_io gridnav_sim
                      PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:gridnav_warnings>)
# experiments: the suites (their worlds, robots, scores and typed results: Moving AI, BARN, the
# dynamic worlds, the paper's scenarios and measurements), the evaluations they compare and their
# thread pool, for the CLI and Python.
# The suites' robots (experiments/robots/*.yaml), compiled in as raw strings.
file(GLOB GRIDNAV_ROBOT_FILES ${CMAKE_CURRENT_SOURCE_DIR}/experiments/robots/*.yaml)
set(GRIDNAV_ROBOT_PRESETS "")
foreach(robot_file ${GRIDNAV_ROBOT_FILES})
  get_filename_component(robot_name ${robot_file} NAME_WE)
  file(READ ${robot_file} robot_text)
  string(APPEND GRIDNAV_ROBOT_PRESETS "{\"${robot_name}\", R\"GRIDNAV_YAML(${robot_text})GRIDNAV_YAML\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${robot_file})
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/experiments/robots)
configure_file(src/experiments/robot_presets.inc.in ${CMAKE_CURRENT_BINARY_DIR}/generated/robot_presets.inc @ONLY)
add_library(gridnav_experiments src/experiments/barn.cpp src/experiments/suite.cpp src/experiments/dynamic.cpp
                                src/experiments/phases.cpp src/experiments/movingai.cpp src/experiments/paper.cpp
                                src/experiments/weight_scale.cpp
                                src/experiments/mrpb.cpp src/experiments/robots.cpp src/experiments/campaign.cpp src/experiments/campaign_file.cpp
                                src/experiments/smoothing.cpp)
target_include_directories(gridnav_experiments PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(gridnav_experiments PUBLIC gridnav_report gridnav_config gridnav_sim
                      PRIVATE $<BUILD_INTERFACE:gridnav_warnings>)
# render: the pictures (PNG and SVG with Cairo).
add_library(gridnav_render src/report/render.cpp)
target_link_libraries(gridnav_render PUBLIC gridnav_report
                      PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> PkgConfig::CAIRO
                              $<BUILD_INTERFACE:gridnav_warnings>)

# paper: `gridnav paper` as a library: the paper's experiments measured and composed into
# report.md, its tables, pictures and replay pages.
find_package(fmt REQUIRED)
add_library(gridnav_paper src/paper/paper.cpp src/paper/maps_section.cpp src/paper/movingai_section.cpp
                          src/paper/dynamic_section.cpp src/paper/suites_section.cpp)
target_link_libraries(gridnav_paper PUBLIC gridnav_experiments gridnav_render
                      PRIVATE fmt::fmt $<BUILD_INTERFACE:gridnav_warnings>)

# The whole library as one target: gridnav::gridnav once installed (find_package(gridnav)).
add_library(gridnav_all INTERFACE)
target_link_libraries(gridnav_all INTERFACE gridnav_paper gridnav_experiments gridnav_render gridnav_report gridnav_config gridnav_io gridnav_sim gridnav_control gridnav_smooth
                      gridnav_plan gridnav_core)
set_target_properties(gridnav_all PROPERTIES EXPORT_NAME gridnav)
foreach(part core plan smooth control sim io config report render experiments paper)
  set_target_properties(gridnav_${part} PROPERTIES EXPORT_NAME ${part})
endforeach()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS gridnav_all gridnav_core gridnav_plan gridnav_smooth gridnav_control gridnav_sim gridnav_io gridnav_config
                gridnav_report gridnav_render gridnav_experiments gridnav_paper
        EXPORT gridnavTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/gridnav DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/include/gridnav/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gridnav)
install(EXPORT gridnavTargets NAMESPACE gridnav:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gridnav)
configure_package_config_file(cmake/gridnavConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/gridnavConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gridnav)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/gridnavConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gridnavConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/gridnavConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gridnav)

if(GRIDNAV_BUILD_APPS)
  find_package(CLI11 REQUIRED)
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
    apps/gridnav/cmd_bench_phases.cpp
    apps/gridnav/cmd_render.cpp
    apps/gridnav/cmd_paper.cpp
    apps/gridnav/cmd_params.cpp
    apps/gridnav/common.cpp
    apps/gridnav/campaign.cpp
    apps/gridnav/cmd_bench_merge.cpp)
  target_link_libraries(gridnav PRIVATE gridnav_paper gridnav_experiments gridnav_render gridnav_report gridnav_config gridnav_plan gridnav_smooth gridnav_control gridnav_io CLI11::CLI11
                        nlohmann_json::nlohmann_json fmt::fmt Threads::Threads gridnav_warnings)
  # CLI11 alone takes 6 s to compile in each subcommand's file: compile it (and json, fmt) once.
  target_precompile_headers(gridnav PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <fmt/core.h>)
  install(TARGETS gridnav RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # Bash completion (read from the tool's --help at completion time) and the man page (help2man).
  install(FILES share/gridnav-completion.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
          RENAME gridnav)
  find_program(HELP2MAN help2man)
  if(HELP2MAN)
    add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/gridnav.1
                       COMMAND sh ${PROJECT_SOURCE_DIR}/scripts/make_manpage.sh $<TARGET_FILE:gridnav>
                               ${CMAKE_BINARY_DIR}/gridnav.1
                       DEPENDS gridnav ${PROJECT_SOURCE_DIR}/scripts/make_manpage.sh
                       COMMENT "gridnav.1 (help2man)")
    add_custom_target(manpage ALL DEPENDS ${CMAKE_BINARY_DIR}/gridnav.1)
    install(FILES ${CMAKE_BINARY_DIR}/gridnav.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  else()
    message(STATUS "help2man not found: no man page (scripts/deps.sh installs it)")
  endif()
endif()

if(GRIDNAV_BUILD_PYTHON)
  # Debian's python3 (with python3-numpy), not whatever python3 comes first on PATH.
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG REQUIRED)
  pybind11_add_module(_gridnav NO_EXTRAS  # no LTO: a fast link
                      python/src/module.cpp python/src/params.cpp python/src/grids.cpp python/src/planning.cpp
                      python/src/control.cpp python/src/simulation.cpp python/src/experiments.cpp python/src/paper.cpp)
  target_link_libraries(_gridnav PRIVATE gridnav_paper gridnav_experiments gridnav_report gridnav_config gridnav_sim gridnav_plan gridnav_smooth
                        gridnav_control gridnav_io gridnav_warnings)
  # build/<preset>/python/gridnav is the package: PYTHONPATH=build/<preset>/python.
  set_target_properties(_gridnav PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/gridnav)
  foreach(f __init__.py _gridnav.pyi py.typed)  # the package: the module, its stubs and their marker
    configure_file(python/gridnav/${f} ${CMAKE_BINARY_DIR}/python/gridnav/${f} COPYONLY)
  endforeach()
  set(GRIDNAV_PYTHON_DIR lib/python3/dist-packages CACHE STRING "Where (under the prefix) the module installs")
  install(TARGETS _gridnav LIBRARY DESTINATION ${GRIDNAV_PYTHON_DIR}/gridnav)
  install(FILES python/gridnav/__init__.py python/gridnav/_gridnav.pyi python/gridnav/py.typed
          DESTINATION ${GRIDNAV_PYTHON_DIR}/gridnav)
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
