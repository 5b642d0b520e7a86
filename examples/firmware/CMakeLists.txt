# uuvtrack firmware example: a bare-metal consumer of the header-only library.
#
#   Cortex-M4F (QEMU mps2-an386):
#     cmake -S examples/firmware -B build/fw-m4 -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake
#   host (g++, same sources, for the trace comparison):
#     cmake -S examples/firmware -B build/fw-host
#
# Targets: uuvtrack_fw (EDLISMC on scenario 1, C++ API), uuvtrack_fw_c (the C facade
# exercised from C), uuvtrack_fw_thr8 (EDLISMC of the 8-thruster BlueROV2 Heavy on its helix,
# per-thruster trigger), uuvtrack_fw_nav8 (the same with the navigation observer in the
# loop), uuvtrack_fw_c_thr8 (the thruster C facade exercised from C) and uuvtrack_fw_std6
# (EDLISMC of the standard 6-thruster BlueROV2, pitch passive, on its helix).
# scripts/firmware-ci.sh builds each for both targets, checks symbols, sizes, runs them
# under QEMU and on the host, and holds the budgets of docs/firmware.md.
cmake_minimum_required(VERSION 3.25)
project(uuvtrack_firmware LANGUAGES C CXX)

# Negative tests of scripts/firmware-ci.sh; every value but "none" must make the build or
# the symbol check fail:
#   heap         an Eigen::VectorXf on the step path (the link fails: no heap, no `end`)
#   heap-linked  the same, linked against a fake heap (`end` = end of .bss): the symbol
#                check must then find malloc/_sbrk
#   double       double arithmetic on the step path: the symbol check must find __aeabi_d*
set(UUVTRACK_FW_NEGATIVE "none" CACHE STRING "Negative test: none | heap | heap-linked | double")
set_property(CACHE UUVTRACK_FW_NEGATIVE PROPERTY STRINGS none heap heap-linked double)
if(NOT UUVTRACK_FW_NEGATIVE MATCHES "^(none|heap|heap-linked|double)$")
  message(FATAL_ERROR "UUVTRACK_FW_NEGATIVE must be none, heap, heap-linked or double")
endif()
set(UUVTRACK_FW_STACK_USAGE 1024 CACHE STRING
    "Per-function stack budget for -Wstack-usage on the M4 [bytes]")
set(UUVTRACK_FW_FP_CONTRACT "off" CACHE STRING
    "-ffp-contract= for every TU (off: no fused multiply-add, so host and M4 round alike)")

# The library exactly as any consumer sees it: the INTERFACE target uuvtrack::uuvtrack of
# the top-level project, without the simulator and the tests (host-only).
set(UUVTRACK_BUILD_SIM OFF)
set(UUVTRACK_BUILD_TESTS OFF)
set(UUVTRACK_BUILD_BENCH OFF)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../.. uuvtrack EXCLUDE_FROM_ALL)

if(CMAKE_CROSSCOMPILING)
  set(UUVTRACK_FW_TARGET m4)
else()
  set(UUVTRACK_FW_TARGET host)
endif()
message(STATUS "uuvtrack firmware example: target ${UUVTRACK_FW_TARGET}")

# ---------------------------------------------------------------- flags of every TU
add_library(fw_options INTERFACE)
target_compile_features(fw_options INTERFACE cxx_std_17 c_std_11)
target_compile_options(fw_options INTERFACE
  -O2 -g
  -ffunction-sections -fdata-sections
  -fno-math-errno                     # sqrtf -> vsqrt.f32, no errno side effects
  -ffp-contract=${UUVTRACK_FW_FP_CONTRACT}
  -Wall -Wextra -Wpedantic -Wconversion -Wdouble-promotion -Werror
  $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics -Wshadow>)
# Eigen on a Cortex-M4: no SIMD unit Eigen could use (no NEON), so vectorisation is off and,
# with it, the 16-byte static alignment of fixed-size objects (EIGEN_MAX_STATIC_ALIGN_BYTES=0
# is Eigen 3.4's spelling of the old EIGEN_DONT_ALIGN_STATICALLY). The host build uses the
# same configuration so that both evaluate the same expressions in the same order.
# EIGEN_NO_MALLOC: Eigen asserts on any heap allocation. It only bites where asserts are on
# (the host build); the M4 build has EIGEN_NO_DEBUG and relies on the link-time symbol check.
target_compile_definitions(fw_options INTERFACE
  UUVTRACK_STRIP_PARAM_DOCS
  EIGEN_DONT_VECTORIZE EIGEN_MAX_STATIC_ALIGN_BYTES=0 EIGEN_NO_MALLOC
  $<$<IN_LIST:${UUVTRACK_FW_NEGATIVE},heap;heap-linked>:UUVTRACK_FW_NEGATIVE_HEAP>
  $<$<STREQUAL:${UUVTRACK_FW_NEGATIVE},double>:UUVTRACK_FW_NEGATIVE_DOUBLE>)
