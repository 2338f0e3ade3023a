# The results folders of `track --out`, `ensemble --out` and `tune --out` can be moved and
# replotted: two runs into different folders (at different depths) write byte-identical files,
# every one of them compared, and gnuplot, run from inside a moved folder on each script it holds,
# redraws every image. Also checks the scripts name no absolute path.
#   cmake -DTRACK=exe -DENSEMBLE=exe [-DTUNE=exe] -DSOURCE=dir -DDATA=dir -DWORK=dir -DGNUPLOT=exe|"" -P plots_relocatable.cmake
if(NOT GNUPLOT)
  message(STATUS "skipped: gnuplot not found")
  return()
endif()
file(REMOVE_RECURSE ${WORK})

# A short copy of the shipped scenario (6 s, lap 2 from 3 s), with its rule files beside it.
file(READ ${SOURCE}/rules/scenarios/paper.ini scenario)
string(REGEX REPLACE "\nhorizon = [0-9]+" "\nhorizon = 6" scenario "${scenario}")
string(REGEX REPLACE "\nsteady_from = [0-9]+" "\nsteady_from = 3" scenario "${scenario}")
file(WRITE ${WORK}/scenarios/short.ini "${scenario}")
file(COPY ${SOURCE}/rules/paper DESTINATION ${WORK})

# Every file under `a` and `b`, the same names and the same bytes.
function(expect_identical a b)
  file(GLOB_RECURSE files_a RELATIVE ${a} ${a}/*)
  file(GLOB_RECURSE files_b RELATIVE ${b} ${b}/*)
  list(SORT files_a)
  list(SORT files_b)
  if(NOT files_a STREQUAL files_b)
    message(FATAL_ERROR "${a} and ${b} hold different files:\n${files_a}\n${files_b}")
  endif()
  foreach(f ${files_a})
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${a}/${f} ${b}/${f} RESULT_VARIABLE diff)
    if(diff)
      message(FATAL_ERROR "${f} differs between ${a} and ${b}")
    endif()
  endforeach()
  list(LENGTH files_a n)
  message(STATUS "${n} files byte-identical in ${a} and ${b}")
endfunction()

# Moves `from` to `to`, removes the images, runs gnuplot on every script of `to/sub` from there,
# and expects every image back. The scripts must not name the folder they were written in.
function(expect_replot from to sub)
  file(RENAME ${from} ${to})
  file(GLOB scripts ${to}/${sub}/*.gp)
  if(NOT scripts)
    message(FATAL_ERROR "no gnuplot script in ${to}/${sub}")
  endif()
  file(GLOB images ${to}/${sub}/*.png ${to}/${sub}/*.svg)
  if(NOT images)
    message(FATAL_ERROR "no image in ${to}/${sub}")
  endif()
  file(REMOVE ${images})
  get_filename_component(parent ${from} DIRECTORY)
  foreach(gp ${scripts})
    file(READ ${gp} text)
    string(FIND "${text}" "${parent}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${gp} names the folder it was written in (${parent})")
    endif()
    get_filename_component(name ${gp} NAME)
    execute_process(COMMAND ${GNUPLOT} ${name} WORKING_DIRECTORY ${to}/${sub} RESULT_VARIABLE rc ERROR_VARIABLE err)
    if(rc)
      message(FATAL_ERROR "gnuplot ${name} in the moved ${to}/${sub} failed (${rc}):\n${err}")
    endif()
  endforeach()
  foreach(image ${images})
    if(NOT EXISTS ${image})
      message(FATAL_ERROR "gnuplot did not redraw ${image} in the moved folder")
    endif()
  endforeach()
  list(LENGTH images n)
  message(STATUS "${n} images redrawn in the moved ${to}/${sub}")
endfunction()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(rc)
    message(FATAL_ERROR "${ARGN} failed (${rc}):\n${err}")
  endif()
endfunction()

# track
run(${TRACK} --scenario ${WORK}/scenarios/short.ini --out ${WORK}/track -q)
run(${TRACK} --scenario ${WORK}/scenarios/short.ini --out ${WORK}/deeper/folder/track -q)
expect_identical(${WORK}/track ${WORK}/deeper/folder/track)
file(MAKE_DIRECTORY ${WORK}/moved)
expect_replot(${WORK}/track ${WORK}/moved/track plots)

# ensemble
run(${ENSEMBLE} ${DATA}/ensemble_small.ini --out ${WORK}/ensemble -q -j 2)
run(${ENSEMBLE} ${DATA}/ensemble_small.ini --out ${WORK}/deeper/folder/ensemble -q -j 2)
expect_identical(${WORK}/ensemble ${WORK}/deeper/folder/ensemble)
# the box plots' y axes carry the metrics' units (those of track's table), lap-2 lengths in mm
function(expect_in file)
  file(READ ${file} text)
  foreach(s ${ARGN})
    string(FIND "${text}" "${s}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${file} lacks \"${s}\"")
    endif()
  endforeach()
endfunction()
expect_in(${WORK}/ensemble/ensemble.gp "set ylabel 'IAE_p [m s]'" "set ylabel 'RMS_p_lap2 [mm]'"
          "set ylabel 'RMS_phi_lap2 [mrad]'" "set ylabel 'TV_w [rad/s]'" "set ylabel 'E_fb [SI² s]'")
expect_replot(${WORK}/ensemble ${WORK}/moved/ensemble .)

# tune: its tuning.json holds the time, so the figure, its data and the tuned scenarios are
# compared; a tuned scenario names the shipped files outside the folder by absolute paths, so it
# still loads after the folder is moved.
if(TUNE)
  foreach(out tune deeper/folder/tune)
    run(${TUNE} ${DATA}/tune_small.ini --out ${WORK}/${out} --threads 2 -q)
    file(MAKE_DIRECTORY ${WORK}/figure/${out})
    file(COPY ${WORK}/${out}/boxplot ${WORK}/${out}/validation.gp ${WORK}/${out}/validation.png
              ${WORK}/${out}/tuned_samson.ini ${WORK}/${out}/tuned_kanayama.ini
         DESTINATION ${WORK}/figure/${out})
  endforeach()
  expect_identical(${WORK}/figure/tune ${WORK}/figure/deeper/folder/tune)
  # hand-set and tuned boxes told apart by their labels (and colours, tests/robot/test_plots.cpp)
  expect_in(${WORK}/tune/validation.gp "set xtics ('hand' 1, 'tuned' 2, 'hand' 3, 'tuned' 4)"
            "set label 'Samson' at first 1.5," "set ylabel 'MAX_p_lap2 [mm]'")
  expect_replot(${WORK}/tune ${WORK}/moved/tune .)
  run(${TRACK} --scenario ${WORK}/moved/tune/tuned_samson.ini --case nominal -q)
endif()
