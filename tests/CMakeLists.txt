find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(gridnav_tests
  core/grid_test.cpp
  core/distance_field_test.cpp
  core/clearance_test.cpp
  core/enum_names_test.cpp
  core/atomic_file_test.cpp
  core/costmap_test.cpp
  core/footprint_test.cpp
  control/param_table_test.cpp
  config/scenario_test.cpp
  plan/jump_scanner_test.cpp
  plan/subgoal_graph_test.cpp
  plan/planner_test.cpp
  plan/property_test.cpp
  plan/movingai_suite_test.cpp
  smooth/bspline_test.cpp
  smooth/smoother_test.cpp
  smooth/smoothing_suite_test.cpp
  control/diff_drive_test.cpp
  control/dwa_test.cpp
  control/critics_test.cpp
  control/rollout_test.cpp
  control/contingency_test.cpp
  sim/sim_test.cpp
  sim/perception_test.cpp
  sim/encounters_test.cpp
  sim/spacetime_test.cpp
  io/movingai_test.cpp
  io/path_formats_test.cpp
  io/formats_test.cpp
  config/dwa_params_test.cpp
  config/ros_params_test.cpp
  report/render_test.cpp
  report/replay_test.cpp
  report/stats_test.cpp
  report/claims_test.cpp
  experiments/suite_test.cpp
  experiments/campaign_test.cpp
  experiments/movingai_test.cpp
  experiments/robots_test.cpp
  experiments/weight_scale_test.cpp
  paper/sections_test.cpp)
# White-box tests of internal pieces (the jump scanner) see src/plan.
target_include_directories(gridnav_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/plan)
find_package(nlohmann_json REQUIRED)
target_link_libraries(gridnav_tests PRIVATE gridnav_paper gridnav_experiments gridnav_render gridnav_report gridnav_config gridnav_sim gridnav_plan gridnav_smooth gridnav_control gridnav_io GTest::gtest_main
                      PkgConfig::CAIRO
                      nlohmann_json::nlohmann_json
                      gridnav_warnings)
target_compile_definitions(gridnav_tests PRIVATE
  GRIDNAV_SHARED_DATA="${GRIDNAV_SHARED_DATA}"
  GRIDNAV_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  GRIDNAV_EXPERIMENTS="${PROJECT_SOURCE_DIR}/experiments")
gtest_discover_tests(gridnav_tests DISCOVERY_TIMEOUT 60)

# The layering rule (scripts/check_layers.py): which library may include and link which.
add_test(NAME layers COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/test_layers.py
                             ${PROJECT_SOURCE_DIR}/scripts/check_layers.py ${PROJECT_SOURCE_DIR})
# No function over 80 lines in src/ and apps/ (scripts/check_function_size.py), but the tables named there.
add_test(NAME function_size COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/test_function_size.py
                                    ${PROJECT_SOURCE_DIR}/scripts/check_function_size.py ${PROJECT_SOURCE_DIR})

if(GRIDNAV_BUILD_APPS)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME cli COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.py
                            $<TARGET_FILE:gridnav> ${CMAKE_CURRENT_SOURCE_DIR}/data)
  # Hostile input end to end (issue 13): each case bounded in time and memory.
  add_test(NAME hostile COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_hostile.py
                                $<TARGET_FILE:gridnav> ${PROJECT_SOURCE_DIR}/experiments)
endif()

# The replay page in a real browser: headless Chromium driven by playwright-core (npm ci in
# tests/replay, done by scripts/test.sh) plays a page that `gridnav simulate --html` wrote.
option(GRIDNAV_REPLAY_TEST "Require the replay page's browser test (node, chromium, npm ci)" OFF)
find_program(GRIDNAV_NODE node)
find_program(GRIDNAV_CHROMIUM chromium)
if(GRIDNAV_REPLAY_TEST AND NOT (GRIDNAV_NODE AND GRIDNAV_CHROMIUM AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/replay/node_modules/playwright-core))
  message(FATAL_ERROR "the replay page test needs node, chromium and `npm ci` in tests/replay "
                      "(scripts/deps.sh and scripts/test.sh do both)")
