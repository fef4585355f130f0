find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(ompl REQUIRED)
include(GoogleTest)

# Unit tests of our own code.
add_executable(pivot_unit_tests
  unit/Pose2Test.cpp
  unit/SettingsTableTest.cpp
  unit/PlanarPathTest.cpp
  unit/ReedsSheppPropertyTest.cpp
  unit/DubinsTest.cpp
  unit/WalkingSteeringTest.cpp
  unit/SceneJsonTest.cpp
  unit/SceneErrorTest.cpp
  unit/HostileInputTest.cpp
  unit/CollisionWorldTest.cpp
  unit/FootprintTest.cpp
  unit/RectDistanceTest.cpp
  unit/MotionValidatorTest.cpp
  unit/PlanValidatorTest.cpp
  unit/RegraspPlannerTest.cpp
  unit/PlannerAdditionsTest.cpp
  unit/PlanOptimizerTest.cpp
  unit/TransferConnectTest.cpp
  unit/RoadmapTest.cpp
  unit/TraceTest.cpp
  unit/WalkRoadmapTest.cpp
  unit/PivotingSequenceTest.cpp
  unit/ZmpPreviewControlTest.cpp
  unit/RobotModelTest.cpp
  unit/RobotBodyTest.cpp
  unit/FootstepPlannerTest.cpp
  unit/WholeBodyIkTest.cpp
  unit/MotionTest.cpp
  unit/ExportTest.cpp
  unit/BoxHoldTest.cpp
  unit/SimulationTest.cpp
  unit/LimbTrackingTest.cpp
  unit/BalanceStabilizerTest.cpp
)
target_link_libraries(pivot_unit_tests PRIVATE pivot_planner pivot_simulate fcl GTest::gtest_main)
target_compile_definitions(pivot_unit_tests PRIVATE
  PIVOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PIVOT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(pivot_unit_tests DISCOVERY_TIMEOUT 60)

# The headless renderer: EGL context, top view probed for its colours, PNG files.
add_executable(pivot_render_tests
  render/RenderTest.cpp
  render/GoldenTest.cpp
  render/RoadmapGeometryTest.cpp
)
target_link_libraries(pivot_render_tests PRIVATE pivot_render PNG::PNG GTest::gtest_main)
target_compile_definitions(pivot_render_tests PRIVATE
  PIVOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PIVOT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  PIVOT_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/golden_output")
gtest_discover_tests(pivot_render_tests DISCOVERY_TIMEOUT 60)

# The window context, under a virtual X server (xvfb-run, installed by scripts/install-deps).
add_executable(pivot_window_tests render/WindowTest.cpp)
target_link_libraries(pivot_window_tests PRIVATE pivot_render PNG::PNG GTest::gtest_main)
target_compile_definitions(pivot_window_tests PRIVATE
  PIVOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PIVOT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_test(NAME window_tests_under_xvfb
  COMMAND xvfb-run -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:pivot_window_tests>)

# The GUI: scripted runs offscreen (EGL), and the real window under Xvfb. Each run starts from
# an empty output folder: scripts write files there and expect them to be new.
add_test(NAME gui_output_clean
  COMMAND ${CMAKE_COMMAND} -E rm -rf gui_output
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(gui_output_clean PROPERTIES FIXTURES_SETUP gui_output)
foreach(script edit_drag_save undo_redo debugger cancel motion_playback plan_invalid_scene
               open_clears saved_state video help_overlay simulate panel_resize
               debugger_views browser timeline motion_cancel)
  add_test(NAME gui_script_${script}
    COMMAND $<TARGET_FILE:pivot> gui --headless --size 1024x700
            --script ${CMAKE_CURRENT_SOURCE_DIR}/gui/${script}.json
            --out gui_output/${script} ${PROJECT_SOURCE_DIR}/scenes/two_passages.json
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(gui_script_${script} PROPERTIES FIXTURES_REQUIRED gui_output)
endforeach()
add_test(NAME gui_cancel_crowded_scene
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui/cancel_crowded.sh $<TARGET_FILE:pivot> ${PROJECT_SOURCE_DIR})
add_test(NAME gui_window_smoke_under_xvfb
  COMMAND xvfb-run -a -s "-screen 0 1280x1024x24"
          $<TARGET_FILE:pivot> gui --frames 120 ${PROJECT_SOURCE_DIR}/scenes/two_passages.json)
set_tests_properties(gui_window_smoke_under_xvfb PROPERTIES
                     ENVIRONMENT XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/gui_config)
add_test(NAME gui_idle_under_xvfb
  COMMAND xvfb-run -a -s "-screen 0 1280x1024x24"
          ${CMAKE_CURRENT_SOURCE_DIR}/gui/idle.sh $<TARGET_FILE:pivot> ${PROJECT_SOURCE_DIR})
add_test(NAME gui_key_taps_under_xvfb
  COMMAND xvfb-run -a -s "-screen 0 1280x1024x24"
          ${CMAKE_CURRENT_SOURCE_DIR}/gui/key_taps.sh $<TARGET_FILE:pivot> ${PROJECT_SOURCE_DIR})
add_test(NAME gui_select_and_type_under_xvfb
  COMMAND xvfb-run -a -s "-screen 0 1600x1000x24"
          ${CMAKE_CURRENT_SOURCE_DIR}/gui/select_and_type.sh $<TARGET_FILE:pivot> ${PROJECT_SOURCE_DIR})
if(PIVOT_SANITIZE)
  # The asan test preset sets ASAN_OPTIONS=intercept_tls_get_addr=0 (docs/reliability.md): the
  # sanitizer runtime of clang 14 sometimes takes a dynamic TLS block for a glibc 2.19 one and its
  # leak checker then dies reading garbage bounds. These tests replace ASAN_OPTIONS, so they repeat
  # it. A library the window loads and unloads before exit leaves strings LeakSanitizer can only
  # report as "<unknown module>" (none of our frames): leaks are not checked for these tests.
  set_tests_properties(gui_window_smoke_under_xvfb gui_key_taps_under_xvfb gui_idle_under_xvfb
                       gui_select_and_type_under_xvfb
                       PROPERTIES ENVIRONMENT ASAN_OPTIONS=detect_leaks=0:intercept_tls_get_addr=0)
  set_tests_properties(gui_window_smoke_under_xvfb PROPERTIES ENVIRONMENT
    "ASAN_OPTIONS=detect_leaks=0:intercept_tls_get_addr=0;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/gui_config")
endif()

# Our implementations checked against well-known reference implementations.
add_executable(pivot_oracle_tests
  oracle/ReedsSheppOmplTest.cpp
)
target_include_directories(pivot_oracle_tests PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(pivot_oracle_tests PRIVATE pivot_planner ${OMPL_LIBRARIES} GTest::gtest_main)
gtest_discover_tests(pivot_oracle_tests DISCOVERY_TIMEOUT 60)

# The box path of our plans against the shortest OMPL's RRT* finds for the box alone (a lower
# bound), for docs/benchmarks.md; the smoke test gives it 2 s and 2 plans.
add_executable(pivot_box_path_oracle oracle/BoxPathLowerBound.cpp)
target_include_directories(pivot_box_path_oracle PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(pivot_box_path_oracle PRIVATE pivot_planner ${OMPL_LIBRARIES})
add_test(NAME box_path_oracle_smoke
  COMMAND pivot_box_path_oracle 2 2 ${PROJECT_SOURCE_DIR}/scenes/open_room.json)
set_tests_properties(box_path_oracle_smoke PROPERTIES PASS_REGULAR_EXPRESSION "open_room: box alone \\(RRT\\*, 2 s\\) [0-9]")

# Our robot kinematics against orocos KDL on the URDFs read by kdl_parser. kdl_parser's CMake
# package pulls in ROS (rosconsole, pluginlib, ament's Python), so its library is found directly.
find_package(orocos_kdl REQUIRED)
find_library(PIVOT_KDL_PARSER_LIBRARY kdl_parser REQUIRED)
find_path(PIVOT_KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp REQUIRED)
add_executable(pivot_kdl_oracle_tests
  oracle/KinematicsKdlTest.cpp
)
target_include_directories(pivot_kdl_oracle_tests PRIVATE
  ${PIVOT_KDL_PARSER_INCLUDE_DIR} ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(pivot_kdl_oracle_tests PRIVATE
  pivot_planner ${PIVOT_KDL_PARSER_LIBRARY} ${orocos_kdl_LIBRARIES} GTest::gtest_main)
target_compile_definitions(pivot_kdl_oracle_tests PRIVATE PIVOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(pivot_kdl_oracle_tests DISCOVERY_TIMEOUT 60)

# Benchmarks: run by hand (see docs/benchmarks.md); ctest only checks that they run.
add_executable(pivot_bench_steering bench/SteeringBench.cpp)
target_include_directories(pivot_bench_steering PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(pivot_bench_steering PRIVATE pivot_planner ${OMPL_LIBRARIES} benchmark::benchmark)
add_test(NAME bench_steering_smoke
  COMMAND pivot_bench_steering --benchmark_min_time=0.001)
add_executable(pivot_bench_motion bench/MotionBench.cpp)
target_link_libraries(pivot_bench_motion PRIVATE pivot_planner benchmark::benchmark)
target_compile_definitions(pivot_bench_motion PRIVATE PIVOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME bench_motion_smoke
  COMMAND pivot_bench_motion --benchmark_min_time=0.001 --benchmark_filter=Corridor)
add_executable(pivot_bench_simulation bench/SimulationBench.cpp)
target_link_libraries(pivot_bench_simulation PRIVATE pivot_simulate benchmark::benchmark)
target_compile_definitions(pivot_bench_simulation PRIVATE PIVOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME bench_simulation_smoke
  COMMAND pivot_bench_simulation --benchmark_filter=ShortPush)
add_executable(pivot_bench_footprint bench/FootprintBench.cpp)
target_link_libraries(pivot_bench_footprint PRIVATE pivot_planner benchmark::benchmark)
target_compile_definitions(pivot_bench_footprint PRIVATE PIVOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME bench_footprint_smoke
  COMMAND pivot_bench_footprint --benchmark_min_time=0.001 --benchmark_filter=Distance)
add_executable(pivot_bench_render bench/RenderBench.cpp)
target_link_libraries(pivot_bench_render PRIVATE pivot_render benchmark::benchmark)
target_compile_definitions(pivot_bench_render PRIVATE PIVOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME bench_render_smoke
  COMMAND pivot_bench_render --benchmark_min_time=0.001 --benchmark_filter=CachedFrame)
add_executable(pivot_bench_gui bench/GuiBench.cpp)
target_link_libraries(pivot_bench_gui PRIVATE pivot_app benchmark::benchmark)
target_compile_definitions(pivot_bench_gui PRIVATE PIVOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME bench_gui_smoke
  COMMAND pivot_bench_gui --benchmark_min_time=0.001 --benchmark_filter=Editor)

# Command-line tests of the pivot executable.
add_test(NAME cli_tests
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli_tests.sh $<TARGET_FILE:pivot> ${PROJECT_SOURCE_DIR})

# The pipeline's layers: an include against their order does not compile (planner/CMakeLists.txt).
find_path(PIVOT_EIGEN_INCLUDE_DIR Eigen/Core PATH_SUFFIXES eigen3 REQUIRED)
add_test(NAME layers_wrong_way_include
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layers/wrong_way_include.sh ${CMAKE_CXX_COMPILER}
          ${PROJECT_BINARY_DIR}/planner/stages ${PIVOT_EIGEN_INCLUDE_DIR})

# Python tests (pytest): the module, and exports read by the csv module and networkx. -rs
# prints why a test was skipped (the module's, in a build without it).
if(PIVOT_PYTHON)
  set(PIVOT_PYTHON_ENV "PIVOT_PYTHON_MODULE=ON;PYTHONPATH=${PROJECT_BINARY_DIR}/python")
else()
  set(PIVOT_PYTHON_ENV "PIVOT_PYTHON_MODULE=OFF")
endif()
add_test(NAME python_tests
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider
          ${CMAKE_CURRENT_SOURCE_DIR}/python)
set_tests_properties(python_tests PROPERTIES
  ENVIRONMENT "PIVOT=$<TARGET_FILE:pivot>;PIVOT_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;${PIVOT_PYTHON_ENV}")

# The installed tree used from outside: find_package(Pivot), the command, the module.
add_test(NAME install_and_consume
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_and_consume.sh ${PROJECT_BINARY_DIR}
          ${PROJECT_SOURCE_DIR} ${Python3_EXECUTABLE} $<IF:$<BOOL:${PIVOT_PYTHON}>,ON,OFF>
          ${CMAKE_CXX_COMPILER} "${PIVOT_CONSUMER_FLAGS}")

# GCC 12 reports a false -Wrestrict inside std::string for this file (GCC bug 105329).
set_source_files_properties(unit/SceneErrorTest.cpp PROPERTIES COMPILE_OPTIONS -Wno-restrict)
