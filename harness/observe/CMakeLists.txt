# The paper's observations, measured on a run: each check turns a run's recording into
# figures and a verdict, so reproduce-paper can say in numbers what holds.
find_package(nlohmann_json 3 REQUIRED)
add_library(harness_observe STATIC
  src/team_timeline.cpp
  src/observe_run.cpp
  src/run_checks.cpp
  src/shape_checks.cpp
  src/motion_checks.cpp
  src/single_file_checks.cpp
  src/replan_check.cpp
  src/observations_output.cpp)
target_include_directories(harness_observe PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(harness_observe PUBLIC harness_run PRIVATE nlohmann_json::nlohmann_json)
