# Driven by the install_consumer test (see CMakeLists.txt next to this file):
#   1. cmake --install MAIN_BUILD_DIR into WORK_DIR/prefix (a fresh, empty prefix),
#   2. configure CONSUMER_SOURCE_DIR with -DCMAKE_PREFIX_PATH=<prefix>,
#   3. build it,
#   4. run it: it computes Model::accelerations() and returns non-zero on a wrong number.
# Any failing step stops the script with FATAL_ERROR, which fails the test.
cmake_minimum_required(VERSION 3.25)

foreach(var MAIN_BUILD_DIR WORK_DIR CONSUMER_SOURCE_DIR GENERATOR)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_install_test.cmake: ${var} is not set")
  endif()
endforeach()
if("${CONFIG}" STREQUAL "")
  set(CONFIG Release)
endif()

set(prefix "${WORK_DIR}/prefix")
set(consumer_build "${WORK_DIR}/consumer-build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(run_step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test: step '${name}' failed (${rc})\n  command: ${ARGN}\n${out}")
  endif()
  message(STATUS "install test: ${name}: ok\n${out}")
endfunction()

# 1. Install.
run_step("install" "${CMAKE_COMMAND}" --install "${MAIN_BUILD_DIR}" --prefix "${prefix}"
         --config "${CONFIG}")
foreach(f include/uuvtrack/uuvtrack.hpp include/uuvtrack/dynamics/model.hpp
          share/uuvtrack/cmake/uuvtrackConfig.cmake share/uuvtrack/cmake/uuvtrackTargets.cmake)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "install test: ${prefix}/${f} was not installed")
  endif()
endforeach()

# 2. Configure the consumer against the prefix only (no package registry, no build tree).
set(configure_args -S "${CONSUMER_SOURCE_DIR}" -B "${consumer_build}" -G "${GENERATOR}"
    "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_BUILD_TYPE=${CONFIG}"
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON)
if(CXX_COMPILER)
  list(APPEND configure_args "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif()
if(MAKE_PROGRAM)
  list(APPEND configure_args "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
endif()
if(EIGEN3_DIR)
  list(APPEND configure_args "-DEigen3_DIR=${EIGEN3_DIR}")  # the Eigen the library was built with
endif()
run_step("configure consumer" "${CMAKE_COMMAND}" ${configure_args})

# The package must have come from the prefix, not from somewhere else on the machine.
file(STRINGS "${consumer_build}/CMakeCache.txt" found_dir REGEX "^uuvtrack_DIR:")
string(REGEX REPLACE "^uuvtrack_DIR:[A-Z]+=" "" found_dir "${found_dir}")
file(REAL_PATH "${found_dir}" found_real)
file(REAL_PATH "${prefix}/share/uuvtrack/cmake" expected_real)
if(NOT found_real STREQUAL expected_real)
  message(FATAL_ERROR "install test: uuvtrack found in '${found_dir}', expected '${expected_real}'")
endif()

# 3. Build.
run_step("build consumer" "${CMAKE_COMMAND}" --build "${consumer_build}" --config "${CONFIG}")

# 4. Run.
set(exe "${consumer_build}/bin/uuvtrack_consumer")
if(NOT EXISTS "${exe}")
  message(FATAL_ERROR "install test: ${exe} was not built")
endif()
run_step("run consumer" "${exe}")
