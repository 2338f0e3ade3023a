cmake_minimum_required(VERSION 3.25)
project(fuzzytrack VERSION 0.1.0 DESCRIPTION "Exact fuzzy-logic engine and fuzzy-PID trajectory tracking"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(FUZZYTRACK_TOP_LEVEL OFF)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(FUZZYTRACK_TOP_LEVEL ON)
endif()

option(FUZZYTRACK_WERROR "Treat warnings as errors (CI)" OFF)
option(FUZZYTRACK_BUILD_ROBOT "Build the robotics part (robot::robot, track)" ON)
option(FUZZYTRACK_BUILD_APPS "Build the command-line programs" ${FUZZYTRACK_TOP_LEVEL})
option(FUZZYTRACK_BUILD_TESTS "Build the tests" ${FUZZYTRACK_TOP_LEVEL})
option(FUZZYTRACK_BUILD_BENCH "Build the benchmarks" ${FUZZYTRACK_TOP_LEVEL})
option(FUZZYTRACK_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; docs/reliability.md)" OFF)
option(FUZZYTRACK_INSTALL "Generate the install target" ${FUZZYTRACK_TOP_LEVEL})

# Warnings through a build-only interface target: linked PRIVATE, never exported.
add_library(fuzzytrack_warnings INTERFACE)
# -Wno-restrict: GCC 12 reports false positives on std::string concatenation at -O2 (GCC PR 105329).
target_compile_options(fuzzytrack_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
                       $<$<BOOL:${FUZZYTRACK_WERROR}>:-Werror>)

include(GNUInstallDirs)

add_subdirectory(fuzzy)
if(FUZZYTRACK_BUILD_ROBOT)
  add_subdirectory(robot)
endif()
if(FUZZYTRACK_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(FUZZYTRACK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(FUZZYTRACK_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(FUZZYTRACK_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(FUZZYTRACK_INSTALL)
  include(CMakePackageConfigHelpers)
  set(targets fuzzy)
  if(FUZZYTRACK_BUILD_ROBOT)
    list(APPEND targets robot)
  endif()
  install(TARGETS ${targets} EXPORT fuzzytrackTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY fuzzy/include/fuzzy DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  if(FUZZYTRACK_BUILD_ROBOT)
    install(DIRECTORY robot/include/robot DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
  install(DIRECTORY rules/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fuzzytrack/rules)
  install(EXPORT fuzzytrackTargets NAMESPACE fuzzytrack:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fuzzytrack)
  configure_package_config_file(cmake/fuzzytrackConfig.cmake.in
                                ${CMAKE_CURRENT_BINARY_DIR}/fuzzytrackConfig.cmake
                                INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fuzzytrack)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/fuzzytrackConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fuzzytrackConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/fuzzytrackConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fuzzytrack)
endif()
