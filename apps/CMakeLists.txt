# One small main per program: flags and I/O only, no algorithms.
find_package(CLI11 REQUIRED)  # libcli11-dev: argument parsing with --help for free
find_package(nlohmann_json 3 REQUIRED)  # nlohmann-json3-dev: JSON outputs with real numbers

# apps/common: the I/O every program shares (formatting, files, gnuplot, the command line's
# conventions, errors; with the robot part, progress, metric tables, ensemble.json, runs.csv and
# box plots). Not installed.
add_library(app_common STATIC common/common.cpp)
target_include_directories(app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(app_common PUBLIC fuzzy::fuzzy nlohmann_json::nlohmann_json CLI11::CLI11
                                 PRIVATE fuzzytrack_warnings)
if(FUZZYTRACK_BUILD_ROBOT)
  target_sources(app_common PRIVATE common/report.cpp)
  target_link_libraries(app_common PUBLIC robot::robot)
endif()

# fuzzy eval's CSV reader, shared with its fuzz harness (tests/fuzz/fuzz_csv.cpp); not installed.
add_library(fuzzy_csv_eval STATIC csv_eval.cpp)
target_include_directories(fuzzy_csv_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fuzzy_csv_eval PUBLIC fuzzy::fuzzy PRIVATE fuzzytrack_warnings)

add_executable(fuzzy_cli fuzzy_main.cpp fuzzy_codegen.cpp)
set_target_properties(fuzzy_cli PROPERTIES OUTPUT_NAME fuzzy)
target_link_libraries(fuzzy_cli PRIVATE fuzzy_csv_eval app_common fuzzy::fuzzy CLI11::CLI11
                                fuzzytrack_warnings)
target_compile_definitions(fuzzy_cli PRIVATE FUZZYTRACK_VERSION="${PROJECT_VERSION}")
if(FUZZYTRACK_INSTALL)
  install(TARGETS fuzzy_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

if(FUZZYTRACK_BUILD_ROBOT)
  add_executable(track track_main.cpp)
  target_link_libraries(track PRIVATE app_common robot::robot fuzzy::fuzzy CLI11::CLI11 fuzzytrack_warnings)
  target_compile_definitions(track PRIVATE FUZZYTRACK_VERSION="${PROJECT_VERSION}"
                             FUZZYTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(FUZZYTRACK_INSTALL)
    install(TARGETS track RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endif()

# Robustness ensembles and tuning (docs/robustness.md). `ensemble_mpi` is the same program split
# over MPI ranks (libopenmpi-dev); MPI stays in this app target, never in robot::robot.
if(FUZZYTRACK_BUILD_ROBOT)
  find_package(Threads REQUIRED)
  add_executable(ensemble ensemble_main.cpp)
  target_link_libraries(ensemble PRIVATE app_common robot::robot fuzzy::fuzzy CLI11::CLI11 Threads::Threads
                                         fuzzytrack_warnings)
  target_compile_definitions(ensemble PRIVATE FUZZYTRACK_VERSION="${PROJECT_VERSION}" FUZZYTRACK_IS_MPI=0)
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND)
    add_executable(ensemble_mpi ensemble_main.cpp)
    target_link_libraries(ensemble_mpi PRIVATE app_common robot::robot fuzzy::fuzzy CLI11::CLI11
                                               Threads::Threads MPI::MPI_CXX fuzzytrack_warnings)
    target_compile_definitions(ensemble_mpi PRIVATE FUZZYTRACK_VERSION="${PROJECT_VERSION}" FUZZYTRACK_MPI
                               FUZZYTRACK_IS_MPI=1)
  else()
    message(STATUS "MPI not found (apt-get install libopenmpi-dev openmpi-bin): ensemble_mpi is not built")
  endif()
  if(TARGET robot::tuning)
    add_executable(tune tune_main.cpp)
    target_link_libraries(tune PRIVATE app_common robot::tuning robot::robot fuzzy::fuzzy CLI11::CLI11
                                       Threads::Threads fuzzytrack_warnings)
    target_compile_definitions(tune PRIVATE FUZZYTRACK_VERSION="${PROJECT_VERSION}")
  endif()
  if(FUZZYTRACK_INSTALL)
    install(TARGETS ensemble RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    foreach(program ensemble_mpi tune)
      if(TARGET ${program})
        install(TARGETS ${program} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
      endif()
    endforeach()
  endif()
endif()
