add_executable(formation-harness formation_harness.cpp)
target_link_libraries(formation-harness PRIVATE harness_run)
install(TARGETS formation-harness RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
