# `fuzzy eval` on the shipped K_P, K_I, K_D (and FLC) engines against the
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
# The exact centroid against fuzzylite 6.0 at resolution 1e6 (tests/data/paper_fuzzylite1e6.csv,
# the cross-check of paper_exact.csv): measured max |difference| over the 321 points kp 1.42e-11,
# ki 1.01e-11, kd 1.20e-11, flc 1.06e-11 (fuzzylite's midpoint sampling), so 1.5e-10.
foreach(engine kp ki kd flc)
  add_test(NAME conformance:eval_${engine}_exact_vs_fuzzylite1e6
           COMMAND ${CMAKE_COMMAND} -DFUZZY=$<TARGET_FILE:fuzzy_cli> -DCOMPARE=$<TARGET_FILE:compare_eval>
                   -DENGINE=${PROJECT_SOURCE_DIR}/rules/paper/${engine}.ini -DPOINTS=${data}/paper_points.csv
                   -DCOMPAT= -DREF=${data}/paper_fuzzylite1e6.csv -DNAME=${engine} -DTOL=1.5e-10
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${engine}_exact_vs_fuzzylite1e6.csv
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_compare.cmake)
endforeach()

# The peers' own example files, read from their installed packages at test time
# (docs/interoperability.md, "Conformance: the peers' own files, read from their packages").
add_executable(peer_compare peer_compare.cpp)
target_link_libraries(peer_compare PRIVATE fuzzy::fuzzy fuzzytrack_warnings)
set(fl_examples /usr/share/doc/fuzzylite/examples)
# The 18 fuzzylite examples with a .fld table (folder/name), and the outputs whose exact value is
# comparable with fuzzylite at resolution 1e6: all, except where fuzzylite's definition differs
# (docs/defuzzification.md): its Tsukamoto inverse of SShape, ZShape and Concave is not the
# inverse and it leaves a sigmoid's unclamped; its mean of maximum is the first plateau's middle.
set(fl_cases hybrid/ObstacleAvoidance hybrid/tipper mamdani/AllTerms mamdani/Laundry
    mamdani/ObstacleAvoidance mamdani/SimpleDimmer mamdani/SimpleDimmerChained
    mamdani/SimpleDimmerInverse mamdani/octave/investment_portfolio
    mamdani/octave/mamdani_tip_calculator takagi-sugeno/ObstacleAvoidance takagi-sugeno/SimpleDimmer
    takagi-sugeno/approximation takagi-sugeno/octave/cubic_approximator
    takagi-sugeno/octave/heart_disease_risk takagi-sugeno/octave/linear_tip_calculator
    takagi-sugeno/octave/sugeno_tip_calculator tsukamoto/tsukamoto)
