# The Player driver: a seam without Player (options and the translation of Player's data
# into the stack's inputs), built and tested everywhere, and the Player adapter with its
# goal client, built when Player 3.x is found.
add_library(formation_driver_core STATIC core/src/driver_options.cpp core/src/driver_core.cpp)
target_include_directories(formation_driver_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/core/include)
target_link_libraries(formation_driver_core PUBLIC formation::stack)
set_target_properties(formation_driver_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

find_package(PkgConfig REQUIRED)
pkg_check_modules(PLAYERCORE QUIET IMPORTED_TARGET playercore>=3.0)
pkg_check_modules(PLAYERC QUIET IMPORTED_TARGET playerc>=3.0)
if(PLAYERCORE_FOUND)
  message(STATUS "Player driver: building libformationdriver against playercore ${PLAYERCORE_VERSION}")
  add_library(formationdriver MODULE player/formation_driver.cc)
  target_link_libraries(formationdriver PRIVATE formation_driver_core PkgConfig::PLAYERCORE)
  set_target_properties(formationdriver PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
  install(TARGETS formationdriver LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
else()
  message(STATUS "Player driver: skipped, pkg-config finds no playercore (Player 3.x); "
                 "set PKG_CONFIG_PATH to its lib/pkgconfig folder to build it (plugin/driver/README.md)")
endif()
if(PLAYERC_FOUND)
  add_executable(formation-goal client/formation_goal.cc)
  find_package(CLI11 REQUIRED)
  target_link_libraries(formation-goal PRIVATE PkgConfig::PLAYERC CLI11::CLI11)
  install(TARGETS formation-goal RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
elseif(PLAYERCORE_FOUND)
  message(STATUS "Player driver: goal client skipped, pkg-config finds no playerc")
endif()

# Without Player, tests/ builds the adapter against the Player double (tests/player_standin)
# and runs it (driver_adapter_test).
set_property(GLOBAL PROPERTY FORMATION_PLAYERCORE_FOUND ${PLAYERCORE_FOUND})
