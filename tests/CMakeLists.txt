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

# Checks of the tree itself (docs/reliability.md): every skip message of a test starts with
# "skipped: ", and no source file under fuzzy/, robot/, apps/ has more than 800 lines.
add_test(NAME check:skip_messages COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-skip-messages.sh
                                          ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME check:file_sizes COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-limits.sh ${PROJECT_SOURCE_DIR})

# The fuzz harnesses, replayed on their seeds and found crashes (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)

# A separate CMake project that finds the installed package, proving find_package(fuzzytrack).
add_test(NAME consumer:find_package
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
