find_package(Catch2 2 REQUIRED)
include(Catch)

# One executable per area; one test file per header inside it.
file(GLOB fuzzy_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzzy/*.cpp)
add_executable(fuzzy_tests main.cpp ${fuzzy_test_sources})
target_link_libraries(fuzzy_tests PRIVATE fuzzy::fuzzy Catch2::Catch2 fuzzytrack_warnings)
target_compile_definitions(fuzzy_tests PRIVATE FUZZYTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           FUZZYTRACK_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
catch_discover_tests(fuzzy_tests TEST_PREFIX "fuzzy:"
                    # A test that WARNs "skipped: ..." (a peer package is absent) is reported as skipped.
                    # (Not SKIP_RETURN_CODE: Catch2 exits with the number of failed assertions.)
                    PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
# As root every file is readable: the permission test runs again as the unprivileged user
# `nobody` (util-linux's setpriv), so "permission denied" is checked in CI too.
find_program(FUZZYTRACK_SETPRIV setpriv)
if(FUZZYTRACK_SETPRIV)
  set(as_nobody ${FUZZYTRACK_SETPRIV} --reuid=65534 --regid=65534 --clear-groups)
  add_test(NAME fuzzy:file_permission_as_nobody
           COMMAND sh -c "if [ \"$(id -u)\" != 0 ]; then echo 'skipped: not root (the test ran as this user)'; \
elif ! \"$0\" \"$1\" \"$2\" \"$3\" test -x \"$4\"; then echo 'skipped: nobody cannot reach the build tree'; \
else exec \"$0\" \"$1\" \"$2\" \"$3\" \"$4\" \"$5\"; fi"
                   ${as_nobody} $<TARGET_FILE:fuzzy_tests> "read_text_file says permission denied")
  set_tests_properties(fuzzy:file_permission_as_nobody PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
endif()
# fuzzylite 6.0 (libfuzzylite-dev), when installed: test_expression.cpp compares with fl::Function.
find_library(FUZZYLITE_LIBRARY fuzzylite)
find_path(FUZZYLITE_INCLUDE_DIR fl/Headers.h)
if(FUZZYLITE_LIBRARY AND FUZZYLITE_INCLUDE_DIR)
  target_include_directories(fuzzy_tests SYSTEM PRIVATE ${FUZZYLITE_INCLUDE_DIR})
  target_link_libraries(fuzzy_tests PRIVATE ${FUZZYLITE_LIBRARY})
  target_compile_definitions(fuzzy_tests PRIVATE FUZZYTRACK_HAVE_FUZZYLITE=1)
endif()

file(GLOB robot_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/robot/*.cpp)
if(FUZZYTRACK_BUILD_ROBOT AND robot_test_sources)
  add_executable(robot_tests main.cpp ${robot_test_sources})
  target_link_libraries(robot_tests PRIVATE robot::robot fuzzy::fuzzy Catch2::Catch2 fuzzytrack_warnings)
  target_compile_definitions(robot_tests PRIVATE FUZZYTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             FUZZYTRACK_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  # tests/robot/test_tuning.cpp; without NLopt it holds one test that WARNs "skipped: ...".
  if(TARGET robot::tuning)
    target_link_libraries(robot_tests PRIVATE robot::tuning)
    target_compile_definitions(robot_tests PRIVATE FUZZYTRACK_HAS_TUNING)
  endif()
  catch_discover_tests(robot_tests TEST_PREFIX "robot:" PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
endif()

if(FUZZYTRACK_BUILD_APPS)
  add_subdirectory(apps)
  add_subdirectory(conformance)
endif()

# The C code generator (docs/codegen.md): generated C compiled at test time with the C compilers
# found here (gcc as `cc`, and clang) and run against fuzzy::Engine; a missing one is skipped.
if(FUZZYTRACK_BUILD_APPS)
  find_program(FUZZYTRACK_CC_PROGRAM NAMES cc gcc)
  find_program(FUZZYTRACK_CLANG_PROGRAM NAMES clang clang-16 clang-15 clang-14)
  foreach(var FUZZYTRACK_CC_PROGRAM FUZZYTRACK_CLANG_PROGRAM)
    if(NOT ${var})
      set(${var} "")
    endif()
  endforeach()
  file(GLOB codegen_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/codegen/*.cpp)
  add_executable(codegen_tests main.cpp ${codegen_test_sources})
  target_link_libraries(codegen_tests PRIVATE fuzzy::fuzzy Catch2::Catch2 fuzzytrack_warnings)
  target_compile_definitions(codegen_tests PRIVATE FUZZYTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             FUZZYTRACK_CC="${FUZZYTRACK_CC_PROGRAM}" FUZZYTRACK_CLANG="${FUZZYTRACK_CLANG_PROGRAM}"
                             FUZZYTRACK_FUZZY_CLI="$<TARGET_FILE:fuzzy_cli>"
                             FUZZYTRACK_CODEGEN_WORK="${CMAKE_CURRENT_BINARY_DIR}/codegen-work")
  add_dependencies(codegen_tests fuzzy_cli)
  catch_discover_tests(codegen_tests TEST_PREFIX "codegen:" PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
  include(codegen/embedded.cmake)
endif()

# Checks of the tree itself (docs/reliability.md): every skip message of a test starts with
# "skipped: ", and no source file under fuzzy/, robot/, apps/ has more than 800 lines.
add_test(NAME check:skip_messages COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-skip-messages.sh
                                          ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME check:file_sizes COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-limits.sh ${PROJECT_SOURCE_DIR})

# The Python module's tests (pytest; tests/python/CMakeLists.txt).
if(FUZZYTRACK_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# The fuzz harnesses, replayed on their seeds and found crashes (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)

# Every shell block of the README and docs/cli.md, run in a scratch copy of the tree; the
# transcripts in docs/cli.md must print what they show, the README's C++ program must compile and
# run (tests/docs/run_doc_blocks.py). With the Python module: the README's Python transcript, and
# docs/python.md's shell and Python blocks, run with the module's interpreter.
find_program(FUZZYTRACK_PYTHON3 python3)
if(FUZZYTRACK_PYTHON3)
  set(doc_files README.md docs/cli.md)
  set(doc_python)
  if(FUZZYTRACK_BUILD_PYTHON)
    set(doc_python --python ${Python3_EXECUTABLE})
    if(EXISTS ${PROJECT_SOURCE_DIR}/docs/python.md)
      list(APPEND doc_files docs/python.md)
    endif()
  endif()
  add_test(NAME docs:shell_blocks
           COMMAND ${FUZZYTRACK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_doc_blocks.py
                   --source ${PROJECT_SOURCE_DIR} --build ${PROJECT_BINARY_DIR} --cxx ${CMAKE_CXX_COMPILER}
                   --scratch ${CMAKE_CURRENT_BINARY_DIR}/docs-scratch ${doc_python} ${doc_files})
else()
  add_test(NAME docs:shell_blocks COMMAND ${CMAKE_COMMAND} -E echo "skipped: python3 not found")
  set_tests_properties(docs:shell_blocks PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
endif()

# The installed package from outside: find_package(fuzzytrack) with and without the robot
# component, pkg-config, and the installed programs (tests/consumer/run_consumer.cmake).
set(installed_programs fuzzy)
foreach(program track ensemble ensemble_mpi tune)
  if(TARGET ${program})
    list(APPEND installed_programs ${program})
  endif()
endforeach()
set(consumer_modes install find_package find_package_robot pkg_config programs)
if(FUZZYTRACK_BUILD_PYTHON)
  list(APPEND consumer_modes python)  # the installed Python package, imported from the prefix
endif()
foreach(mode IN LISTS consumer_modes)
  add_test(NAME consumer:${mode}
           COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DBINARY_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work
                   -DCXX=${CMAKE_CXX_COMPILER} "-DPROGRAMS=${installed_programs}"
                   -DPYTHON=${Python3_EXECUTABLE} -DPYTHON_DIR=${FUZZYTRACK_PYTHON_INSTALL_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
  if(mode STREQUAL "install")
    set_tests_properties(consumer:install PROPERTIES FIXTURES_SETUP consumer_prefix)
  else()
    set_tests_properties(consumer:${mode} PROPERTIES FIXTURES_REQUIRED consumer_prefix)
  endif()
endforeach()
if(NOT FUZZYTRACK_BUILD_ROBOT)
  set_tests_properties(consumer:find_package_robot PROPERTIES DISABLED ON)
endif()
set_tests_properties(consumer:pkg_config PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
