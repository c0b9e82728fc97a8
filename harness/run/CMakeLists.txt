# Running a scenario: the simulation loop, verification, and the run's outputs.
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
add_library(harness_run STATIC src/experiment_runner.cpp src/motion_figures.cpp src/parallel_runs.cpp src/motion_verifier.cpp src/sweep.cpp src/sweep_identity.cpp src/sweep_merge.cpp src/diagnostics_output.cpp src/run_outputs.cpp src/verify_recording.cpp)
target_include_directories(harness_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(harness_run PUBLIC harness_scenario harness_verify PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
