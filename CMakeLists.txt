cmake_minimum_required(VERSION 3.18)
project(FormationNavigation VERSION 0.1.0 LANGUAGES CXX)

# Cooperative navigation for robot formations: the formation stack (plugin/), the Player
# driver that wraps it, the experiment harness (harness/) and their tests.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(FORMATION_BUILD_TESTS "Build the unit and integration tests" ON)
option(FORMATION_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
option(FORMATION_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FORMATION_FUZZ "Build the libFuzzer targets (clang; instruments everything for coverage)" OFF)

if(FORMATION_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FORMATION_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FORMATION_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)
# Installed binaries find the stack library next to them.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

add_compile_options(-Wall -Wextra -Wpedantic)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
# Image decoding for map files (Debian's compiled stb).
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# Only the components the scan pipeline uses; PCL stays private to the stack library.
find_package(PCL 1.10 REQUIRED COMPONENTS common search kdtree filters)

add_subdirectory(plugin)
add_subdirectory(harness)

if(FORMATION_BUILD_TESTS OR FORMATION_BUILD_BENCHMARKS OR FORMATION_FUZZ)
  enable_testing()
  add_subdirectory(tests)
endif()

# --- install: library, headers, CMake package, example configs ------------------------
include(CMakePackageConfigHelpers)
install(EXPORT FormationStackTargets
        NAMESPACE formation::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/FormationStack)
configure_package_config_file(cmake/FormationStackConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/FormationStackConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/FormationStack)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/FormationStackConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/FormationStackConfig.cmake
              ${CMAKE_BINARY_DIR}/FormationStackConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/FormationStack)
