# Tests of the `fuzzy` command-line tool (docs/cli.md) on the shipped engines. Each runs the built
# binary through run_fuzzy.cmake, which checks its exit code, stdout, stderr and the files it wrote.
set(rules ${PROJECT_SOURCE_DIR}/rules)
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(descriptions ${PROJECT_SOURCE_DIR}/tests/data)
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
find_program(FUZZYTRACK_GNUPLOT gnuplot)
string(REPLACE "." "\\." version_regex "${PROJECT_VERSION}")

function(fuzzy_cli_test name)
  add_test(NAME apps:${name}
           COMMAND ${CMAKE_COMMAND} -DFUZZY=$<TARGET_FILE:fuzzy_cli> ${ARGN}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzy.cmake)
endfunction()

# --help and --version, at the top level and per subcommand; usage errors exit with 2
fuzzy_cli_test(version "-DARGS=--version" "-DOUT1=^fuzzy ${version_regex}\n")
fuzzy_cli_test(version_check "-DARGS=check|--version" "-DOUT1=^fuzzy ${version_regex}\n")
fuzzy_cli_test(help "-DARGS=--help" "-DOUT1=eval" "-DOUT2=explain" "-DOUT3=surface")
fuzzy_cli_test(help_eval "-DARGS=eval|--help" "-DOUT1=ENGINE" "-DOUT2=--compat" "-DOUT3=--resolution")
fuzzy_cli_test(help_surface "-DARGS=surface|--help" "-DOUT1=--grid" "-DOUT2=--out")
fuzzy_cli_test(usage_no_command "-DARGS=" -DRC=2)
fuzzy_cli_test(usage_unknown_command "-DARGS=chek|x.ini" -DRC=2 "-DERR1=did you mean 'check'")
fuzzy_cli_test(usage_no_engine "-DARGS=eval" -DRC=2)
fuzzy_cli_test(usage_bad_compat "-DARGS=eval|${rules}/paper/kp.ini|--compat|matlab" -DRC=2)

# eval: closed forms F_KP(0, 0) = 2/3, F_KP(-1, -1) = 1/9, F_KI(-1, -1) = 1/6, F_KI(0, 0) = 1/2,
# printed as the shortest text that reads back to the same double (or as %.17g). 2/3 is
# 0.6666666666666666 (%.17g: 0.66666666666666663); the pattern admits the doubles within 1e-15 of
# it, the tolerance of tests/fuzzy/test_engine.cpp (the engine returns 0.6666666666666665 today).
fuzzy_cli_test(eval_kp "-DARGS=eval|${rules}/paper/kp.ini|${data}/kp_points.csv"
               "-DOUT1=^e,de,kp\r?\n0,0,0\\.666666666666666[4-7][0-9]?\r?\n"
               "-DOUT2=\n-1,-1,0\\.11111111111111110?\r?\n")
fuzzy_cli_test(eval_stdin_columns_swapped "-DARGS=eval|${rules}/paper/ki.ini" "-DSTDIN=${data}/ki_swapped.csv"
               "-DOUT1=^de,e,ki\r?\n-1,-1,0\\.16666666666666666\r?\n" "-DOUT2=\n0,0,0\\.5\r?\n")
fuzzy_cli_test(eval_json "-DARGS=eval|${descriptions}/description/kp.json|${data}/kp_points.csv"
               "-DOUT1=\n-1,-1,0\\.11111111111111110?\r?\n")
fuzzy_cli_test(eval_compat_fuzzylite "-DARGS=eval|${rules}/paper/kp.ini|${data}/kp_points.csv|--compat|fuzzylite"
               "-DOUT1=\n0,0,0\\.666")
fuzzy_cli_test(eval_compat_octave
               "-DARGS=eval|${rules}/paper/kp.ini|${data}/kp_points.csv|--compat|octave|--resolution|1001"
               "-DOUT1=\n0,0,0\\.666")
fuzzy_cli_test(eval_missing_engine "-DARGS=eval|${work}/no_such_dir/missing.ini|${data}/kp_points.csv" -DRC=1
               "-DERR1=cannot read" "-DERR2=no_such_dir/missing\\.ini")
fuzzy_cli_test(eval_unknown_column "-DARGS=eval|${rules}/paper/kp.ini|${data}/unknown_column.csv" -DRC=1
               "-DERR1=unknown_column\\.csv:1:3: error: unknown column 'dx'" "-DERR2=did you mean 'de'")
fuzzy_cli_test(eval_missing_column "-DARGS=eval|${rules}/paper/kp.ini|${data}/missing_column.csv" -DRC=1
               "-DERR1=missing column for input 'de'")
fuzzy_cli_test(eval_bad_number "-DARGS=eval|${rules}/paper/kp.ini|${data}/bad_number.csv" -DRC=1
               "-DERR1=bad_number\\.csv:3:6: error: expected a number for 'de', found '0\\.2x'")

# check: summary, warnings like a compiler's, --werror
fuzzy_cli_test(check_kp "-DARGS=check|${rules}/paper/kp.ini" "-DOUT1=input  e on \\[-1, 1\\], 5 terms"
               "-DOUT2=rules: 25" "-DOUT3=valid, no warnings")
fuzzy_cli_test(check_tipper "-DARGS=check|${rules}/examples/tipper.ini|--werror" "-DOUT1=valid, no warnings")
fuzzy_cli_test(check_warnings "-DARGS=check|${data}/warnings.ini" "-DOUT1=valid, 4 warnings"
               "-DERR1=warnings\\.ini:7:8: warning: input 'x' is not covered on \\[3, 7\\]"
               "-DERR2=warnings\\.rules:5:1: warning: duplicate rule"
               "-DERR3=missing combination: no rule for 'x is high and z is b'")
fuzzy_cli_test(check_werror "-DARGS=check|--werror|${data}/warnings.ini" -DRC=1 "-DERR1=unused-output-term")
fuzzy_cli_test(check_bad_description "-DARGS=check|${descriptions}/bad_description/unknown_key.ini" -DRC=1
               "-DERR1=unknown_key\\.ini:4:1: error: unknown key 'conjuction'")

