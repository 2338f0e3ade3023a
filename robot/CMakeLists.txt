find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)

file(GLOB robot_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(robot_sources)
  add_library(robot ${robot_sources})
else()
  add_library(robot INTERFACE)
endif()
add_library(robot::robot ALIAS robot)
if(robot_sources)
  target_include_directories(robot PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(robot PUBLIC fuzzy::fuzzy Eigen3::Eigen
                              PRIVATE Boost::headers $<BUILD_INTERFACE:fuzzytrack_warnings>)
  set_target_properties(robot PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME robot)
else()
  target_include_directories(robot INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(robot INTERFACE fuzzy::fuzzy Eigen3::Eigen)
  set_target_properties(robot PROPERTIES EXPORT_NAME robot)
endif()
