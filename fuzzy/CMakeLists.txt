find_package(Boost 1.74 REQUIRED)  # property_tree (header-only)
find_package(Threads REQUIRED)     # Engine::evaluate_batch

file(GLOB_RECURSE fuzzy_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(fuzzy ${fuzzy_sources})
add_library(fuzzy::fuzzy ALIAS fuzzy)
target_include_directories(fuzzy PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                        $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(fuzzy PUBLIC cxx_std_20)
# Boost is header-only here: a build-time dependency, never asked of the installed package's users.
target_link_libraries(fuzzy PUBLIC Threads::Threads PRIVATE $<BUILD_INTERFACE:Boost::headers> $<BUILD_INTERFACE:fuzzytrack_warnings>)
set_target_properties(fuzzy PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME fuzzy)
# The code generator writes its version into every generated header (docs/codegen.md).
set_source_files_properties(src/codegen/driver.cpp PROPERTIES
                            COMPILE_DEFINITIONS "FUZZYTRACK_VERSION=\"${PROJECT_VERSION}\"")
