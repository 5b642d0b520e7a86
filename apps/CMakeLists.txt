# The simulator command line: build/<preset>/apps/uuvsim.
find_package(CLI11 REQUIRED)
add_executable(uuvsim uuvsim.cpp)
target_link_libraries(uuvsim PRIVATE uuvsim_core CLI11::CLI11 uuvtrack_warnings)
