# Issue 2's "must show": `fuzzy eval` on the shipped K_P, K_I, K_D (and FLC) engines against the
# exact centroid computed independently (tests/data/paper_exact.csv, 1e-12) and, in the fuzzylite
# mode, against fuzzylite 6.0 at resolution 100 (tests/data/paper_fuzzylite100.csv, 1e-9).
add_executable(compare_eval compare_eval.cpp)
target_link_libraries(compare_eval PRIVATE fuzzytrack_warnings)
set(data ${PROJECT_SOURCE_DIR}/tests/data)
foreach(engine kp ki kd flc)
  foreach(mode exact fuzzylite)
    if(mode STREQUAL "exact")
      set(ref ${data}/paper_exact.csv)
      set(tol 1e-12)
      set(compat "")
    else()
      set(ref ${data}/paper_fuzzylite100.csv)
      set(tol 1e-9)
      set(compat fuzzylite)
    endif()
    add_test(NAME conformance:eval_${engine}_${mode}
             COMMAND ${CMAKE_COMMAND} -DFUZZY=$<TARGET_FILE:fuzzy_cli> -DCOMPARE=$<TARGET_FILE:compare_eval>
                     -DENGINE=${PROJECT_SOURCE_DIR}/rules/paper/${engine}.ini -DPOINTS=${data}/paper_points.csv
                     -DCOMPAT=${compat} -DREF=${ref} -DNAME=${engine} -DTOL=${tol}
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${engine}_${mode}.csv
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/run_compare.cmake)
  endforeach()
endforeach()
