# Verification of runs with FCL: collision geometry, clearances, continuous checks.
find_package(fcl REQUIRED)
add_library(harness_verify STATIC src/collision_world.cpp)
target_include_directories(harness_verify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(harness_verify PUBLIC harness_sim PRIVATE fcl)