# explain: the text rule viewer
fuzzy_cli_test(explain_kp "-DARGS=explain|${rules}/paper/kp.ini|e=0.3|de=-0.7" "-DOUT1=rules fired: 4 of 25"
               "-DOUT2=kp\\.rules:7:13: if e is PS and de is NS then kp is PM" "-DOUT3=\\^ kp = 0\\.52")
fuzzy_cli_test(explain_tipper "-DARGS=explain|${rules}/examples/tipper.ini|food=8|service=3"
               "-DOUT1=input service = 3" "-DOUT2=\ntip = [0-9.]+\n")
fuzzy_cli_test(explain_missing_input "-DARGS=explain|${rules}/paper/kp.ini|e=0.3" -DRC=2
               "-DERR1=missing value for input 'de'")

# surface: CSV to stdout, or files (and gnuplot plots when gnuplot is installed)
fuzzy_cli_test(surface_csv "-DARGS=surface|${rules}/paper/kp.ini|--grid|5"
               "-DOUT1=^e,de,kp\r?\n-1,-1,0\\.1111" "-DOUT2=\n0,0,0\\.666" "-DOUT3=\n1,1,[0-9.]+\r?\n$")
set(surface_files ${work}/surface/surface.csv)
if(FUZZYTRACK_GNUPLOT)
  list(APPEND surface_files ${work}/surface/surface.png ${work}/surface/surface.svg ${work}/surface/terms_e.png
       ${work}/surface/terms_de.svg ${work}/surface/terms_kp.png ${work}/surface/surface.gp)
endif()
string(REPLACE ";" "|" surface_files "${surface_files}")
fuzzy_cli_test(surface_out "-DARGS=surface|${rules}/paper/kp.ini|--grid|11|--out|${work}/surface"
               "-DCLEAN=${work}/surface" "-DFILES=${surface_files}" "-DOUT1=wrote .*surface\\.csv")
fuzzy_cli_test(surface_without_gnuplot "-DARGS=surface|${rules}/paper/kp.ini|--grid|5|--out|${work}/surface_nognuplot"
               "-DCLEAN=${work}/surface_nognuplot" -DNO_PATH=1 "-DERR1=gnuplot not found"
               "-DFILES=${work}/surface_nognuplot/surface.csv" "-DNO_FILES=${work}/surface_nognuplot/surface.png")

# convert: between formats by extension; the converted engines evaluate to the same bits
fuzzy_cli_test(help_lists_convert "-DARGS=--help" "-DOUT1=convert")
fuzzy_cli_test(help_convert "-DARGS=convert|--help" "-DOUT1=IN" "-DOUT2=OUT" "-DOUT3=\\.json")
fuzzy_cli_test(convert_json "-DARGS=convert|${rules}/paper/kp.ini|${work}/convert/kp.json" "-DCLEAN=${work}/convert"
               "-DOUT1=^wrote [^\n]*convert/kp\\.json\r?\n$" "-DFILES=${work}/convert/kp.json")
fuzzy_cli_test(convert_ini "-DARGS=convert|${descriptions}/description/kp.xml|${work}/convert_ini/kp.ini"
               "-DCLEAN=${work}/convert_ini" "-DOUT1=wrote [^\n]*kp\\.ini\r?\nwrote [^\n]*kp\\.rules"
               "-DFILES=${work}/convert_ini/kp.ini|${work}/convert_ini/kp.rules")
fuzzy_cli_test(convert_unsupported "-DARGS=convert|${rules}/paper/kp.ini|${work}/convert_bad/kp.abc" -DRC=1
               "-DCLEAN=${work}/convert_bad" "-DERR1=unsupported extension '\\.abc'"
               "-DERR2=known: \\.ini, \\.json, \\.xml" "-DNO_FILES=${work}/convert_bad/kp.abc")
fuzzy_cli_test(convert_bad_input "-DARGS=convert|${descriptions}/bad_description/block_rule_error.ini|${work}/convert_bad/x.json"
               -DRC=1 "-DCLEAN=${work}/convert_bad" "-DERR1=block_rule_error\\.ini:17:25: error: unknown output variable 'z'"
               "-DNO_FILES=${work}/convert_bad/x.json")
fuzzy_cli_test(convert_missing_output "-DARGS=convert|${rules}/paper/kp.ini" -DRC=2)
fuzzy_cli_test(check_unsupported_extension "-DARGS=check|${data}/kp_points.csv" -DRC=1
               "-DERR1=kp_points\\.csv': unsupported extension '\\.csv'")
foreach(engine paper/kp paper/ki paper/flc examples/tipper)
  string(REPLACE "/" "_" stem "${engine}")
  add_test(NAME apps:convert_roundtrip_${stem}
           COMMAND ${CMAKE_COMMAND} -DFUZZY=$<TARGET_FILE:fuzzy_cli> -DENGINE=${rules}/${engine}.ini
                   -DWORK=${work}/convert_roundtrip_${stem} -P ${CMAKE_CURRENT_SOURCE_DIR}/convert_roundtrip.cmake)
endforeach()

# compile (docs/surface-table.md): a certified table as a C header; refusals name the engine file
fuzzy_cli_test(help_compile "-DARGS=compile|--help" "-DOUT1=--grid" "-DOUT2=--placement" "-DOUT3=--tolerance")
fuzzy_cli_test(compile_uniform "-DARGS=compile|${rules}/paper/ki.ini|--grid|5|--placement|uniform|--name|ki5"
               "-DOUT1=static inline double ki5\\(double x, double y\\)" "-DOUT2=inv_hx = 2\\.0"
               "-DERR1=^ki5: output 'ki', 5 x 5 uniform nodes")