# support/: rk4_step.hpp, the RK4 step of the example plants (shared with the host tests and
# benchmarks, which include this folder; the example itself needs nothing outside the library).
target_include_directories(fw_options INTERFACE src support)
target_link_libraries(fw_options INTERFACE uuvtrack::uuvtrack)

if(UUVTRACK_FW_TARGET STREQUAL "m4")
  target_compile_definitions(fw_options INTERFACE EIGEN_NO_DEBUG)
  # -fstack-usage writes a .su file of frame sizes next to every object (reported by the CI).
  target_compile_options(fw_options INTERFACE -Wstack-usage=${UUVTRACK_FW_STACK_USAGE} -fstack-usage)
  set(UUVTRACK_FW_LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/m4/mps2_an386.ld)
  add_library(fw_platform OBJECT m4/startup.c m4/platform_m4.cpp)
  target_link_options(fw_options INTERFACE
    -T${UUVTRACK_FW_LINKER_SCRIPT}
    LINKER:--print-memory-usage
    $<$<STREQUAL:${UUVTRACK_FW_NEGATIVE},heap-linked>:LINKER:--defsym=end=__bss_end>)
else()
  add_library(fw_platform OBJECT host/platform_host.cpp)
endif()
target_link_libraries(fw_platform PRIVATE fw_options)

function(uuvtrack_fw_executable name)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:fw_platform>)
  # m: sinf, cosf, ... (newlib's single-precision libm on the M4, glibc's on the host)
  target_link_libraries(${name} PRIVATE fw_options m)
  if(UUVTRACK_FW_TARGET STREQUAL "m4")
    set_target_properties(${name} PROPERTIES SUFFIX ".elf" LINK_DEPENDS ${UUVTRACK_FW_LINKER_SCRIPT})
    target_link_options(${name} PRIVATE LINKER:-Map=$<TARGET_FILE_DIR:${name}>/${name}.map)
  endif()
endfunction()

uuvtrack_fw_executable(uuvtrack_fw src/main.cpp src/run_report.cpp)
uuvtrack_fw_executable(uuvtrack_fw_c c_api/c_demo.c c_api/uuvtrack_c.cpp)
target_include_directories(uuvtrack_fw_c PRIVATE c_api)
# The 8-thruster image: the budgeted controller step (heavy_step.cpp) at -O2 like every TU
# of the other images; the one-time construction and validation, the example plant, the
# program around the step and the trace formatter at -Os (heavy_setup.cpp, main_thrusters.cpp,
# run_report.cpp): it costs that code speed it does not need and saves text
# (docs/firmware.md). heavy_step.cpp comes first on the link line so that the
# linker keeps its -O2 copies of the template code several TUs instantiate.
set_source_files_properties(src/heavy_setup.cpp src/main_thrusters.cpp src/main_nav.cpp
                            src/std6_setup.cpp src/main_std6.cpp
                            src/run_report.cpp PROPERTIES COMPILE_OPTIONS "-Os")
uuvtrack_fw_executable(uuvtrack_fw_thr8 src/heavy_step.cpp src/main_thrusters.cpp src/run_report.cpp
                       src/heavy_setup.cpp)
# The 8-thruster image with the navigation filter in the loop (the constant-gain observer of
# uuvtrack/estimation/navigation_observer.hpp, the controller fed its estimate): the same
# split, the filter step (heavy_step.cpp) at -O2.
uuvtrack_fw_executable(uuvtrack_fw_nav8 src/heavy_step.cpp src/main_nav.cpp src/run_report.cpp
                       src/heavy_setup.cpp)
# The C facade with thrusters, exercised from C: the same split (heavy_step.cpp at -O2; the
# facade's wrappers, the demo, construction and validation at -Os).
set_source_files_properties(c_api/c_demo_thr8.c c_api/uuvtrack_thr8_c.cpp
                            PROPERTIES COMPILE_OPTIONS "-Os")
uuvtrack_fw_executable(uuvtrack_fw_c_thr8 src/heavy_step.cpp c_api/c_demo_thr8.c
                       c_api/uuvtrack_thr8_c.cpp src/heavy_setup.cpp)
target_include_directories(uuvtrack_fw_c_thr8 PRIVATE c_api)
# The standard BlueROV2 (6 thrusters, pitch passive): the same split, its step
# (std6_step.cpp) at -O2 and first on the link line.
uuvtrack_fw_executable(uuvtrack_fw_std6 src/std6_step.cpp src/main_std6.cpp src/run_report.cpp
                       src/std6_setup.cpp)
