# Verification of runs with FCL: collision geometry, clearances, continuous checks.
# Also the environment as an OctoMap OcTree, written for octovis.
find_package(fcl REQUIRED)
find_package(octomap REQUIRED)
add_library(harness_verify STATIC src/collision_world.cpp src/octomap_export.cpp)
target_include_directories(harness_verify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(harness_verify SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(harness_verify PUBLIC harness_sim PRIVATE fcl ${OCTOMAP_LIBRARIES})