fuzzy_cli_test(compile_stdout "-DARGS=compile|${rules}/paper/kp.ini|--grid|9x5"
               "-DOUT1=^/\\* kp_table: output 'kp'" "-DOUT2=static const double kp_table_values\\[45\\]"
               "-DERR1=^kp_table: output 'kp', 9 x 5 (graded|uniform) nodes over e x de" "-DERR2=certified max error 0\\.[0-9]+ \\(attained")
fuzzy_cli_test(compile_bad_grid "-DARGS=compile|${rules}/paper/kp.ini|--grid|33y33" -DRC=2
               "-DERR1=--grid: '33y33' is not N or NXxNY")
fuzzy_cli_test(compile_unknown_output "-DARGS=compile|${rules}/paper/kp.ini|--output|kq" -DRC=1
               "-DERR1=unknown output 'kq'")
fuzzy_cli_test(compile_refused "-DARGS=compile|${descriptions}/engines/kp_gauss.ini|--out|${work}/compile_refused/t.h" -DRC=1
               "-DCLEAN=${work}/compile_refused" "-DERR1=kp_gauss\\.ini: error: cannot compile a surface table of engine 'kp_gauss': term '[A-Z]+' of output 'kp' is a gaussian"
               "-DNO_FILES=${work}/compile_refused/t.h")
find_program(FUZZYTRACK_CC NAMES cc gcc clang)
if(FUZZYTRACK_CC)
  add_test(NAME apps:compile_c_header
           COMMAND ${CMAKE_COMMAND} -DFUZZY=$<TARGET_FILE:fuzzy_cli> -DENGINE=${rules}/paper/kp.ini
                   -DCC=${FUZZYTRACK_CC} -DSRC=${data}/table_check.c -DWORK=${work}/compile_c_header
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_c_header.cmake)
endif()

# a NaN input: the row is still written (NaN output), the error names file, line and column, exit 1
fuzzy_cli_test(eval_nan_row "-DARGS=eval|${rules}/paper/kp.ini|${data}/nan_row.csv" -DRC=1
               "-DOUT1=\n0\\.3,nan,nan" "-DERR1=nan_row\\.csv:3:5: error: input 'de' is nan")

# explain: a NaN input, or one outside its range with out_of_range = error, is an error of that
# argument (exit 1, as eval's row), after the explanation with its NaN outputs
fuzzy_cli_test(explain_nan "-DARGS=explain|${rules}/paper/kp.ini|e=0.3|de=nan" -DRC=1 "-DOUT1=\nkp = nan\n"
               "-DERR1=^fuzzy: error: argument 2 \\('de=nan'\\): input 'de' is nan: the outputs are nan\n$")
fuzzy_cli_test(explain_huge_number "-DARGS=explain|${rules}/paper/kp.ini|e=1e-400|de=0" -DRC=2
               "-DERR1='1e-400' for input 'e' is out of range for a double")

# Files that cannot be read: the reason in words (permission denied: tests/fuzzy/test_file.cpp)
fuzzy_cli_test(eval_no_such_csv "-DARGS=eval|${rules}/paper/kp.ini|${work}/no_such_dir/nosuch.csv" -DRC=1
               "-DERR1=^fuzzy: error: cannot read CSV file '[^']*nosuch\\.csv': no such file\n$")
fuzzy_cli_test(eval_directory_csv "-DARGS=eval|${rules}/paper/kp.ini|${data}" -DRC=1
               "-DERR1=^fuzzy: error: cannot read CSV file '[^']*data': it is a directory\n$")

# Names as the engine's file spells them (Food-Quality; the engine's identifier is Food__Quality):
# in the CSV header (either spelling), the columns written, explain, check and surface
fuzzy_cli_test(eval_dash_names "-DARGS=eval|${data}/dash_names.fis|${data}/dash_names.csv"
               "-DOUT1=^Food-Quality,Tip-Amount\n0,0\\.25\n10,0\\.75\n$")
fuzzy_cli_test(eval_dash_names_identifier "-DARGS=eval|${data}/dash_names.fis|${data}/dash_names_identifier.csv"
               "-DOUT1=^Food-Quality,Tip-Amount\n10,0\\.75\n$")
fuzzy_cli_test(eval_dash_names_unknown "-DARGS=eval|${data}/dash_names.fis" "-DSTDIN=${data}/kp_points.csv" -DRC=1
               "-DERR1=unknown column 'e': not an input of engine 'Dash-Names' \\(known: Food-Quality\\)")
fuzzy_cli_test(explain_dash_names "-DARGS=explain|${data}/dash_names.fis|Food-Quality=10" "-DOUT1=\ninput Food-Quality = 10\n"
               "-DOUT2=if Food-Quality is good then Tip-Amount is high\n" "-DOUT3=\nTip-Amount = 0\\.75\n$")
fuzzy_cli_test(check_dash_names "-DARGS=check|${data}/dash_names.fis" "-DOUT1=input  Food-Quality on \\[0, 10\\]"
               "-DOUT2=output Tip-Amount on \\[0, 1\\]")
fuzzy_cli_test(surface_dash_names "-DARGS=surface|${data}/dash_names.fis|--grid|2" "-DOUT1=^Food-Quality,Tip-Amount\n0,0\\.25\n10,0\\.75\n$")
# every demo of Octave's toolkit, with its .fis names in the header, under --compat octave
add_test(NAME apps:eval_octave_demos
         COMMAND ${CMAKE_COMMAND} -DFUZZY=$<TARGET_FILE:fuzzy_cli> -DREFERENCES=${descriptions}/octave_demos
                 -DWORK=${work}/eval_octave_demos -P ${CMAKE_CURRENT_SOURCE_DIR}/eval_octave_demos.cmake)
