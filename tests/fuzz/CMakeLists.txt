# libFuzzer targets (clang, -DFORMATION_FUZZ=ON): the map loader, the scenario and
# formation-config parsers, the Player driver's cfg-option translation, and a follower's
# cycle fed arbitrary scans. Seed corpora under corpus/; scripts/run-tests runs each for a
# bounded time.
function(formation_fuzzer name source)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE FORMATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARGN})
endfunction()

formation_fuzzer(map_loader_fuzz map_loader_fuzz.cpp formation::stack)
formation_fuzzer(scenario_fuzz scenario_fuzz.cpp harness_scenario)
formation_fuzzer(formation_config_fuzz formation_config_fuzz.cpp formation::stack)
formation_fuzzer(driver_options_fuzz driver_options_fuzz.cpp formation_driver_core)
formation_fuzzer(scan_pipeline_fuzz scan_pipeline_fuzz.cpp formation::stack)
