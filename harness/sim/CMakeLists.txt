# Simulation core shared by the harness, the demo and the tests.
add_library(harness_sim STATIC
  src/diff_drive_robot.cpp
  src/odometry.cpp
  src/grid_world.cpp
  src/oriented_box.cpp
  src/radio.cpp
  src/simulated_laser.cpp
  src/simulated_team.cpp
  src/fault_injector.cpp
  src/walking_person.cpp
  src/segment_world.cpp
  src/corridor_with_door.cpp
  src/kinematic_formation_run.cpp
  src/narrowing_corridor.cpp)
target_include_directories(harness_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(harness_sim PUBLIC formation::stack)
