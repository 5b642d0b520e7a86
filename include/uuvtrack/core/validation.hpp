#pragma once
/// \file
/// Result of validating a parameter aggregate: no exceptions, no strings on the heap.
#include <cmath>

namespace uuvtrack {

/// Outcome of validate(params). `field` names the offending member (a string literal, e.g.
/// "location.alpha1[2]"), `message` says what is wrong with it. Both are nullptr when ok.
struct ValidationResult {
  bool ok = true;
  const char* field = nullptr;
  const char* message = nullptr;
  int index = -1;  ///< channel index for per-channel arrays, -1 otherwise

  static constexpr ValidationResult success() { return {}; }
  static constexpr ValidationResult failure(const char* f, const char* m, int i = -1) {
    return {false, f, m, i};
  }
  explicit constexpr operator bool() const { return ok; }
};

/// Check helpers used by the validate() functions.
template <class Scalar>
inline bool isFiniteScalar(Scalar x) {
  using std::isfinite;
  return isfinite(x);
}

}  // namespace uuvtrack
