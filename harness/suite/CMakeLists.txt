# The generated suite: procedural maps, formations as users write them, and their runs.
find_package(nlohmann_json 3 REQUIRED)
add_library(harness_suite STATIC src/procedural_map.cpp src/suite_case.cpp src/suite.cpp)
target_include_directories(harness_suite PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(harness_suite PUBLIC harness_run nlohmann_json::nlohmann_json)
