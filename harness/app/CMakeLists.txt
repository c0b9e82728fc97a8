add_executable(formation-harness formation_harness.cpp)
target_link_libraries(formation-harness PRIVATE harness_observe harness_suite)
target_compile_definitions(formation-harness PRIVATE FORMATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
install(TARGETS formation-harness RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The report scripts the harness runs, and the page assets they inline.
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/make-report ${PROJECT_SOURCE_DIR}/scripts/make-sweep-report
                 ${PROJECT_SOURCE_DIR}/scripts/make-suite-report
        DESTINATION ${CMAKE_INSTALL_DATADIR}/formation/scripts)
install(FILES ${PROJECT_SOURCE_DIR}/scripts/report/page.py ${PROJECT_SOURCE_DIR}/scripts/report/replay_data.py ${PROJECT_SOURCE_DIR}/scripts/report/replay.js
              ${PROJECT_SOURCE_DIR}/scripts/report/report.css
        DESTINATION ${CMAKE_INSTALL_DATADIR}/formation/scripts/report)
