find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests mirror the source folders; each runs from the repository root
# so fixtures (worlds/, configs/) are found by relative path.
add_executable(hphs_tests
  test_util.cc
  sim/world_test.cc
  sim/lidar_test.cc
  sim/mapper_test.cc
  sim/odometry_test.cc
  sim/scan_matcher_test.cc
  sim/sensor_faults_test.cc
  sim/ground_truth_test.cc
  sim/ray_tree_test.cc
  sim/generate_test.cc
  sim/import_test.cc
  sim/gazebo_import_test.cc
  planner/grid_search_test.cc
  planner/frontier_planner_test.cc
  planner/hphs_test.cc
  planner/baselines_test.cc
  planner/incremental_test.cc
  planner/look_backlog_test.cc
  planner/goal_tracker_test.cc
  app/config_test.cc
  app/run_test.cc
  app/session_test.cc
  app/localisation_test.cc
  app/render_test.cc
  app/batch_test.cc
  app/bad_input_test.cc
  app/output_safety_test.cc
  app/plugin_test.cc
  app/robot_profile_test.cc
  fuzz/entries.cc
  fuzz/corpus_test.cc)
target_include_directories(hphs_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hphs_tests PRIVATE hphs_app GTest::gtest_main nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
target_compile_definitions(hphs_tests PRIVATE HPHS_SIM_BINARY="$<TARGET_FILE:hphs-sim>")
add_dependencies(hphs_tests hphs-sim)
# Tests that compare a run with the committed results/paper figures move
# whenever behaviour does (a re-plan policy, a noise sequence) and pass
# again once results/paper is re-made: they carry the regression label,
# beside regression.paper_scenes, so the default suite checks the code.
set(HPHS_COMMITTED_FIGURE_TESTS "DerivedParams.ThePaperRobotsCommittedFiguresDoNotMove")
gtest_discover_tests(hphs_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
  TEST_FILTER "-${HPHS_COMMITTED_FIGURE_TESTS}" PROPERTIES TIMEOUT 900)
gtest_discover_tests(hphs_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
  TEST_FILTER "${HPHS_COMMITTED_FIGURE_TESTS}" PROPERTIES TIMEOUT 900 LABELS regression)

# Planner plugins for the tests (planner/common/plugin.h): the example's planner
# built in the tree, and broken ones for every refusal.
set(HPHS_TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/test_plugins)
function(hphs_test_plugin target output)
  add_library(${target} MODULE ${ARGN})
  target_link_libraries(${target} PRIVATE hphs_planner)
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${output} PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY ${HPHS_TEST_PLUGIN_DIR})
  add_dependencies(hphs_tests ${target})
endfunction()
hphs_test_plugin(test_plugin_nearest nearest_planner ${PROJECT_SOURCE_DIR}/examples/cpp_planner/nearest_planner.cc
  ${PROJECT_SOURCE_DIR}/examples/cpp_planner/plugin.cc)
hphs_test_plugin(test_plugin_bad_version bad_version plugins/bad_version.cc)
hphs_test_plugin(test_plugin_no_entry no_entry plugins/no_entry.cc)
hphs_test_plugin(test_plugin_clash clash plugins/clash.cc)
hphs_test_plugin(test_plugin_never_returns never_returns plugins/never_returns.cc)
target_compile_definitions(hphs_tests PRIVATE HPHS_TEST_PLUGIN_DIR="${HPHS_TEST_PLUGIN_DIR}"
  HPHS_VIDEO_MODULE_FILE="$<TARGET_FILE:hphs_video>")

# examples/cpp_planner against an installed hphs-sim: cmake --install into a
# scratch prefix of this build tree, the example built with find_package,
# run to completion through --plugin, then batched beside hphs and frontier.
set(HPHS_EXAMPLE_SCRATCH ${CMAKE_BINARY_DIR}/example_scratch)
# Under the sanitizers the example is instrumented too (a container built
# by uninstrumented code and grown by instrumented code reads as overflow).
set(HPHS_EXAMPLE_FLAGS "")
if(HPHS_SANITIZE)
  set(HPHS_EXAMPLE_FLAGS "-fsanitize=address,undefined -fno-omit-frame-pointer")
endif()
add_test(NAME example.cpp_planner.install_build_run
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/example_plugin.sh build-run ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
    ${HPHS_EXAMPLE_SCRATCH} ${CMAKE_COMMAND} "${HPHS_EXAMPLE_FLAGS}")
set_tests_properties(example.cpp_planner.install_build_run PROPERTIES FIXTURES_SETUP example_plugin TIMEOUT 600
  PROCESSORS 2 LABELS example)
add_test(NAME example.cpp_planner.batch
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/example_plugin.sh batch ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
    ${HPHS_EXAMPLE_SCRATCH} ${CMAKE_COMMAND})
set_tests_properties(example.cpp_planner.batch PROPERTIES FIXTURES_REQUIRED example_plugin TIMEOUT 600
  PROCESSORS 2 LABELS example)

# The regression against the committed reproduction (results/paper and
# results/python; about a minute on 2 cores).
add_test(NAME regression.paper_scenes
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression.sh $<TARGET_FILE:hphs-sim> ${CMAKE_BINARY_DIR}/regression)
set_tests_properties(regression.paper_scenes PROPERTIES LABELS regression TIMEOUT 1500 PROCESSORS 2)
if(NOT HPHS_PYTHON_BUILT)
  # The regression batch runs the example Python planner as well; ctest
  # lists the test as disabled rather than failing on a build without it.
  message(WARNING "regression.paper_scenes disabled: it runs a Python planner and the Python module is not built")
  set_tests_properties(regression.paper_scenes PROPERTIES DISABLED TRUE)
endif()

# Benchmarks: built by default, run by scripts/bench.sh (not by ctest).
find_package(benchmark REQUIRED)
add_executable(hphs_bench bench/bench_main.cc)
target_link_libraries(hphs_bench PRIVATE hphs_app benchmark::benchmark)

# libFuzzer targets, one per loader (clang only): scripts/fuzz.sh builds
# them with -DHPHS_FUZZ=ON in build-fuzz/ and runs each for a bounded time.
if(HPHS_FUZZ)
  foreach(target world config batch regression map_yaml map_image sdf model_config mesh out_path cli_number summary_json)
    add_executable(fuzz_${target} fuzz/fuzz_main.cc fuzz/entries.cc)
    target_include_directories(fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(fuzz_${target} PRIVATE HPHS_FUZZ_TARGET="${target}")
    target_link_libraries(fuzz_${target} PRIVATE hphs_app)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# The hphs_sim Python module (python/): pytest under Debian's /usr/bin/python3,
# one CTest test per file, and the module imported from a cmake --install
# prefix (the example's scratch install). Not under the sanitizers (the
# module is not built there, CMakeLists.txt says why).
if(HPHS_PYTHON_BUILT)
  foreach(name scenes simulation planners env)
    add_test(NAME python.${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
      ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${name}.py)
    set_tests_properties(python.${name} PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} LABELS python TIMEOUT 600
      ENVIRONMENT "HPHS_PYTHON_DIR=${CMAKE_BINARY_DIR}/python;HPHS_SIM_BINARY=$<TARGET_FILE:hphs-sim>;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
  add_test(NAME python.installed COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python_install.sh ${HPHS_EXAMPLE_SCRATCH}
    ${PROJECT_SOURCE_DIR} ${Python3_EXECUTABLE})
  set_tests_properties(python.installed PROPERTIES FIXTURES_REQUIRED example_plugin LABELS python TIMEOUT 300)
endif()
