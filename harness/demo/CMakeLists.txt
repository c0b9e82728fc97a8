# formation-demo: the stack's controller driving a three-robot formation through a
# corridor with a doorway narrower than the formation, on exact kinematics.
add_executable(formation-demo formation_demo.cpp)
target_link_libraries(formation-demo PRIVATE harness_sim)
install(TARGETS formation-demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
