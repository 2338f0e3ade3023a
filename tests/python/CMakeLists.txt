# The Python module's tests (pytest, Debian's python3-pytest): one ctest test per file,
# python:<file stem without test_>, run against the module in the build tree. A file whose tests all
# skip, or any of whose tests skips, prints "skipped: <reason>" (conftest.py) and is reported as
# skipped, never as a pass.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE fuzzytrack_no_pytest
                OUTPUT_QUIET ERROR_QUIET)
file(GLOB python_test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(f IN LISTS python_test_files)
  get_filename_component(stem ${f} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${stem})
  if(fuzzytrack_no_pytest)
    add_test(NAME python:${name} COMMAND ${CMAKE_COMMAND} -E echo "skipped: pytest not found (python3-pytest)")
  else()
    add_test(NAME python:${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider -rs ${f}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python:${name} PROPERTIES
                         ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;FUZZYTRACK_SOURCE_DIR=${PROJECT_SOURCE_DIR};FUZZYTRACK_DATA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/../data")
  endif()
  set_tests_properties(python:${name} PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
endforeach()
