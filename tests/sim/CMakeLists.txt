# Simulator tests (label `sim`, Catch2 tag [sim]): trajectories, scenario reader, CVODE
# plant, closed-loop runs of both paper scenarios, the uuvsim command line, the bad-input
# table (tests/badinput/), numerical faults, Monte-Carlo determinism and merging.
uuvtrack_add_test(NAME test_sim
  SOURCES test_trajectory.cpp test_plant.cpp test_plant_restart.cpp test_scenario.cpp test_closed_loop.cpp test_cli.cpp
          test_badinput.cpp test_faults.cpp test_montecarlo.cpp test_describe.cpp test_erk_plant.cpp
          test_vehicle_files.cpp test_current.cpp test_waypoints.cpp test_sensors.cpp
          test_feasibility.cpp test_missions.cpp test_gate_paths.cpp
  LABELS sim
  LIBS uuvsim_core)
add_dependencies(test_sim uuvsim)
target_compile_definitions(test_sim PRIVATE UUVSIM_EXE="$<TARGET_FILE:uuvsim>")

# The 8-thruster firmware example runs scenarios/bluerov2_helix.yaml's controller: its
# configuration (examples/firmware/src/heavy_setup.cpp, library code only) and its initial
# state, disturbance and helix against the file as the scenario reader reads it. Its own
# executable, as test_control_firmware: it compiles a firmware source with the test flags.
uuvtrack_add_test(NAME test_sim_firmware
  SOURCES test_firmware_scenario.cpp ${PROJECT_SOURCE_DIR}/examples/firmware/src/heavy_setup.cpp
  LABELS sim
  LIBS uuvsim_core)
target_include_directories(test_sim_firmware PRIVATE ${PROJECT_SOURCE_DIR}/examples/firmware/src)

# scripts/tune.py spread (docs/lab/tuning.md, "The third round"): identical copies of the default
# point give identical nominal totals on both scenarios (the simulator is deterministic, so
# a spread of moved copies measures the trigger's chaos, not run-to-run noise), and every
# copy runs. Standard-library Python only; skipped without an interpreter. find_program, not
# find_package(Python3): python/CMakeLists.txt chooses the module's interpreter later and
# must not find one already chosen here.
if(Python3_EXECUTABLE)
  # given with -DPython3_EXECUTABLE=..., or on a re-configure the cache entry that
  # python/CMakeLists.txt set on the first one
  set(_uuvtrack_tune_python ${Python3_EXECUTABLE})
elseif(EXISTS /usr/bin/python3)
  set(_uuvtrack_tune_python /usr/bin/python3)
else()
  find_program(_uuvtrack_tune_python NAMES python3 NO_CACHE)
endif()
if(_uuvtrack_tune_python)
  add_test(NAME tune_spread_deterministic
    COMMAND ${CMAKE_COMMAND} -E env UUVSIM=$<TARGET_FILE:uuvsim>
            ${_uuvtrack_tune_python} ${PROJECT_SOURCE_DIR}/scripts/tune.py --solver both spread
            --copies 3 --step 0 --check)
  # tune.py runs two simulations at a time.
  set_tests_properties(tune_spread_deterministic PROPERTIES LABELS sim TIMEOUT 120 PROCESSORS 2)
  # tune.py robust on the default point without steps: the nominal runs and a small
  # Monte-Carlo, whose misses per claim the script counts from the records and checks against
  # uuvsim's success flag (it exits non-zero when the two disagree).
  add_test(NAME tune_robust_claim_misses
    COMMAND ${CMAKE_COMMAND} -E env UUVSIM=$<TARGET_FILE:uuvsim>
            ${_uuvtrack_tune_python} ${PROJECT_SOURCE_DIR}/scripts/tune.py robust
            --iterations 0 --mc-runs 20 --mc-seed 1)
  # The pass expression makes ctest ignore the exit code, so the failure messages are named.
  set_tests_properties(tune_robust_claim_misses PROPERTIES LABELS sim TIMEOUT 120 PROCESSORS 2
    PASS_REGULAR_EXPRESSION "EDLISMC misses per claim: position [0-9]+, angle [0-9]+"
    FAIL_REGULAR_EXPRESSION "disagree with uuvsim|Traceback|uuvsim not found")
else()
  message(STATUS "tests/sim: no python3 found, the tune.py tests are not registered")
endif()
