# CMake toolchain file: bare-metal Cortex-M4F (ARMv7E-M, single-precision FPv4, hard-float
# ABI) with Debian 12's gcc-arm-none-eabi 12.2, libnewlib-arm-none-eabi and
# libstdc++-arm-none-eabi-dev (scripts/install-deps.sh --firmware).
#
#   cmake -S examples/firmware -B build/fw-m4 -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake
#
# Only the target and the compiler are described here; the project's own flags (warnings,
# -fno-exceptions, Eigen configuration, linker script) are set on the targets in
# examples/firmware/CMakeLists.txt. The final link goes through the C driver
# (arm-none-eabi-gcc) so that no libstdc++ is linked: the firmware must not need it.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(UUVTRACK_FW_TRIPLE arm-none-eabi)
find_program(CMAKE_C_COMPILER ${UUVTRACK_FW_TRIPLE}-gcc REQUIRED)
find_program(CMAKE_CXX_COMPILER ${UUVTRACK_FW_TRIPLE}-g++ REQUIRED)
find_program(CMAKE_ASM_COMPILER ${UUVTRACK_FW_TRIPLE}-gcc REQUIRED)
find_program(CMAKE_OBJCOPY ${UUVTRACK_FW_TRIPLE}-objcopy REQUIRED)
find_program(CMAKE_SIZE ${UUVTRACK_FW_TRIPLE}-size REQUIRED)
find_program(CMAKE_NM ${UUVTRACK_FW_TRIPLE}-nm REQUIRED)

# try_compile() cannot link a bare-metal executable without a linker script.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# The CPU. Every translation unit and the link use the same multilib
# (thumb/v7e-m+fp/hard in Debian's newlib).
set(UUVTRACK_FW_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
set(CMAKE_C_FLAGS_INIT "${UUVTRACK_FW_CPU_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${UUVTRACK_FW_CPU_FLAGS}")
set(CMAKE_ASM_FLAGS_INIT "${UUVTRACK_FW_CPU_FLAGS}")
# newlib-nano + rdimon (ARM semihosting) from Debian's newlib; our own startup code
# replaces crt0 (-nostartfiles). -Wl,--gc-sections drops everything the program does not reach.
set(CMAKE_EXE_LINKER_FLAGS_INIT
    "${UUVTRACK_FW_CPU_FLAGS} -nostartfiles --specs=nano.specs --specs=rdimon.specs -Wl,--gc-sections")

# Link C++ executables with the C driver: no implicit -lstdc++ (and no -lsupc++).
set(CMAKE_CXX_LINK_EXECUTABLE
    "<CMAKE_C_COMPILER> <FLAGS> <CMAKE_CXX_LINK_FLAGS> <LINK_FLAGS> <OBJECTS> -o <TARGET> <LINK_LIBRARIES>")

# Libraries and headers for the target come from the cross toolchain only; packages may be
# found on the host too, because the only one used (Eigen 3.4) is header-only and
# architecture-independent.
set(CMAKE_FIND_ROOT_PATH /usr/lib/${UUVTRACK_FW_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
