# libformation_stack: one robot's control cycle and everything it needs. No simulator and
# no Player: the harness and the Player driver both link it, so there is one controller.
add_library(formation_stack SHARED
  src/config/load_formation_config.cpp
  src/control/braking_limit.cpp
  src/control/control_diagnostics.cpp
  src/control/environment_stage.cpp
  src/control/formation_controller.cpp
  src/control/command_hold.cpp
  src/control/free_arc.cpp
  src/control/give_way.cpp
  src/control/held_scan.cpp
  src/control/input_check.cpp
  src/control/link_detour.cpp
  src/control/memory_frame.cpp
  src/control/own_track.cpp
  src/control/recent_returns.cpp
  src/control/robot_cycle.cpp
  src/control/safety_governor.cpp
  src/control/stall_relief.cpp
  src/control/stopping_sweep.cpp
  src/control/turn_round.cpp
  src/control/structure_stage.cpp
  src/control/leader_attraction.cpp
  src/control/plan_blockage.cpp
  src/control/straight_line_attraction.cpp
  src/environment/environment_force.cpp
  src/environment/outlier_filter.cpp
  src/environment/scan_pipeline.cpp
  src/environment/scan_points.cpp
  src/environment/split_and_merge.cpp
  src/maps/load_map.cpp
  src/motion/motion_generator.cpp
  src/robot/base_response.cpp
  src/robot/footprint.cpp
  src/planning/blockage_diagnosis.cpp
  src/planning/dstar_lite.cpp
  src/planning/estar_planner.cpp
  src/planning/global_obstacle_map.cpp
  src/planning/distance_transform.cpp
  src/planning/inflation.cpp
  src/planning/inflated_obstacles.cpp
  src/planning/local_obstacle_map.cpp
  src/planning/nearness_diagram.cpp
  src/planning/planner_reactor.cpp
  src/structure/formation_spec.cpp
  src/structure/spring_damper.cpp
)
add_library(formation::stack ALIAS formation_stack)
set_target_properties(formation_stack PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME stack)
target_include_directories(formation_stack PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(formation_stack
  PUBLIC Eigen3::Eigen
  PRIVATE ${PCL_LIBRARIES} PkgConfig::STB)
# yaml-cpp is public only for loaders elsewhere in the project that include
# formation/config/detail/yaml_reader.h (the harness's scenario loader).
target_link_libraries(formation_stack PUBLIC $<BUILD_INTERFACE:yaml-cpp>)
# PCL's include directories and definitions are applied to this target only.
target_include_directories(formation_stack SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(formation_stack PRIVATE ${PCL_DEFINITIONS})

install(TARGETS formation_stack EXPORT FormationStackTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/formation DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ../config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/formation/config
        FILES_MATCHING PATTERN "*.yaml" PATTERN "*.md")
