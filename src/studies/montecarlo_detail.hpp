#pragma once
/// \file
/// Internal to src/studies/: what the Monte-Carlo files share (the output's kind and
/// version, number and shard text). Not a public header: the API is montecarlo.hpp.
#include <string>

#include "studies/montecarlo.hpp"

namespace uuvtrack::sim::montecarlo_detail {

/// The "kind" and "version" of a study's output file (and of its journal's header).
inline constexpr const char* kKind = "uuvsim-montecarlo";
inline constexpr int kVersion = 1;

/// Number text for messages and docs: %g with a plain exponent ("1e8", "0.0005").
std::string numberText(double v);

/// "I/N".
std::string shardText(const Shard& shard);

}  // namespace uuvtrack::sim::montecarlo_detail
