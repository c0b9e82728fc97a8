# Helpers shared by tests and benchmarks.
add_library(formation_test_support STATIC support/random_buildings.cpp support/free_map.cpp)
target_include_directories(formation_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(formation_test_support PUBLIC formation::stack)

if(FORMATION_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)

  # One executable per area, so a change rebuilds and reruns little.
  function(formation_test name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE harness_sim formation_test_support GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
      FORMATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endfunction()

  formation_test(structure_test
    unit/structure/spring_damper_test.cpp
    unit/structure/overdamped_link_test.cpp)
  formation_test(motion_test unit/motion/motion_generator_test.cpp unit/robot/base_response_test.cpp)
  formation_test(environment_test
    unit/environment/scan_points_test.cpp
    unit/environment/split_and_merge_test.cpp
    unit/environment/environment_force_test.cpp)
  # Compares the outlier filter with PCL's own filter classes: the one test that includes
  # PCL, kept apart so no other test pays for its headers.
  formation_test(outlier_filter_test unit/environment/outlier_filter_test.cpp)
  target_include_directories(outlier_filter_test SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(outlier_filter_test PRIVATE ${PCL_DEFINITIONS})
  target_link_libraries(outlier_filter_test PRIVATE ${PCL_LIBRARIES})
  formation_test(maps_test unit/maps/load_map_test.cpp)
  target_link_libraries(maps_test PRIVATE PkgConfig::STB)  # writes test images
  formation_test(control_test
    unit/control/command_hold_test.cpp
    unit/control/formation_controller_test.cpp
    unit/control/free_arc_test.cpp
    unit/control/held_scan_test.cpp
    unit/control/link_detour_test.cpp
    unit/control/own_track_test.cpp
    unit/control/pipeline_stages_test.cpp
    unit/control/stall_relief_test.cpp
    unit/control/stopping_sweep_test.cpp
    unit/control/turn_round_test.cpp
    unit/control/recent_returns_test.cpp)
  formation_test(config_test unit/config/load_formation_config_test.cpp)
  formation_test(planning_test
    unit/planning/blockage_diagnosis_test.cpp
    unit/planning/estar_planner_test.cpp
    unit/planning/distance_transform_test.cpp
    unit/planning/inflation_test.cpp
    unit/planning/grid_traversal_test.cpp
    unit/planning/dstar_lite_test.cpp
    unit/planning/nearness_diagram_test.cpp
    unit/planning/planner_reactor_test.cpp)
  formation_test(sim_models_test
    unit/sim/world_models_test.cpp
    unit/sim/sensor_models_test.cpp)
  formation_test(verify_test unit/verify/collision_world_test.cpp unit/verify/octomap_export_test.cpp)
  target_include_directories(verify_test SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(verify_test PRIVATE harness_verify ${OCTOMAP_LIBRARIES})
  formation_test(scenario_test unit/scenario/load_scenario_test.cpp unit/scenario/quick_scenario_test.cpp)
  target_link_libraries(scenario_test PRIVATE harness_scenario)
  formation_test(harness_run_test unit/run/motion_verifier_test.cpp unit/run/sweep_merge_test.cpp unit/run/diagnostics_output_test.cpp integration/harness_run_test.cpp
                 integration/verify_recording_test.cpp
                 integration/faults_and_sweep_test.cpp)
  target_link_libraries(harness_run_test PRIVATE harness_run)
  # The paper's six full runs, each verified twice (bounded and exhaustive): 40 s here, ten
  # times that under the sanitizers, whose build runs the verifier's random-recordings
  # equality test (harness_run_test) instead.
  if(NOT FORMATION_SANITIZE)
    formation_test(verification_equality_test integration/verification_equality_test.cpp)
    target_link_libraries(verification_equality_test PRIVATE harness_run)
  endif()
  formation_test(suite_test integration/suite_test.cpp)
  target_link_libraries(suite_test PRIVATE harness_suite)
  formation_test(observe_test unit/observe/observations_test.cpp)
  target_link_libraries(observe_test PRIVATE harness_observe)
  formation_test(paper_experiments_test integration/paper_experiments_test.cpp)
  target_link_libraries(paper_experiments_test PRIVATE harness_observe)
  formation_test(driver_test unit/driver/driver_test.cpp)
  target_link_libraries(driver_test PRIVATE formation_driver_core)
  # The Player adapter itself, against the Player double, where Player is not installed
  # (with Player, the adapter links against the real libplayercore instead).
  get_property(player_found GLOBAL PROPERTY FORMATION_PLAYERCORE_FOUND)
  if(NOT player_found)
    find_package(Threads REQUIRED)
    formation_test(driver_adapter_test unit/driver/driver_adapter_test.cpp player_standin/player_double.cpp
                   ${PROJECT_SOURCE_DIR}/plugin/driver/player/formation_driver.cc)
    target_include_directories(driver_adapter_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/player_standin)
    target_link_libraries(driver_adapter_test PRIVATE formation_driver_core Threads::Threads)
  endif()
  formation_test(closed_loop_test
    integration/closed_loop_test.cpp
    integration/leader_navigation_test.cpp)

  # formation-harness's exit statuses and its refusal to overwrite results.
  add_test(NAME HarnessCommandLine
           COMMAND ${CMAKE_COMMAND} -DHARNESS=$<TARGET_FILE:formation-harness> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/harness_cli
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/integration/harness_cli.cmake)

  # scripts/sweep-on-slurm on a one-node Slurm cluster the test starts and stops itself.
  add_test(NAME SlurmShardedSweep
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/slurm_sweep_test.sh $<TARGET_FILE:formation-harness>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm_sweep)
  set_tests_properties(SlurmShardedSweep PROPERTIES TIMEOUT 900)

  # The run report's replay and the sweep report in headless chromium (python3-selenium).
  add_test(NAME ReportInBrowser
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/integration/report_browser_test.py
                   $<TARGET_FILE:formation-harness> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/report_browser)
  set_tests_properties(ReportInBrowser PROPERTIES TIMEOUT 600)

  # Every Stage world and Player cfg in maps/ has its scenario's geometry (same image,
  # scale, start and goal): scripts/make-stage-pair --check regenerates them and compares.
  set(stage_pair_scenarios
    demo/narrowing_corridor three_corridors/three_corridors three_corridors/three_corridors_5
    campus/campus campus/campus_5 narrow_passage/narrow_passage narrow_passage/narrow_passage_5)
  list(TRANSFORM stage_pair_scenarios PREPEND ${PROJECT_SOURCE_DIR}/maps/)
  list(TRANSFORM stage_pair_scenarios APPEND .scenario.yaml)
  add_test(NAME StagePairsMatchScenarios
           COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/make-stage-pair --check ${stage_pair_scenarios})

  # cmake --install gives another project a working find_package(FormationStack). (Not in
  # a sanitizer build: the consumer is built without the sanitizers' runtime.)
  if(NOT FORMATION_SANITIZE)
    add_test(NAME InstallAndConsume
             COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                     -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/integration/install_consumer.cmake)
  endif()
endif()

if(FORMATION_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

if(FORMATION_FUZZ)
  add_subdirectory(fuzz)
endif()
