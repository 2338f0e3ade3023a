# fuzzy_bench: this engine and fuzzylite 6.0 side by side, in one binary, on the same points
# (docs/performance.md). Built by default when fuzzytrack is the top-level project.
#
#   cmake --build build --target fuzzy_bench && build/bench/fuzzy_bench --benchmark_repetitions=5

# bench_python: the Python module against scikit-fuzzy (bench/python/bench_skfuzzy.py,
# docs/python.md, "Benchmark against scikit-fuzzy"). scikit-fuzzy is not a dependency: the script finds it through
# SKFUZZY_PATH in the environment of the build command, and says "skipped: ..." without it.
#
#   SKFUZZY_PATH=/path/to/folder-with-skfuzzy cmake --build build --target bench_python
if(TARGET fuzzytrack_python)
  add_custom_target(bench_python
                    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python
                            ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/bench_skfuzzy.py
                    DEPENDS fuzzytrack_python WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} USES_TERMINAL VERBATIM)
endif()

find_package(benchmark QUIET)  # libbenchmark-dev
if(NOT benchmark_FOUND)
  message(STATUS "fuzzy_bench: Google Benchmark not found (apt-get install libbenchmark-dev): not built")
  return()
endif()

# fuzzylite 6.0 (libfuzzylite-dev): no CMake package or version file, so look for it directly.
find_path(FUZZYLITE_INCLUDE_DIR NAMES fl/Headers.h)
find_library(FUZZYLITE_LIBRARY NAMES fuzzylite)
if(FUZZYLITE_INCLUDE_DIR AND FUZZYLITE_LIBRARY AND NOT TARGET fuzzylite::fuzzylite)
  add_library(fuzzylite::fuzzylite UNKNOWN IMPORTED)
  set_target_properties(fuzzylite::fuzzylite PROPERTIES IMPORTED_LOCATION "${FUZZYLITE_LIBRARY}"
                        INTERFACE_INCLUDE_DIRECTORIES "${FUZZYLITE_INCLUDE_DIR}")
endif()

add_executable(fuzzy_bench fuzzy_bench.cpp)
target_link_libraries(fuzzy_bench PRIVATE fuzzy::fuzzy benchmark::benchmark fuzzytrack_warnings)
target_compile_definitions(fuzzy_bench PRIVATE FUZZYTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# K_P/generated: rules/paper/kp.ini as C99 by `fuzzy codegen` at build time (docs/codegen.md),
# compiled as C (its own library: the project's warning flags are C++ ones).
if(TARGET fuzzy_cli)
  enable_language(C)
  set(kp_generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
  add_custom_command(OUTPUT ${kp_generated_dir}/kp.h ${kp_generated_dir}/kp.c
                     COMMAND fuzzy_cli codegen ${PROJECT_SOURCE_DIR}/rules/paper/kp.ini --out ${kp_generated_dir}
                     DEPENDS fuzzy_cli ${PROJECT_SOURCE_DIR}/rules/paper/kp.ini ${PROJECT_SOURCE_DIR}/rules/paper/kp.rules
                     COMMENT "fuzzy codegen rules/paper/kp.ini" VERBATIM)
  add_library(kp_generated STATIC ${kp_generated_dir}/kp.c ${kp_generated_dir}/kp.h)
  target_include_directories(kp_generated PUBLIC ${kp_generated_dir})
  target_compile_options(kp_generated PRIVATE -std=c99 -pedantic -Wall -Wextra -Wconversion -ffp-contract=off)
  target_link_libraries(fuzzy_bench PRIVATE kp_generated)
  target_compile_definitions(fuzzy_bench PRIVATE FUZZY_BENCH_HAVE_GENERATED=1)
endif()

if(TARGET fuzzylite::fuzzylite)
  message(STATUS "fuzzy_bench: fuzzylite found (${FUZZYLITE_LIBRARY})")
  target_link_libraries(fuzzy_bench PRIVATE fuzzylite::fuzzylite)
  target_compile_definitions(fuzzy_bench PRIVATE FUZZY_BENCH_HAVE_FUZZYLITE=1)
else()
  message(STATUS "fuzzy_bench: fuzzylite not found (apt-get install libfuzzylite-dev): "
                 "built without the fuzzylite cases")
endif()

# The 60 s tracking run needs the robotics library (not built with -DFUZZYTRACK_BUILD_ROBOT=OFF).
if(TARGET robot::robot)
  target_link_libraries(fuzzy_bench PRIVATE robot::robot)
  target_compile_definitions(fuzzy_bench PRIVATE FUZZY_BENCH_HAVE_ROBOT=1)
endif()

# Thread scaling of Engine::evaluate_batch on large batches (docs/performance.md).
add_executable(batch_scaling batch_scaling.cpp)
target_link_libraries(batch_scaling PRIVATE fuzzy::fuzzy fuzzytrack_warnings)
target_compile_definitions(batch_scaling PRIVATE FUZZYTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
