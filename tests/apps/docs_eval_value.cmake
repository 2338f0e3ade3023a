# docs/cli.md shows what `fuzzy eval` prints: its line for the point (0.3, -0.7) of the K_P engine
# must be the CLI's, digit for digit.
#   cmake -DFUZZY=fuzzy -DDOC=docs/cli.md -DENGINE=rules/paper/kp.ini -DPOINTS=kp_49_93.csv -P docs_eval_value.cmake
file(STRINGS "${DOC}" shown REGEX "^0\\.3,-0\\.7,")
list(GET shown 0 shown)
execute_process(COMMAND "${FUZZY}" eval "${ENGINE}" "${POINTS}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCH "\n0\\.3,-0\\.7,[^\n]*" printed "${out}")
string(STRIP "${printed}" printed)
message(STATUS "docs/cli.md: ${shown}\nfuzzy eval:  ${printed}\n${err}")
if(NOT rc EQUAL 0 OR NOT printed STREQUAL shown)
  message(FATAL_ERROR "docs/cli.md shows '${shown}', fuzzy eval prints '${printed}' (exit code ${rc})")
endif()
