# Fuzz harnesses (docs/reliability.md). Each harness is one file fuzz_NAME.cpp defining
# LLVMFuzzerTestOneInput, declared by one fuzzytrack_fuzzer line below:
#   fuzzytrack_fuzzer(NAME LIBS <targets> SEEDS <globs relative to the source dir>)
# With -DFUZZYTRACK_FUZZ=ON (clang) it becomes the libFuzzer binary fuzz_NAME, run by
# scripts/fuzz.sh with dict/NAME.dict and the seeds; in every other build it becomes replay_NAME
# (replay_main.cpp), and the ctest fuzz-replay:NAME passes it the seeds,
# tests/data/fuzz-regressions/NAME/ (the inputs that once crashed it) and
# tests/data/fuzz-regressions/slow/NAME/ (the inputs that once timed out: replayed, but not fed to
# the fuzzer, where each would cost seconds under the sanitizers and its mutations as much).
set(fuzz_seed_root ${CMAKE_CURRENT_BINARY_DIR}/seeds)
set(fuzz_manifest ${CMAKE_CURRENT_BINARY_DIR}/fuzzers.txt)
file(WRITE ${fuzz_manifest} "")

function(fuzzytrack_fuzzer name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LIBS;SEEDS")
  set(seeds ${fuzz_seed_root}/${name})
  file(REMOVE_RECURSE ${seeds})
  file(MAKE_DIRECTORY ${seeds})
  foreach(pattern IN LISTS arg_SEEDS)
    file(GLOB matched LIST_DIRECTORIES false CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${pattern})
    foreach(f IN LISTS matched)  # flattened; the directory goes into the name to keep them apart
      file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${f})
      string(REPLACE "/" "__" flat "${rel}")
      configure_file(${f} ${seeds}/${flat} COPYONLY)
    endforeach()
  endforeach()
  set(regressions ${PROJECT_SOURCE_DIR}/tests/data/fuzz-regressions/${name})
  file(MAKE_DIRECTORY ${regressions})
  if(FUZZYTRACK_FUZZ)
    set(target fuzz_${name})
    add_executable(${target} fuzz_${name}.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target replay_${name})
    add_executable(${target} fuzz_${name}.cpp replay_main.cpp)
    set(slow ${PROJECT_SOURCE_DIR}/tests/data/fuzz-regressions/slow/${name})
    if(IS_DIRECTORY ${slow})
      add_test(NAME fuzz-replay:${name} COMMAND ${target} ${seeds} ${regressions} ${slow})
    else()
      add_test(NAME fuzz-replay:${name} COMMAND ${target} ${seeds} ${regressions})
    endif()
  endif()
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  target_link_libraries(${target} PRIVATE ${arg_LIBS} fuzzytrack_warnings)
  target_compile_definitions(${target} PRIVATE FUZZYTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  file(APPEND ${fuzz_manifest}
       "${name}\t${CMAKE_CURRENT_BINARY_DIR}/${target}\t${CMAKE_CURRENT_SOURCE_DIR}/dict/${name}.dict\t${seeds}\t${regressions}\n")
endfunction()

if(NOT TARGET fuzzy_csv_eval)  # when the apps are not built (the fuzz build)
  add_library(fuzzy_csv_eval STATIC ${PROJECT_SOURCE_DIR}/apps/csv_eval.cpp)
  target_include_directories(fuzzy_csv_eval PUBLIC ${PROJECT_SOURCE_DIR}/apps)
  target_link_libraries(fuzzy_csv_eval PUBLIC fuzzy::fuzzy PRIVATE fuzzytrack_warnings)
endif()

fuzzytrack_fuzzer(rules LIBS fuzzy::fuzzy SEEDS rules/*/*.rules tests/data/bad_rules/*.rules
                  tests/data/engines/*.rules tests/data/malformed/rules/*.rules)
fuzzytrack_fuzzer(description_ini LIBS fuzzy::fuzzy SEEDS rules/paper/*.ini rules/examples/*.ini
                  tests/data/bad_description/*.ini tests/data/engines/*.ini tests/data/malformed/description/*.ini)
fuzzytrack_fuzzer(description_json LIBS fuzzy::fuzzy SEEDS tests/data/description/*.json
                  tests/data/bad_description/*.json tests/data/malformed/description/*.json)
fuzzytrack_fuzzer(description_xml LIBS fuzzy::fuzzy SEEDS tests/data/description/*.xml
                  tests/data/bad_description/*.xml tests/data/malformed/description/*.xml)
fuzzytrack_fuzzer(csv LIBS fuzzy_csv_eval SEEDS tests/apps/data/*.csv tests/data/paper_points.csv
                  tests/data/malformed/csv/*.csv)
fuzzytrack_fuzzer(evaluate LIBS fuzzy::fuzzy SEEDS tests/fuzz/seeds/evaluate/*)
fuzzytrack_fuzzer(fll LIBS fuzzy::fuzzy SEEDS tests/fuzz/seeds/fll/* tests/data/engines/*.fll)
fuzzytrack_fuzzer(fis LIBS fuzzy::fuzzy SEEDS tests/fuzz/seeds/fis/* tests/data/engines/*.fis)
fuzzytrack_fuzzer(fcl LIBS fuzzy::fuzzy SEEDS tests/fuzz/seeds/fcl/* tests/data/fcl/*.fcl)
if(TARGET robot::robot)
  fuzzytrack_fuzzer(scenario LIBS robot::robot SEEDS rules/scenarios/*.ini tests/data/malformed/scenario/*.ini)
endif()
