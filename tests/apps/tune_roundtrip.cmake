# `tune` on a tiny budget writes tuned scenarios that `track` loads unchanged.
#   cmake -DTUNE=exe -DTRACK=exe -DCONFIG=file -DWORK=dir -P tune_roundtrip.cmake
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${TUNE} ${CONFIG} --out ${WORK} --threads 2 --no-plots RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
message(STATUS "tune:\n${out}")
if(rc)
  message(FATAL_ERROR "tune failed (${rc}):\n${out}\n${err}")
endif()
foreach(f tuned_samson.ini tuned_kanayama.ini tuning.json validation.md)
  if(NOT EXISTS ${WORK}/${f})
    message(FATAL_ERROR "tune did not write ${f}")
  endif()
endforeach()
if(NOT out MATCHES "\\| samson \\| hand \\(spec\\) \\|" OR NOT out MATCHES "\\| samson \\| auto-tuned \\|")
  message(FATAL_ERROR "no validation rows for samson in the output")
endif()
execute_process(COMMAND ${TRACK} --scenario ${WORK}/tuned_samson.ini RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(rc OR NOT out MATCHES "metric +unit +samson\n")
  message(FATAL_ERROR "track --scenario tuned_samson.ini failed (${rc}):\n${out}\n${err}")
endif()
message(STATUS "track loads the tuned scenario:\n${out}")