set_tests_properties(apps:eval_octave_demos PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")

# check: no rules, and an output that no rule concludes, are warnings
fuzzy_cli_test(check_no_rules "-DARGS=check|${data}/no_rules.ini" "-DOUT1=rules: 0\nvalid, 1 warning\n"
               "-DERR1=no_rules\\.ini: warning: engine 'kp' has no rules: every output is always its default \\[-Wno-rules\\]")
fuzzy_cli_test(check_no_rules_werror "-DARGS=check|--werror|${data}/no_rules.ini" -DRC=1 "-DERR1=-Wno-rules")
fuzzy_cli_test(check_unconcluded_output "-DARGS=check|${data}/unconcluded_output.ini" "-DOUT1=valid, 1 warning\n"
               "-DERR1=unconcluded_output\\.ini:[0-9]+:[0-9]+: warning: output 'w' is concluded by no rule: it is always its default \\(0\\.5\\) \\[-Wunconcluded-output\\]")

# fuzzylite's reading of a triangle in a weighted output: a [-Wreading] warning; a .fis refuses it
set(fll_wild ${descriptions}/fll_wild/weighted_nonmonotonic.fll)
fuzzy_cli_test(check_fll_leniency "-DARGS=check|${fll_wild}" "-DOUT1=valid, 3 warnings\n"
               "-DERR1=weighted_nonmonotonic\\.fll:20:9: warning: output 'y' term 'mid' is a triangle in a weighted-average output: read as fuzzylite 6\\.0 does, z = [^ ]+\\(w\\) at the rule's degree \\[-Wreading\\]"
               "-DERR2=weighted_nonmonotonic\\.fll:41:9: warning: output 'yt' term 'up' is a ramp in a weighted-average output of type TakagiSugeno")
fuzzy_cli_test(eval_fll_leniency "-DARGS=eval|--compat|fuzzylite|${fll_wild}" "-DSTDIN=${data}/fll_leniency_point.csv"
               "-DOUT1=^x,y,ys,yt\r?\n0\\.25,3\\.08333333333333[0-9]*,0\\.84337502132871[0-9]*,0\\.80625\r?\n$"
               "-DERR1=\\[-Wreading\\]")
fuzzy_cli_test(convert_fll_leniency_fis "-DARGS=convert|${fll_wild}|${work}/convert_fll/w.fis" -DRC=1
               "-DCLEAN=${work}/convert_fll" "-DNO_FILES=${work}/convert_fll/w.fis"
               "-DERR1=cannot write a \\.fis: output 'y' reads its non-monotonic terms as fuzzylite 6\\.0 does \\(z = [^ ]+\\(w\\) at the rule's degree\\), which a \\.fis cannot express")

# CSV data: numbers beyond a double, other separators, binary headers cut and escaped
fuzzy_cli_test(eval_underflow "-DARGS=eval|${rules}/paper/kp.ini" "-DSTDIN=${data}/underflow.csv" -DRC=1
               "-DERR1=<stdin>:2:5: error: '1e-400' for 'de' is out of range for a double")
fuzzy_cli_test(eval_semicolons "-DARGS=eval|${rules}/paper/kp.ini" "-DSTDIN=${data}/semicolons.csv" -DRC=1
               "-DERR1=<stdin>:1:1: error: the header has no ',' but 1 ';': this reader expects ',' between the columns \\(e,de\\)")
fuzzy_cli_test(eval_tabs "-DARGS=eval|${rules}/paper/kp.ini" "-DSTDIN=${data}/tabs.csv" -DRC=1
               "-DERR1=the header has no ',' but 1 tabs: this reader expects ','")
fuzzy_cli_test(eval_binary_header "-DARGS=eval|${rules}/paper/kp.ini" "-DSTDIN=${data}/binary_header.csv" -DRC=1
               "-DERR1=^<stdin>:1:1: error: unknown column '\\\\x7FELF\\\\x02\\\\x01[^\n]+…': not an input"
               "-DERR2=\n    …\n    \\^\n$")

# options: readable ranges, "not a number", the parser's messages prefixed like the others
fuzzy_cli_test(usage_negative_resolution "-DARGS=eval|${rules}/paper/kp.ini|--resolution|-5" -DRC=2
               "-DERR1=^fuzzy: error: --resolution: -5 is not in \\[0, 100000000\\]\nRun with --help")
fuzzy_cli_test(usage_compile_grid_not_number "-DARGS=compile|${rules}/paper/kp.ini|--grid|2x" -DRC=2
               "-DERR1=--grid: '2x' is not N or NXxNY: '' is not a number")
fuzzy_cli_test(usage_surface_grid_not_number "-DARGS=surface|${rules}/paper/kp.ini|--grid|2x" -DRC=2
               "-DERR1=^fuzzy: error: --grid: '2x' is not a number\n")
fuzzy_cli_test(usage_parser_prefix "-DARGS=eval|${rules}/paper/kp.ini|--frob" -DRC=2
               "-DERR1=^fuzzy: error: The following argument was not expected: --frob\nRun with --help")

# F_KP(0.3, -0.7) = 49/93, whose nearest double is 0.5268817204301075; the engine's exact centroid,
# a sum of floating-point pieces, prints the next double up, 0.5268817204301076 (docs/cli.md)
fuzzy_cli_test(eval_kp_49_93 "-DARGS=eval|${rules}/paper/kp.ini" "-DSTDIN=${data}/kp_49_93.csv"
               "-DOUT1=^e,de,kp\n0\\.3,-0\\.7,0\\.526881720430107[56]\n$")
add_test(NAME apps:docs_eval_value
         COMMAND ${CMAKE_COMMAND} -DFUZZY=$<TARGET_FILE:fuzzy_cli> -DDOC=${PROJECT_SOURCE_DIR}/docs/cli.md
                 -DENGINE=${rules}/paper/kp.ini -DPOINTS=${data}/kp_49_93.csv -P ${CMAKE_CURRENT_SOURCE_DIR}/docs_eval_value.cmake)

# The tracking demo `track` (docs/tracking.md): the README's main command prints both cases'
# tables for all five controllers; errors exit non-zero with the path; output is deterministic.
if(TARGET track)
  function(track_test name)
    add_test(NAME apps:track_${name}
             COMMAND ${CMAKE_COMMAND} -DFUZZY=$<TARGET_FILE:track> ${ARGN}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzy.cmake)
  endfunction()
  track_test(default "-DARGS=" "-DOUT1=case nominal[^\n]*\nmetric +unit +kanayama +samson +pid +fpid +flc"
             "-DOUT2=case dist[^\n]*\nmetric +unit +kanayama +samson +pid +fpid +flc" "-DOUT3=\nRMS_p_lap2 ")
  track_test(help "-DARGS=--help" "-DOUT1=--scenario" "-DOUT2=--out")
  track_test(missing_scenario "-DARGS=--scenario|${work}/no_such.ini" -DRC=1 "-DERR1=no_such\\.ini")
  add_test(NAME apps:track_deterministic
           COMMAND ${CMAKE_COMMAND} -DTRACK=$<TARGET_FILE:track> -DWORK=${work}/track_det
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/track_deterministic.cmake)
endif()

# Robustness ensembles and tuning (docs/robustness.md).
if(TARGET ensemble)
  function(ensemble_test name)
    add_test(NAME apps:ensemble_${name}
             COMMAND ${CMAKE_COMMAND} -DFUZZY=$<TARGET_FILE:ensemble> ${ARGN} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzy.cmake)
  endfunction()
  ensemble_test(table "-DARGS=${data}/ensemble_small.ini|-j|2"
                "-DOUT1=metric +kanayama +samson +pid +fpid +flc\n" "-DOUT2=\nIAE_p +[0-9.e-]+ ± [0-9.e-]+ \\([0-9.e-]+\\)"
                "-DOUT3=8 runs per controller \\(2 seeds from 11 x 2 pose offsets x 2 perturbations\\)")
  ensemble_test(out "-DARGS=${data}/ensemble_small.ini|--out|${work}/ensemble_out" "-DCLEAN=${work}/ensemble_out"
                "-DFILES=${work}/ensemble_out/ensemble.json|${work}/ensemble_out/runs.csv|${work}/ensemble_out/boxplot/fpid.dat")
  ensemble_test(help "-DARGS=--help" "-DOUT1=--threads" "-DOUT2=--out")
  ensemble_test(bad_controller "-DARGS=${data}/ensemble_bad.ini" -DRC=1
                "-DERR1=ensemble_bad\\.ini:4:15: error: \\[ensemble\\] controllers: unknown controller 'fpdi'"
                "-DERR2=did you mean 'fpid'")
  ensemble_test(missing_config "-DARGS=${work}/no_such_ensemble.ini" -DRC=1 "-DERR1=no_such_ensemble\\.ini")
  add_test(NAME apps:ensemble_threads_identical
           COMMAND ${CMAKE_COMMAND} -DENSEMBLE=$<TARGET_FILE:ensemble> -DCONFIG=${data}/ensemble_small.ini
                   -DWORK=${work}/ensemble_threads -P ${CMAKE_CURRENT_SOURCE_DIR}/ensemble_identical.cmake)
  if(TARGET ensemble_mpi AND MPIEXEC_EXECUTABLE)
    add_test(NAME apps:ensemble_mpi_identical
             COMMAND ${CMAKE_COMMAND} -DENSEMBLE=$<TARGET_FILE:ensemble> -DENSEMBLE_MPI=$<TARGET_FILE:ensemble_mpi>
                     -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DCONFIG=${data}/ensemble_small.ini -DWORK=${work}/ensemble_mpi
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/ensemble_identical.cmake)
    add_test(NAME apps:ensemble_mpi_bad_controller
             COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
                     ${CMAKE_COMMAND} "-DFUZZY=${MPIEXEC_EXECUTABLE}"
                     "-DARGS=--oversubscribe|-np|2|$<TARGET_FILE:ensemble_mpi>|${data}/ensemble_bad.ini" -DRC=1
                     "-DERR1=ensemble_bad\\.ini:4:15: error: \\[ensemble\\] controllers: unknown controller 'fpdi'"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzy.cmake)
    # OpenMPI 4.1 keeps allocations from MPI_Init to exit, which LeakSanitizer reports (in the
    # sanitized suite, scripts/sanitize.sh) from stacks it cannot symbolize: no leak check for the
    # two runs under mpiexec; the ensemble code they run is leak-checked by the threaded tests.
    set_tests_properties(apps:ensemble_mpi_identical apps:ensemble_mpi_bad_controller
                         PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  else()
    add_test(NAME apps:ensemble_mpi_identical
             COMMAND sh -c "echo 'skipped: MPI not found (apt-get install libopenmpi-dev openmpi-bin), ensemble_mpi not built'; exit 77")
    set_tests_properties(apps:ensemble_mpi_identical PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endif()
if(TARGET tune AND TARGET track)
  add_test(NAME apps:tune_roundtrip
           COMMAND ${CMAKE_COMMAND} -DTUNE=$<TARGET_FILE:tune> -DTRACK=$<TARGET_FILE:track>
                   -DCONFIG=${data}/tune_small.ini -DWORK=${work}/tune_small
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tune_roundtrip.cmake)
  add_test(NAME apps:tune_bad_algorithm
           COMMAND ${CMAKE_COMMAND} -DFUZZY=$<TARGET_FILE:tune> "-DARGS=${data}/tune_bad.ini|--out|${work}/tune_bad" -DRC=1
                   "-DERR1=tune_bad\\.ini:4:10: error: \\[tuning\\] global: expected a derivative-free NLopt algorithm"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzy.cmake)
elseif(TARGET ensemble)
  add_test(NAME apps:tune_roundtrip COMMAND sh -c "echo 'skipped: NLopt not found (apt-get install libnlopt-cxx-dev), tune not built'; exit 77")
  set_tests_properties(apps:tune_roundtrip PROPERTIES SKIP_RETURN_CODE 77)
endif()

# The malformed-input corpus (tests/data/malformed.tsv, docs/reliability.md): one test per input,
# each expecting exit 1, the located message and nothing written for the bad line. The file is
# read with string operations, not as a CMake list, since messages contain '[' and ']'.
file(READ ${descriptions}/malformed.tsv manifest)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${descriptions}/malformed.tsv)
set(malformed_count 0)
while(NOT manifest STREQUAL "")
  string(FIND "${manifest}" "\n" eol)
  if(eol EQUAL -1)
    set(row "${manifest}")
    set(manifest "")
  else()
    string(SUBSTRING "${manifest}" 0 ${eol} row)
    math(EXPR next "${eol} + 1")
    string(SUBSTRING "${manifest}" ${next} -1 manifest)
  endif()
  if(row MATCHES "^#" OR row STREQUAL "")
    continue()
  endif()
  if(NOT row MATCHES "^([a-z]+)\t([^\t]+)\t([^\t]+)\t([0-9]+)\t([0-9]+)\t([^\t]*)\t([^\t]+)$")
    message(FATAL_ERROR "malformed.tsv: cannot read the line '${row}'")
  endif()
  set(format ${CMAKE_MATCH_1})
  set(input ${CMAKE_MATCH_2})
  set(reported ${CMAKE_MATCH_3})
  set(line ${CMAKE_MATCH_4})
  set(column ${CMAKE_MATCH_5})
  set(expected "${CMAKE_MATCH_6}")
  set(written ${CMAKE_MATCH_7})
  if(format STREQUAL "scenario" AND NOT TARGET track)
    continue()
  endif()
  add_test(NAME apps:malformed:${input}
           COMMAND ${CMAKE_COMMAND} -DFUZZY=$<TARGET_FILE:fuzzy_cli> -DTRACK=$<$<TARGET_EXISTS:track>:$<TARGET_FILE:track>>
                   -DKP_INI=${rules}/paper/kp.ini -DDATA=${descriptions} -DWORK=${work}/malformed -DFORMAT=${format}
                   -DINPUT=${input} -DREPORTED=${reported} -DLINE=${line} -DCOLUMN=${column} "-DMESSAGE=${expected}"
                   -DWRITTEN=${written} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_malformed.cmake)
  math(EXPR malformed_count "${malformed_count} + 1")
endwhile()
message(STATUS "malformed-input corpus: ${malformed_count} CLI tests (tests/data/malformed.tsv)")

# CRLF line ends and a UTF-8 byte order mark (engine, rule file and CSV): the same rows as LF
fuzzy_cli_test(eval_crlf_bom "-DARGS=eval|${descriptions}/accepted/kp_crlf.ini|${descriptions}/accepted/kp_points_crlf.csv"
               "-DOUT1=^e,de,kp\n0,0,0\\.666666666666666[4-7][0-9]?\n" "-DOUT2=\n-1,-1,0\\.11111111111111110?\n")
if(TARGET track)
  # a diverging run stops with a clear report and exit 1, before any file is written
  track_test(diverging "-DARGS=--scenario|${data}/diverging.ini|--out|${work}/diverging" -DRC=1
             "-DCLEAN=${work}/diverging" "-DERR1=the simulation diverged: case 'nominal', controller 'kanayama'"
             "-DERR2=position error beyond the bound at t = 0\\.000000 s"
             "-DNO_FILES=${work}/diverging/metrics.json|${work}/diverging/nominal_kanayama.csv")
endif()

# Results folders that can be moved: track, ensemble and tune write the same files into any
# folder, and their gnuplot scripts redraw every image from inside a moved copy (docs/tracking.md).
if(TARGET track AND TARGET ensemble)
  add_test(NAME apps:plots_relocatable
           COMMAND ${CMAKE_COMMAND} -DTRACK=$<TARGET_FILE:track> -DENSEMBLE=$<TARGET_FILE:ensemble>
                   -DTUNE=$<$<TARGET_EXISTS:tune>:$<TARGET_FILE:tune>> -DSOURCE=${PROJECT_SOURCE_DIR}
                   -DDATA=${data} -DWORK=${work}/plots_relocatable -DGNUPLOT=${FUZZYTRACK_GNUPLOT}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/plots_relocatable.cmake)
  set_tests_properties(apps:plots_relocatable PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
endif()

# The robot programs' conventions (docs/tracking.md, docs/robustness.md): exit status 0 success,
# 1 failure of the work, 2 usage error, stated in --help; parser messages as "program: error: ...";
# unreadable inputs and unwritable outputs with the reason; warnings of the loaded engines.
if(TARGET track)
  track_test(usage_unknown_option "-DARGS=--frob" -DRC=2
             "-DERR1=^track: error: The following argument was not expected: --frob\nRun with --help")
  track_test(usage_seeds_zero "-DARGS=--seeds|0" -DRC=2 "-DERR1=^track: error: --seeds: 0 is not in \\[1, 100000\\]")
  track_test(usage_seeds_not_a_number "-DARGS=--seeds|2x" -DRC=2 "-DERR1=--seeds: '2x' is not a whole number")
  track_test(usage_unknown_case "-DARGS=--case|nominl" -DRC=2 "-DERR1=--case nominl: no such case" "-DERR2=did you mean 'nominal'")
  track_test(help_exit_status "-DARGS=--help" "-DOUT1=\nExit status: 0 success, 1 failure [^\n]*, 2 usage error")
  track_test(scenario_is_directory "-DARGS=--scenario|${data}" -DRC=1
             "-DERR1=data: error: cannot read scenario file '[^']*data': it is a directory\n$")
  track_test(scenario_missing_reason "-DARGS=--scenario|${work}/no_such.ini" -DRC=1
             "-DERR1=cannot read scenario file '[^']*no_such\\.ini': no such file")
  track_test(out_is_file "-DARGS=--out|${data}/kp_points.csv|--case|nominal|--controller|kanayama" -DRC=1
             "-DERR1=^track: error: cannot write output folder '[^']*kp_points\\.csv': it is a file\n$")
  track_test(warning_engine_without_rules "-DARGS=--scenario|${data}/no_rules_scenario.ini"
             "-DERR1=track: warning: [^\n]*no_rules\\.ini: the engine has no rules: output 'kp' is its default 0\\.666667 whatever the inputs"
             "-DOUT1=metric +unit +fpid\n")
endif()
if(TARGET ensemble)
  ensemble_test(usage_no_file "-DARGS=" -DRC=2 "-DERR1=^ensemble: error: FILE is required\nRun with --help")
  ensemble_test(usage_threads_zero "-DARGS=${data}/ensemble_small.ini|-j|0" -DRC=2
                "-DERR1=^ensemble: error: --threads: 0 is not in \\[1, 1024\\]")
  ensemble_test(help_exit_status "-DARGS=--help" "-DOUT1=^ensemble: a Monte Carlo"
                "-DOUT2=\nExit status: 0 success, 1 failure [^\n]*, 2 usage error")
  ensemble_test(config_is_directory "-DARGS=${data}" -DRC=1
                "-DERR1=data: error: cannot read ensemble file '[^']*data': it is a directory\n$")
  ensemble_test(config_missing_reason "-DARGS=${work}/no_such_ensemble.ini" -DRC=1
                "-DERR1=cannot read ensemble file '[^']*no_such_ensemble\\.ini': no such file")
  ensemble_test(out_is_file "-DARGS=${data}/ensemble_small.ini|--out|${data}/kp_points.csv" -DRC=1
                "-DERR1=^ensemble: error: cannot write output folder '[^']*kp_points\\.csv': it is a file\n$")
  ensemble_test(out_of_range "-DARGS=${data}/ensemble_out_of_range.ini" -DRC=1
                "-DERR1=ensemble_out_of_range\\.ini:5:10: error: \\[ensemble\\] bias_v: '1e400' is out of range for a double")
  # not a terminal: a progress line every 10 % with the time left
  ensemble_test(progress_eta "-DARGS=${data}/ensemble_small.ini|-j|2" "-DERR1=\nensemble: 8/40  ETA [0-9]+ s\n"
                "-DERR2=\nensemble: 40/40\n")
  if(TARGET ensemble_mpi)
    add_test(NAME apps:ensemble_mpi_help
             COMMAND ${CMAKE_COMMAND} -DFUZZY=$<TARGET_FILE:ensemble_mpi> "-DARGS=--help"
                     "-DOUT1=^ensemble_mpi: a Monte Carlo" "-DOUT2=Usage: ensemble_mpi"
                     "-DOUT3=\nExit status: 0 success, 1 failure [^\n]*, 2 usage error"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzy.cmake)
    add_test(NAME apps:ensemble_mpi_version
             COMMAND ${CMAKE_COMMAND} -DFUZZY=$<TARGET_FILE:ensemble_mpi> "-DARGS=--version"
                     "-DOUT1=^ensemble_mpi \\(fuzzytrack\\) ${version_regex}\n" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzy.cmake)
    set_tests_properties(apps:ensemble_mpi_help apps:ensemble_mpi_version PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
    if(MPIEXEC_EXECUTABLE)
      add_test(NAME apps:ensemble_mpi_usage_no_file
               COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
                       ${CMAKE_COMMAND} "-DFUZZY=${MPIEXEC_EXECUTABLE}"
                       "-DARGS=--oversubscribe|-np|2|$<TARGET_FILE:ensemble_mpi>" -DRC=2
                       "-DERR1=^ensemble_mpi: error: FILE is required\nRun with --help for more information\.\n"
                       -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzy.cmake)
      set_tests_properties(apps:ensemble_mpi_usage_no_file PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
    endif()
  endif()
endif()
if(TARGET tune)
  function(tune_test name)
    add_test(NAME apps:tune_${name}
             COMMAND ${CMAKE_COMMAND} -DFUZZY=$<TARGET_FILE:tune> ${ARGN} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzy.cmake)
  endfunction()
  tune_test(usage_unknown_option "-DARGS=${data}/tune_small.ini|--out|${work}/tune_usage|--frob" -DRC=2
            "-DERR1=^tune: error: The following argument was not expected: --frob\nRun with --help")
  tune_test(usage_no_out "-DARGS=${data}/tune_small.ini" -DRC=2 "-DERR1=^tune: error: --out is required")
  tune_test(usage_evaluations_zero "-DARGS=${data}/tune_small.ini|--out|${work}/tune_usage|--evaluations|0" -DRC=2
            "-DERR1=^tune: error: --evaluations: 0 is not in \\[1, 10000000\\]" "-DNO_FILES=${work}/tune_usage")
  tune_test(usage_unknown_controller "-DARGS=${data}/tune_small.ini|--out|${work}/tune_usage|--controller|sampson"
            -DRC=2 "-DERR1=did you mean 'samson'")
  tune_test(help "-DARGS=--help" "-DOUT1=--quick" "-DOUT2=--evaluations N"
            "-DOUT3=\nExit status: 0 success, 1 failure [^\n]*, 2 usage error")
  tune_test(config_is_directory "-DARGS=${data}|--out|${work}/tune_dir" -DRC=1
            "-DERR1=data: error: cannot read tuning file '[^']*data': it is a directory\n$")
  tune_test(out_is_file "-DARGS=${data}/tune_small.ini|--out|${data}/kp_points.csv" -DRC=1
            "-DERR1=^tune: error: cannot write output folder '[^']*kp_points\\.csv': it is a file\n$")
  # --quick: 21 evaluations (1 + 12 + 8, tune_small.ini's 6:4 split) on the first seed only; the summary
  # names how each stage stopped
  tune_test(quick "-DARGS=${data}/tune_small.ini|--quick|--controller|samson|--out|${work}/tune_quick|--no-plots|-j|2"
            "-DCLEAN=${work}/tune_quick" "-DOUT1=budget per controller: 1 \\+ 12 GN_CRS2_LM \\+ 8 LN_BOBYQA evaluations"
            "-DOUT2=\nsamson: J\\(train\\) [0-9.e-]+ -> [0-9.e-]+ in ([1-9]|1[0-9]|2[01]) evaluations \\([0-9.]+ s\\); wrote [^\n]*tuned_samson\\.ini\n"
            "-DOUT3=\n  stopped: global GN_CRS2_LM after [0-9]+ of 12 evaluations: [a-z][^;\n]*; local LN_BOBYQA after [0-9]+ of 8: [a-z][^\n]*\n"
            "-DFILES=${work}/tune_quick/tuned_samson.ini|${work}/tune_quick/tuning.json")
endif()

# .fis files as people write them (docs/formats-fis.md, "Names", "Encoding"): the code page is
# detected, --encoding names another or is a usage error; CSV columns named as written. The value
# at (5, 0.5) is Octave's evalfis of the plain twin (tests/data/fis_wild/octave.csv: 68.495917157467261).
set(wild ${descriptions}/fis_wild)
fuzzy_cli_test(encoding_detected "-DARGS=check|${wild}/names_cp1250.fis" "-DOUT1=input  Obsługa on \\[0, 10\\]"
               "-DERR1=read as windows-1250")
fuzzy_cli_test(encoding_named "-DARGS=check|${wild}/names_cp1250.fis|--encoding|cp1252" "-DOUT1=input  Obs³uga on"
               "-DNO_OUT=Obsługa")
fuzzy_cli_test(encoding_unknown "-DARGS=eval|${wild}/names_cp1250.fis|--encoding|latin9" -DRC=2
               "-DERR1=--encoding: unknown encoding 'latin9' \\(known: utf-8, windows-1252, windows-1250, windows-1254, windows-1251\\)")
fuzzy_cli_test(names_as_written "-DARGS=eval|${wild}/names_ascii.fis|${wild}/names_ascii.csv"
               "-DOUT1=^far left,obstacle\\.pos,Light Level\n5,0\\.5,68\\.4959171574672[56]")

# jFuzzyLogic's FCL (docs/formats-fcl.md, "jFuzzyLogic's dialect"): the readings that differ are
# warned by check and chosen by --compat jfuzzylogic (IEC: max(0.2, min(0.9, 0.1)) / (0.2 + 0.8) =
# 0.2; jFuzzyLogic: min(max(0.2, 0.9), 0.1) / (0.1 + 0.8) = 1/9); every mode on every format.
set(fcl_wild ${PROJECT_SOURCE_DIR}/tests/data/fcl_wild)
fuzzy_cli_test(check_fcl_reading "-DARGS=check|${fcl_wild}/mixed_and_or.fcl"
               "-DERR1=mixed_and_or\\.fcl:30:[0-9]+: warning: AND after OR without parentheses"
               "-DERR2=\\[-Wreading\\]" "-DOUT1=valid, [0-9]+ warnings?")
fuzzy_cli_test(check_fcl_dialect "-DARGS=check|${fcl_wild}/membership_keywords.fcl" "-DOUT1=read as jFuzzyLogic FCL")
# --block: the FUNCTION_BLOCK of a file holding several (v = 3 - 2u: 2.5 at u = 0.25); an unknown one
fuzzy_cli_test(explain_fcl_block "-DARGS=explain|${fcl_wild}/several_blocks.fcl|u=0.25|--block|second"
               "-DOUT1=v = 2\\.5" "-DERR1=read 'second', not 'first'")
fuzzy_cli_test(check_fcl_unknown_block "-DARGS=check|${fcl_wild}/several_blocks.fcl|--block|secnd" -DRC=1
               "-DERR1=several_blocks\\.fcl: error: no FUNCTION_BLOCK 'secnd'.*did you mean 'second'")
fuzzy_cli_test(eval_fcl_iec "-DARGS=eval|${fcl_wild}/mixed_and_or.fcl|${data}/mixed_and_or.csv"
               "-DOUT1=\n0\\.2,0\\.9,0\\.1,0\\.2\r?\n" "-DERR1=warning: AND after OR")
fuzzy_cli_test(eval_fcl_compat_jfuzzylogic
               "-DARGS=eval|${fcl_wild}/mixed_and_or.fcl|${data}/mixed_and_or.csv|--compat|jfuzzylogic"
               "-DOUT1=\n0\\.2,0\\.9,0\\.1,0\\.111111111111111[0-9]*\r?\n")
# symmetric about 3 in every sampled mode (tests/fuzzy/test_fcl_jfuzzylogic.cpp)
fuzzy_cli_test(eval_fcl_compat_octave
               "-DARGS=eval|${fcl_wild}/accu_max.fcl|${data}/accu_x.csv|--compat|octave|--resolution|1001"
               "-DOUT1=\n0\\.5,(3|2\\.99999999[0-9]*|3\\.0000000[0-9]*)\r?\n")
fuzzy_cli_test(eval_fcl_compat_fuzzylite
               "-DARGS=eval|${fcl_wild}/accu_max.fcl|${data}/accu_x.csv|--compat|fuzzylite|--resolution|1000"
               "-DOUT1=\n0\\.5,(3|2\\.99999999[0-9]*|3\\.0000000[0-9]*)\r?\n")
fuzzy_cli_test(eval_ini_compat_jfuzzylogic "-DARGS=eval|${rules}/paper/kp.ini|${data}/kp_points.csv|--compat|jfuzzylogic"
               "-DOUT1=\n0,0,0\\.66")
fuzzy_cli_test(eval_fis_compat_jfuzzylogic
               "-DARGS=eval|${data}/dash_names.fis|${data}/dash_names.csv|--compat|jfuzzylogic"
               "-DOUT1=^Food-Quality,Tip-Amount\r?\n0,0\\.2500000000000[0-9]*\r?\n10,0\\.7(5|49999999999999[0-9]*)\r?\n")