endif()
if(GRIDNAV_BUILD_APPS AND GRIDNAV_NODE AND GRIDNAV_CHROMIUM)
  add_test(NAME replay_page
           COMMAND sh -c "\"$1\" simulate \"$2\" --html \"$3\" >/dev/null && \"$4\" \"$5\" \"$3\" \"$6\""
                   replay_page $<TARGET_FILE:gridnav>
                   ${PROJECT_SOURCE_DIR}/experiments/scenarios/standard_dynamic.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/replay_standard_dynamic.html
                   ${GRIDNAV_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/replay/replay_test.mjs
                   ${CMAKE_CURRENT_BINARY_DIR}/replay_standard_dynamic.png)
  set_tests_properties(replay_page PROPERTIES ENVIRONMENT "CHROMIUM=${GRIDNAV_CHROMIUM}" TIMEOUT 300)
else()
  message(STATUS "node or chromium not found: the replay page test is left out")
endif()

# The Python module: pytest on its tests, and the example drawing its picture.
if(GRIDNAV_BUILD_PYTHON)
  add_test(NAME python COMMAND ${Python_EXECUTABLE} -m pytest -q ${PROJECT_SOURCE_DIR}/python/tests)
  add_test(NAME python_example
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/python/examples/plan_barn.py --world 6
                   --data ${GRIDNAV_SHARED_DATA}/barn --out ${CMAKE_CURRENT_BINARY_DIR}/plan_barn_6.png)
  # The examples a Python user runs first, each writing its picture.
  set(examples ${PROJECT_SOURCE_DIR}/python/examples)
  add_test(NAME python_example_numpy COMMAND ${Python_EXECUTABLE} ${examples}/plan_numpy.py
                                             --out ${CMAKE_CURRENT_BINARY_DIR}/plan_numpy.png)
  add_test(NAME python_example_episode COMMAND ${Python_EXECUTABLE} ${examples}/animate_episode.py --frames 30
                                               --out ${CMAKE_CURRENT_BINARY_DIR}/episode.gif)
  add_test(NAME python_example_barn_sweep
           COMMAND ${Python_EXECUTABLE} ${examples}/barn_sweep.py --worlds 12 --values 1,2,3
                   --data ${GRIDNAV_SHARED_DATA}/barn --out ${CMAKE_CURRENT_BINARY_DIR}/barn_sweep.png)
  # pip install . into a fresh venv, a wheel, the import from elsewhere (a full build of the module).
  add_test(NAME python_package COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/python_package/run.sh ${PROJECT_SOURCE_DIR}
                                       ${CMAKE_CURRENT_BINARY_DIR}/python_package)
  # It builds the whole module (about 2 minutes): start it early, beside the other long tests.
  set_tests_properties(python_package PROPERTIES COST 500)
  set(python_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
  if(GRIDNAV_BUILD_APPS)
    list(APPEND python_env "GRIDNAV_CLI=$<TARGET_FILE:gridnav>")  # one version: CLI = module
  endif()
  # The inflation benchmark once (one round: its figures are printed, not judged; it fails when
  # gridnav.inflate, the distance field and scipy's transform disagree).
  add_test(NAME inflate_vs_scipy COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/inflate_vs_scipy.py 1)
  set_tests_properties(python python_example python_example_numpy python_example_episode python_example_barn_sweep
                       inflate_vs_scipy PROPERTIES ENVIRONMENT "${python_env}")
endif()

# The CMake package: install, then build and run a consumer project with find_package(gridnav).
# (It installs the CLI and the module too: a build with both.)
if(GRIDNAV_BUILD_APPS AND GRIDNAV_BUILD_PYTHON)
  add_test(NAME cmake_package COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${CMAKE_BINARY_DIR}
                                      ${CMAKE_CURRENT_BINARY_DIR}/consumer)
  set_tests_properties(cmake_package PROPERTIES TIMEOUT 600)
endif()

# The parser fuzzers, built by the 'fuzz' preset (clang); scripts/test.sh passes its build dir.
set(GRIDNAV_FUZZ_DIR "" CACHE PATH "Build directory of the 'fuzz' preset, to run its fuzzers")
set(GRIDNAV_FUZZ_SECONDS 15 CACHE STRING "Seconds each fuzzer runs in the fuzz test")
if(GRIDNAV_FUZZ_DIR)
  add_test(NAME fuzz COMMAND ${PROJECT_SOURCE_DIR}/scripts/run_fuzzers.sh ${GRIDNAV_FUZZ_DIR}
                             ${GRIDNAV_FUZZ_SECONDS} $<$<TARGET_EXISTS:gridnav>:$<TARGET_FILE:gridnav>>)
  set_tests_properties(fuzz PROPERTIES TIMEOUT 900)
endif()
