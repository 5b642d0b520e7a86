#pragma once
/// \file
/// Heap allocations counted by the replaced global operator new of the benchmark binary
/// (alloc_counter.cpp). Per thread, so threaded benchmarks count their own.
#include <cstdint>

namespace uuvtrack::bench {

/// Number of operator new / new[] calls (every form) made by this thread so far.
std::uint64_t allocationCount();

}  // namespace uuvtrack::bench
