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

# The Python module (python/, docs/python.md): on by default when the system's Python 3 with NumPy
# and pybind11 (Debian's python3-dev, python3-numpy, pybind11-dev) are found. The system interpreter
# comes first, before any other python3 on PATH (pyenv, a virtualenv): python3-numpy belongs to it.
# -DPython3_EXECUTABLE=... picks another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
set(fuzzytrack_python_default OFF)
if(Python3_FOUND AND pybind11_FOUND AND FUZZYTRACK_TOP_LEVEL)
  set(fuzzytrack_python_default ON)
endif()
option(FUZZYTRACK_BUILD_PYTHON "Build the Python module fuzzytrack (pybind11)" ${fuzzytrack_python_default})
if(FUZZYTRACK_BUILD_PYTHON AND NOT (Python3_FOUND AND pybind11_FOUND))
  message(FATAL_ERROR "FUZZYTRACK_BUILD_PYTHON needs Python 3 with NumPy and pybind11 "
                      "(apt-get install python3-dev python3-numpy pybind11-dev)")
endif()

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
if(FUZZYTRACK_BUILD_PYTHON)
  add_subdirectory(python)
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
  # Two export sets, so that a user of the engine alone needs neither Eigen nor the robot part:
  # find_package(fuzzytrack COMPONENTS fuzzy robot) (cmake/fuzzytrackConfig.cmake.in).
  include(CMakePackageConfigHelpers)
  set(FUZZYTRACK_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/fuzzytrack)
  set(FUZZYTRACK_RULES_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/fuzzytrack/rules)
  install(TARGETS fuzzy EXPORT fuzzytrackFuzzyTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY fuzzy/include/fuzzy DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT fuzzytrackFuzzyTargets NAMESPACE fuzzytrack:: DESTINATION ${FUZZYTRACK_CMAKE_DIR})
  set(FUZZYTRACK_HAS_ROBOT OFF)
  if(FUZZYTRACK_BUILD_ROBOT)
    set(FUZZYTRACK_HAS_ROBOT ON)
    install(TARGETS robot EXPORT fuzzytrackRobotTargets
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
            LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
            INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
    install(DIRECTORY robot/include/robot DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
    install(EXPORT fuzzytrackRobotTargets NAMESPACE fuzzytrack:: DESTINATION ${FUZZYTRACK_CMAKE_DIR})
  endif()
  install(DIRECTORY rules/ DESTINATION ${FUZZYTRACK_RULES_INSTALL_DIR})
  configure_package_config_file(cmake/fuzzytrackConfig.cmake.in
                                ${CMAKE_CURRENT_BINARY_DIR}/fuzzytrackConfig.cmake
                                INSTALL_DESTINATION ${FUZZYTRACK_CMAKE_DIR}
                                PATH_VARS FUZZYTRACK_RULES_INSTALL_DIR)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/fuzzytrackConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fuzzytrackConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/fuzzytrackConfigVersion.cmake
          DESTINATION ${FUZZYTRACK_CMAKE_DIR})
  # pkg-config files for builds without CMake (relocatable: the prefix is found from the .pc file).
  configure_file(cmake/fuzzytrack.pc.in ${CMAKE_CURRENT_BINARY_DIR}/fuzzytrack.pc @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fuzzytrack.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  if(FUZZYTRACK_BUILD_ROBOT)
    configure_file(cmake/fuzzytrack-robot.pc.in ${CMAKE_CURRENT_BINARY_DIR}/fuzzytrack-robot.pc @ONLY)
    install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fuzzytrack-robot.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  endif()
endif()
