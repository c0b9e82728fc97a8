find_package(benchmark REQUIRED)

# One follower control cycle and each of its stages. Figures: RESULTS.md beside this file.
add_executable(control_cycle_benchmark control_cycle_benchmark.cpp)
target_link_libraries(control_cycle_benchmark PRIVATE harness_sim benchmark::benchmark)
target_compile_definitions(control_cycle_benchmark PRIVATE FORMATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The leader's planners: E*, D* Lite, ND.
add_executable(planning_benchmark planning_benchmark.cpp)
target_link_libraries(planning_benchmark PRIVATE harness_sim formation_test_support benchmark::benchmark)

# The simulator: Stage's wandering-robots setting, and the default experiment with full
# verification.
add_executable(simulator_benchmark simulator_benchmark.cpp)
target_link_libraries(simulator_benchmark PRIVATE harness_run benchmark::benchmark)
target_compile_definitions(simulator_benchmark PRIVATE FORMATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The verification's environment geometry in FCL: merged boxes against FCL's OcTree.
add_executable(verification_benchmark verification_benchmark.cpp)
target_include_directories(verification_benchmark SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(verification_benchmark PRIVATE harness_verify fcl ${OCTOMAP_LIBRARIES} benchmark::benchmark)
target_compile_definitions(verification_benchmark PRIVATE FORMATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
