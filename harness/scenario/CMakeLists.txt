# Scenario files: the typed description of one run, and its validating loader.
add_library(harness_scenario STATIC src/load_scenario.cpp src/observation_spec.cpp src/read_observations.cpp src/quick_scenario.cpp src/time_budget.cpp)
target_include_directories(harness_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(harness_scenario PUBLIC harness_sim)
