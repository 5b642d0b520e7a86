# A project outside the uuvtrack tree that uses only the installed package, as firmware would.
cmake_minimum_required(VERSION 3.25)
project(uuvtrack_consumer LANGUAGES CXX)

find_package(uuvtrack REQUIRED)
message(STATUS "uuvtrack ${uuvtrack_VERSION} from ${uuvtrack_DIR}")

add_executable(uuvtrack_consumer main.cpp)
target_link_libraries(uuvtrack_consumer PRIVATE uuvtrack::uuvtrack)
# The firmware rules: the installed headers must compile without exceptions or RTTI and with
# the project's warnings as errors.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(uuvtrack_consumer PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wdouble-promotion -Werror
    -fno-exceptions -fno-rtti)
endif()
# One fixed place for the executable, also with multi-config generators ($<0:> stops the
# per-configuration subdirectory).
set_target_properties(uuvtrack_consumer PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin$<0:>")
