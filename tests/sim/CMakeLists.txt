# Simulator tests (label `sim`, Catch2 tag [sim]): trajectories, scenario reader, CVODE
# plant, closed-loop runs of both paper scenarios, the uuvsim command line, the bad-input
# table (tests/badinput/), numerical faults, Monte-Carlo determinism, merging, refusals and
# --resume.
uuvtrack_add_test(NAME test_sim
  SOURCES test_trajectory.cpp test_plant.cpp test_plant_restart.cpp test_scenario.cpp test_closed_loop.cpp test_cli.cpp
          test_badinput.cpp test_faults.cpp test_montecarlo.cpp test_describe.cpp test_erk_plant.cpp
          test_vehicle_files.cpp test_thruster_list.cpp test_current.cpp test_waypoints.cpp test_sensors.cpp
          test_feasibility.cpp test_missions.cpp test_gate_paths.cpp test_montecarlo_robust.cpp test_progress.cpp
          test_thruster_faults.cpp
  LABELS sim
  LIBS uuvsim_core)
add_dependencies(test_sim uuvsim)
target_compile_definitions(test_sim PRIVATE UUVSIM_EXE="$<TARGET_FILE:uuvsim>")
# What the tools read and write at the edges (docs/reliability.md, "Bounded reads" and
# "Checked writes"): test_io.cpp in test_sim, and under a per-file size limit (`ulimit -f` in
# a subshell, which a Catch2 test cannot set for a child alone) no uuvsim command exits 0
# with a cut file.
target_sources(test_sim PRIVATE test_io.cpp)
# Saturation counted where it happens (summary.json fractions per DoF and per thruster).
target_sources(test_sim PRIVATE test_saturation.cpp)
add_test(NAME sim_output_size_limit
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/output_size_limit.sh $<TARGET_FILE:uuvsim>)
set_tests_properties(sim_output_size_limit PROPERTIES LABELS sim TIMEOUT 120)

# The 8-thruster firmware example runs scenarios/bluerov2_helix.yaml's controller: its
# configuration (examples/firmware/src/heavy_setup.cpp, library code only) and its initial
# state, disturbance and helix against the file as the scenario reader reads it. Its own
# executable, as test_control_firmware: it compiles a firmware source with the test flags.
uuvtrack_add_test(NAME test_sim_firmware
  SOURCES test_firmware_scenario.cpp ${PROJECT_SOURCE_DIR}/examples/firmware/src/heavy_setup.cpp
  LABELS sim
  LIBS uuvsim_core)
target_include_directories(test_sim_firmware PRIVATE ${PROJECT_SOURCE_DIR}/examples/firmware/src)
# The standard BlueROV2: the preset against vehicles/bluerov2.yaml, and the firmware image
# uuvtrack_fw_std6's configuration (examples/firmware/src/std6_setup.cpp) against
# scenarios/bluerov2_std_helix.yaml. Its own executable, as test_sim_firmware.
uuvtrack_add_test(NAME test_sim_bluerov2_std
  SOURCES test_bluerov2_std.cpp ${PROJECT_SOURCE_DIR}/examples/firmware/src/std6_setup.cpp
  LABELS sim
  LIBS uuvsim_core)
target_include_directories(test_sim_bluerov2_std PRIVATE ${PROJECT_SOURCE_DIR}/examples/firmware/src)

# The scripts/tune.py tests (tune_spread_deterministic, tune_robust_claim_misses) run the
# simulator in-process through the Python module: python/CMakeLists.txt registers them.

# A Monte-Carlo study killed after some records and finished with --resume: the same
# document as an uninterrupted study, only the missing records computed (about 15 s).
if(Python3_EXECUTABLE)
  set(_uuvtrack_mc_python ${Python3_EXECUTABLE})
else()
  find_program(_uuvtrack_mc_python NAMES python3 NO_CACHE)
endif()
if(_uuvtrack_mc_python)
  add_test(NAME montecarlo_resume_after_kill
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo_resume_kill.sh $<TARGET_FILE:uuvsim>
            ${PROJECT_SOURCE_DIR}/scenarios/scenario1.yaml
            ${CMAKE_CURRENT_BINARY_DIR}/montecarlo_resume_kill ${_uuvtrack_mc_python})
  set_tests_properties(montecarlo_resume_after_kill PROPERTIES LABELS sim TIMEOUT 120)
endif()
# `uuvsim montecarlo ... 2>log` with stderr not a terminal: plain progress lines in the log,
# and none with --quiet (tests/sim/progress_log.sh).
add_test(NAME uuvsim_progress_log
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/progress_log.sh $<TARGET_FILE:uuvsim>
          ${PROJECT_SOURCE_DIR}/scenarios/scenario1.yaml)
set_tests_properties(uuvsim_progress_log PROPERTIES LABELS sim TIMEOUT 120)

# The scenario's `estimator:` section and the navigation chain (src/run/navigation.hpp).
uuvtrack_add_test(NAME test_sim_estimator
  SOURCES test_estimator.cpp
  LABELS sim
  LIBS uuvsim_core)

# The quasi-static disturbance rejection of the ISMC kinds (docs/equations.md C-6a).
target_sources(test_sim PRIVATE test_disturbance_rejection.cpp)
