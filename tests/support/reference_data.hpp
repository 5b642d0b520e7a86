#pragma once
// The independent reference data of the model tests, tests/data/fossen_vectors.json
// (provenance and regeneration: tests/data/README.md), and readers for its arrays.
#include <fstream>
#include <string>

#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

namespace uuvtrack_test {

inline std::string referencePath() {
  return std::string(UUVTRACK_REFERENCE_DIR) + "/fossen_vectors.json";
}

// Parsed once; null when the file is missing, "discarded" when it is not valid JSON.
inline const nlohmann::json& referenceData() {
  static const nlohmann::json data = [] {
    std::ifstream in(referencePath());
    if (!in) return nlohmann::json();
    return nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  }();
  return data;
}

template <class S, int R, int C>
Eigen::Matrix<S, R, C> matrixFrom(const nlohmann::json& j) {
  REQUIRE(j.is_array());
  REQUIRE(j.size() == static_cast<std::size_t>(R));
  Eigen::Matrix<S, R, C> m;
  for (int r = 0; r < R; ++r) {
    REQUIRE(j[r].size() == static_cast<std::size_t>(C));
    for (int c = 0; c < C; ++c) m(r, c) = static_cast<S>(j[r][c].get<double>());
  }
  return m;
}

template <class S, int N>
Eigen::Matrix<S, N, 1> vectorFrom(const nlohmann::json& j) {
  REQUIRE(j.is_array());
  REQUIRE(j.size() == static_cast<std::size_t>(N));
  Eigen::Matrix<S, N, 1> v;
  for (int i = 0; i < N; ++i) v(i) = static_cast<S>(j[i].get<double>());
  return v;
}

}  // namespace uuvtrack_test

// Every reference test starts with this: a missing or unreadable file is a failure, never a
// skip.
#define LOAD_REFERENCE(ref)                                                           \
  const nlohmann::json& ref = uuvtrack_test::referenceData();                         \
  if (ref.is_null() || ref.is_discarded())                                            \
  FAIL("reference data missing or not valid JSON: " << uuvtrack_test::referencePath() \
                                                    << " (set -DUUVTRACK_REFERENCE_DIR)")
