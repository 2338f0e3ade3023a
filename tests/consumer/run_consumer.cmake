# The installed package seen from outside (tests/CMakeLists.txt runs one MODE per test):
#   install            cmake --install of the build tree into WORK_DIR/prefix (the fixture)
#   find_package       tests/consumer configured, built and run against it with Eigen hidden
#                      (CMAKE_DISABLE_FIND_PACKAGE_Eigen3): the engine alone must not need it
#   find_package_robot the same with COMPONENTS fuzzy robot (Eigen required and found)
#   pkg_config         consumer.cpp compiled with `pkg-config --cflags --libs fuzzytrack` only
#   programs           every program of apps/ that was built is installed, and runs --version
#   python             the installed Python package (PYTHON_DIR under the prefix) imported by
#                      PYTHON with only PYTHONPATH=<prefix>/PYTHON_DIR (-I-like: no user site, no
#                      other PYTHON* variable, run from an empty folder, so the build tree is not
#                      on sys.path), evaluating the installed rules/paper/kp.ini at (0, 0): 2/3;
#                      and _core may not name the build tree (RPATH/RUNPATH) nor need fuzzytrack's
#                      own shared libraries
# Fails on any step.
set(prefix ${WORK_DIR}/prefix)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc)
    list(JOIN ARGN " " cmd)
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

if(MODE STREQUAL "install")
  file(REMOVE_RECURSE ${WORK_DIR})
  run(${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${prefix})
elseif(MODE STREQUAL "find_package" OR MODE STREQUAL "find_package_robot")
  set(build ${WORK_DIR}/build-${MODE})
  file(REMOVE_RECURSE ${build})
  if(MODE STREQUAL "find_package")
    set(extra -DCMAKE_DISABLE_FIND_PACKAGE_Eigen3=ON)
  else()
    set(extra -DWITH_ROBOT=ON)
  endif()
  run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${build} -DCMAKE_PREFIX_PATH=${prefix} ${extra})
  run(${CMAKE_COMMAND} --build ${build})
  run(${build}/consumer)
  message(STATUS "${last_output}")
  if(MODE STREQUAL "find_package_robot")
    run(${build}/robot_consumer)
    message(STATUS "${last_output}")
  endif()
elseif(MODE STREQUAL "pkg_config")
  find_program(PKG_CONFIG pkg-config)
  if(NOT PKG_CONFIG)
    message(STATUS "skipped: pkg-config not found (apt-get install pkgconf)")
    return()
  endif()
  set(ENV{PKG_CONFIG_PATH} ${prefix}/lib/pkgconfig)
  file(GLOB pc_dirs ${prefix}/lib*/pkgconfig ${prefix}/lib/*/pkgconfig)
  list(JOIN pc_dirs ":" pc_path)
  set(ENV{PKG_CONFIG_PATH} "${pc_path}")
  run(${PKG_CONFIG} --cflags --libs fuzzytrack)
  string(STRIP "${last_output}" flags)
  separate_arguments(flags UNIX_COMMAND "${flags}")
  run(${PKG_CONFIG} --variable=rulesdir fuzzytrack)
  string(STRIP "${last_output}" rules)
  file(MAKE_DIRECTORY ${WORK_DIR}/pkg)
  run(${CXX} ${SOURCE_DIR}/tests/consumer/consumer.cpp -o ${WORK_DIR}/pkg/consumer
      "-DFUZZYTRACK_RULES_DIR=\"${rules}\"" ${flags})
  run(${WORK_DIR}/pkg/consumer)
  message(STATUS "${last_output}")
elseif(MODE STREQUAL "programs")
  foreach(program IN LISTS PROGRAMS)
    if(NOT EXISTS ${prefix}/bin/${program})
      message(FATAL_ERROR "not installed: bin/${program}")
    endif()
    run(${prefix}/bin/${program} --version)
  endforeach()
elseif(MODE STREQUAL "python")
  set(site ${prefix}/${PYTHON_DIR})
  file(GLOB core ${site}/fuzzytrack/_core*.so)
  if(NOT core)
    message(FATAL_ERROR "not installed: ${PYTHON_DIR}/fuzzytrack/_core*.so")
  endif()
  find_program(READELF readelf)
  if(READELF)
    run(${READELF} -d ${core})
    if(last_output MATCHES "R(UN)?PATH[^\n]*${BINARY_DIR}")
      message(FATAL_ERROR "${core} has the build tree in its RPATH/RUNPATH:\n${last_output}")
    endif()
    if(last_output MATCHES "NEEDED[^\n]*\\[lib(fuzzy|robot)[.]so")
      message(FATAL_ERROR "${core} needs fuzzytrack's shared libraries:\n${last_output}")
    endif()
  endif()
  set(probe ${WORK_DIR}/python-probe)
  file(REMOVE_RECURSE ${probe})
  file(MAKE_DIRECTORY ${probe})
  # -s: no user site; -E is not used because it would drop PYTHONPATH too; env -i keeps only PATH.
  set(code "import sys, fuzzytrack as f, numpy as np
assert f.__file__.startswith(sys.argv[1]), f.__file__
e = f.load(sys.argv[2])
y = e.evaluate(np.zeros((1, 2)))
assert y.shape == (1, 1) and abs(y[0, 0] - 2 / 3) <= 2.0**-52, y
print('installed fuzzytrack', f.__file__, 'kp(0, 0) =', repr(y[0, 0]))")
  execute_process(COMMAND env -i PATH=/usr/bin:/bin PYTHONPATH=${site} ${PYTHON} -s -c "${code}"
                          ${site}/fuzzytrack/ ${prefix}/share/fuzzytrack/rules/paper/kp.ini
                  WORKING_DIRECTORY ${probe} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc)
    message(FATAL_ERROR "the installed module failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
else()
  message(FATAL_ERROR "unknown MODE '${MODE}'")
endif()
