# The Python module `fuzzytrack` (docs/python.md): the compiled part `fuzzytrack._core` (pybind11,
# python/src/) and the pure-Python package around it (python/fuzzytrack/), laid out in
# ${CMAKE_CURRENT_BINARY_DIR} so that PYTHONPATH=build/python imports it from the build tree.
set(FUZZYTRACK_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/fuzzytrack)

file(GLOB python_binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(fuzzytrack_python MODULE ${python_binding_sources})
set_target_properties(fuzzytrack_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${FUZZYTRACK_PYTHON_PACKAGE_DIR})
target_link_libraries(fuzzytrack_python PRIVATE fuzzy::fuzzy fuzzytrack_warnings)
if(FUZZYTRACK_BUILD_ROBOT)
  target_link_libraries(fuzzytrack_python PRIVATE robot::robot)
  target_compile_definitions(fuzzytrack_python PRIVATE FUZZYTRACK_PYTHON_ROBOT=1)
endif()
target_include_directories(fuzzytrack_python SYSTEM PRIVATE ${Python3_NumPy_INCLUDE_DIRS})

# The pure-Python files (and type stubs) next to _core, copied at build time so that edits show up.
file(GLOB python_package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzzytrack/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/fuzzytrack/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/fuzzytrack/py.typed)
set(python_package_copies)
foreach(f IN LISTS python_package_files)
  get_filename_component(n ${f} NAME)
  add_custom_command(OUTPUT ${FUZZYTRACK_PYTHON_PACKAGE_DIR}/${n}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${FUZZYTRACK_PYTHON_PACKAGE_DIR}/${n}
                     DEPENDS ${f} VERBATIM)
  list(APPEND python_package_copies ${FUZZYTRACK_PYTHON_PACKAGE_DIR}/${n})
endforeach()
add_custom_target(fuzzytrack_python_files ALL DEPENDS ${python_package_copies})
add_dependencies(fuzzytrack_python fuzzytrack_python_files)

if(FUZZYTRACK_INSTALL)
  # Debian's layout: lib/python3/dist-packages is on sys.path for the prefix /usr/local.
  set(FUZZYTRACK_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
      "Where cmake --install puts the fuzzytrack Python package (relative to the prefix)")
  install(TARGETS fuzzytrack_python LIBRARY DESTINATION ${FUZZYTRACK_PYTHON_INSTALL_DIR}/fuzzytrack)
  install(FILES ${python_package_files} DESTINATION ${FUZZYTRACK_PYTHON_INSTALL_DIR}/fuzzytrack)
endif()
