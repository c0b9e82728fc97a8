find_package(benchmark REQUIRED)

# One follower control cycle and each of its stages. Figures: RESULTS.md beside this file.
add_executable(control_cycle_benchmark control_cycle_benchmark.cpp)
target_link_libraries(control_cycle_benchmark PRIVATE harness_sim benchmark::benchmark)
target_compile_definitions(control_cycle_benchmark PRIVATE FORMATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The leader's planners: E*, D* Lite, ND.
add_executable(planning_benchmark planning_benchmark.cpp)
target_link_libraries(planning_benchmark PRIVATE harness_sim formation_test_support benchmark::benchmark)
