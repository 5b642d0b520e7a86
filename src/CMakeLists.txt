# Host-only simulator core: scenario reader, plants, the run loop, outputs, studies.
# SUNDIALS' package config looks for OpenMP_C, which needs the C language.
enable_language(C)
# SUNDIALS >= 6.0 and < 8 (Debian 12: 6.4.1); src/plant/sundials_compat.hpp adapts the calls 7.0
# changed. The package version files of 6.x and 7.0 accept only their own major version
# (7.1 and later any older request), hence two requests.
find_package(SUNDIALS 6 QUIET CONFIG)
if(NOT SUNDIALS_FOUND)
  find_package(SUNDIALS 7 REQUIRED CONFIG)
endif()
if(SUNDIALS_VERSION VERSION_LESS 6 OR NOT SUNDIALS_VERSION VERSION_LESS 8)
  message(FATAL_ERROR "uuvtrack needs SUNDIALS >= 6.0 and < 8, found ${SUNDIALS_VERSION}")
endif()
message(STATUS "SUNDIALS ${SUNDIALS_VERSION} (accepted: >= 6.0 and < 8)")
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# One folder per job (includes name the folder: "config/scenario.hpp"):
#   config/   the scenario reader (top level, YAML layer, section visitor, checks across
#             fields), its dump and parameter table, the claims' figures
#   plant/    the vehicle between samples: right-hand side, CVODE and ERK plants, current
#   run/      one closed-loop run: the loop and its figures, the controller of a run,
#             sensors, the feasibility check
#   output/   what a run writes: summary.json and the CSV column table, atomically; the
#             progress lines of long jobs
#   studies/  Monte-Carlo: configuration, draws, the run loop, the journal, the summary
add_library(uuvsim_core STATIC
  config/scenario.cpp
  config/scenario_yaml.cpp
  config/scenario_checks.cpp
  config/scenario_dump.cpp
  config/input_file.cpp
  plant/plant.cpp
  plant/erk_plant.cpp
  run/run.cpp
  run/sim_controller.cpp
  run/sensors.cpp
  run/navigation.cpp
  run/feasibility.cpp
  output/run_files.cpp
  output/progress.cpp
  studies/montecarlo_config.cpp
  studies/montecarlo_draws.cpp
  studies/montecarlo_run.cpp
  studies/montecarlo_journal.cpp
  studies/montecarlo_summary.cpp)
target_include_directories(uuvsim_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uuvsim_core
  PUBLIC uuvtrack::uuvtrack nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::nvecserial SUNDIALS::sunlinsoldense
          SUNDIALS::sunmatrixdense SUNDIALS::sunnonlinsolfixedpoint yaml-cpp uuvtrack_warnings)
