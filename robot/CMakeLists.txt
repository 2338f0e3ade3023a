find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# robot::robot: every source of src/ (CONFIGURE_DEPENDS: a new file is picked up by the next build).
file(GLOB robot_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(robot ${robot_sources})
add_library(robot::robot ALIAS robot)
target_include_directories(robot PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                        $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# robot/internal/: headers private to robot and robot_tuning (the INI reader), never installed
target_include_directories(robot PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
target_link_libraries(robot PUBLIC fuzzy::fuzzy Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:fuzzytrack_warnings>)
set_target_properties(robot PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME robot)

# robot::tuning: automatic tuning over ensembles with NLopt (libnlopt-cxx-dev), in its own library
# so that robot::robot needs no optimiser. Not installed. Without NLopt, the tuner is not built.
find_package(NLopt CONFIG QUIET)
if(NLopt_FOUND)
  add_library(robot_tuning STATIC ${CMAKE_CURRENT_SOURCE_DIR}/tuning/src/tuning.cpp)
  add_library(robot::tuning ALIAS robot_tuning)
  target_include_directories(robot_tuning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tuning/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
  if(TARGET NLopt::nlopt_cxx)
    set(FUZZYTRACK_NLOPT_TARGET NLopt::nlopt_cxx)
  else()
    set(FUZZYTRACK_NLOPT_TARGET NLopt::nlopt)
  endif()
  target_link_libraries(robot_tuning PUBLIC robot::robot
                                     PRIVATE ${FUZZYTRACK_NLOPT_TARGET} fuzzytrack_warnings)
else()
  message(STATUS "NLopt not found (apt-get install libnlopt-cxx-dev): the tuner `tune` is not built")
endif()