set(exact_outputs_tsukamoto_tsukamoto Ramps)
set(exact_outputs_mamdani_Laundry Cycle)
# The tolerance of each exact-vs-fuzzylite@1e6 comparison: about 10x the measured max |difference|
# over the example's outputs (in parentheses; `ctest -R conformance:fuzzylite_exact -V` prints them),
# never looser than 1e-5. The differences are fuzzylite's: its midpoint sampling of a centroid or a
# mean of maximum at 1e6 samples, and its dropping of rule degrees <= 1e-6 (sugeno_tip_calculator);
# where nothing is integrated they are 0, and 1e-13 leaves room for summation-order rounding.
set(exact_tol_hybrid_ObstacleAvoidance 1e-11)                  # 8.33e-13
set(exact_tol_hybrid_tipper 5e-9)                              # 3.41e-10
set(exact_tol_mamdani_AllTerms 5e-6)                           # 4.21e-7
set(exact_tol_mamdani_Laundry 1e-5)                            # 9.89e-6 (Cycle, a mean of maximum)
set(exact_tol_mamdani_ObstacleAvoidance 1e-11)                 # 8.33e-13
set(exact_tol_mamdani_SimpleDimmer 1e-10)                      # 6.27e-12
set(exact_tol_mamdani_SimpleDimmerChained 1e-7)                # 6.50e-9
set(exact_tol_mamdani_SimpleDimmerInverse 1e-7)                # 6.50e-9
set(exact_tol_mamdani_octave_investment_portfolio 1e-5)        # 6.67e-6
set(exact_tol_mamdani_octave_mamdani_tip_calculator 5e-10)     # 2.04e-11
set(exact_tol_takagi-sugeno_ObstacleAvoidance 1e-13)           # 0
set(exact_tol_takagi-sugeno_SimpleDimmer 1e-13)                # 0
set(exact_tol_takagi-sugeno_approximation 1e-13)               # 0
set(exact_tol_takagi-sugeno_octave_cubic_approximator 1e-13)   # 0
set(exact_tol_takagi-sugeno_octave_heart_disease_risk 1e-13)   # 0
set(exact_tol_takagi-sugeno_octave_linear_tip_calculator 1e-13)  # 0
set(exact_tol_takagi-sugeno_octave_sugeno_tip_calculator 1e-5)   # 3.27e-6 (CheapTip)
set(exact_tol_tsukamoto_tsukamoto 1e-13)                       # 0 (Ramps)
function(peer_test name)
  cmake_parse_arguments(P "" "ENGINE;REF;REF_ENGINE;COMPAT;RESOLUTION;TOL" "OUTPUTS" ${ARGN})
  add_test(NAME conformance:${name}
           COMMAND ${CMAKE_COMMAND} -DFUZZY=$<TARGET_FILE:fuzzy_cli> -DTOOL=$<TARGET_FILE:peer_compare>
                   -DENGINE=${P_ENGINE} -DREF=${P_REF} -DREF_ENGINE=${P_REF_ENGINE} -DCOMPAT=${P_COMPAT}
                   -DRESOLUTION=${P_RESOLUTION} -DTOL=${P_TOL} "-DOUTPUTS=${P_OUTPUTS}" -DNAME=${name}
                   -DOUTDIR=${CMAKE_CURRENT_BINARY_DIR}/peers -P ${CMAKE_CURRENT_SOURCE_DIR}/run_peer.cmake)
  set_tests_properties(conformance:${name} PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
endfunction()
foreach(case ${fl_cases})
  string(REPLACE "/" "_" id ${case})
  set(base ${fl_examples}/${case})
  # fuzzylite's own answers (its .fld), in its compatibility mode: 1e-6.
  peer_test(fuzzylite_fld_${id} ENGINE ${base}.fll REF ${base}.fld COMPAT fuzzylite TOL 1e-6)
  # The exact mode against fuzzylite at resolution 1e6 (tests/data/fuzzylite_examples), to exact_tol_ID.
  if(NOT DEFINED exact_tol_${id})
    message(FATAL_ERROR "tests/conformance: no exact_tol_${id}")
  endif()
  peer_test(fuzzylite_exact_${id} ENGINE ${base}.fll REF ${data}/fuzzylite_examples/${id}.csv
            TOL ${exact_tol_${id}} OUTPUTS ${exact_outputs_${id}})
  # The .fis and .fcl twins that fuzzylite exported agree with the .fll (same sampling for all),
  # except the .fis twins that do not hold the same engine (docs/interoperability.md):
  # conditions on outputs (Laundry, SimpleDimmerChained, SimpleDimmerInverse: fuzzylite wrote
  # rules without conditions, which the reader refuses with their line and column), lock-previous
  # (approximation: dropped by fuzzylite's exporter) and hedges (investment_portfolio,
  # sugeno_tip_calculator: the .fis code .3 is μ³ in MATLAB and Octave, which the reader follows,
  # where fuzzylite reads its own "extremely").
  foreach(twin fis fcl)
    if(twin STREQUAL "fis" AND id MATCHES "Laundry|SimpleDimmerChained|SimpleDimmerInverse|approximation|investment_portfolio|sugeno_tip")
      continue()
    endif()
    peer_test(fuzzylite_twin_${twin}_${id} ENGINE ${base}.${twin} REF ${base}.fld REF_ENGINE ${base}.fll
              COMPAT fuzzylite RESOLUTION 1000 TOL 1e-9)
  endforeach()
endforeach()

# Octave's toolkit demos, in its compatibility mode, against Octave's evalfis on the same points
# (tests/data/octave_demos/*.csv, made by tests/data/generate/octave_demos.m): 1e-9 Mamdani,
# 1e-12 Sugeno.
set(octave_demos /usr/share/octave/packages/fuzzy-logic-toolkit-0.4.6)
foreach(demo investment_portfolio:1e-9 mamdani_tip_calculator:1e-9 cubic_approximator:1e-12
        heart_disease_risk:1e-12 linear_tip_calculator:1e-12 sugeno_tip_calculator:1e-12)
  string(REPLACE ":" ";" parts ${demo})
  list(GET parts 0 name)
  list(GET parts 1 tol)
  peer_test(octave_${name} ENGINE ${octave_demos}/${name}.fis REF ${data}/octave_demos/${name}.csv
            COMPAT octave TOL ${tol})
endforeach()
