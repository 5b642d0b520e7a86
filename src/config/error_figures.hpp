#pragma once
/// \file
/// The four error figures of a run (position, angle, linear velocity, angular velocity) as
/// an enum, one value per figure as an array indexed by it, and the one name table: the
/// key of summary.json, of the scenario's `claims:` block and of the Monte-Carlo output,
/// the short label of the printed tables, and the unit. Host-only. (The Python scripts'
/// copy of the table: scripts/uuvtrack_results.py.)
#include <array>
#include <cstddef>

namespace uuvtrack::sim {

/// The error figures, in the order of every table and file.
enum class ErrorFigure : std::size_t { kPosition, kAngle, kLinearVelocity, kAngularVelocity };

inline constexpr std::size_t kErrorFigureCount = 4;

inline constexpr std::array<ErrorFigure, kErrorFigureCount> kAllErrorFigures = {
    ErrorFigure::kPosition, ErrorFigure::kAngle, ErrorFigure::kLinearVelocity,
    ErrorFigure::kAngularVelocity};

struct ErrorFigureName {
  const char* key;    ///< summary.json `errors`, `claims:`, Monte-Carlo `final_max` / `rms`
  const char* label;  ///< short label of the tables uuvsim prints
  const char* unit;
};

/// Indexed by ErrorFigure.
inline constexpr std::array<ErrorFigureName, kErrorFigureCount> kErrorFigureNames = {{
    {"position_m", "position", "m"},
    {"angle_rad", "angle", "rad"},
    {"linear_velocity_mps", "lin.vel", "m/s"},
    {"angular_velocity_radps", "ang.vel", "rad/s"},
}};

constexpr const ErrorFigureName& errorFigureName(ErrorFigure f) {
  return kErrorFigureNames[static_cast<std::size_t>(f)];
}

/// One T per error figure, indexed by ErrorFigure (an aggregate: `PerErrorFigure<double>
/// b{{0.05, 0.005, 0.2, 0.02}}`).
template <class T>
struct PerErrorFigure {
  std::array<T, kErrorFigureCount> values{};

  constexpr T& operator[](ErrorFigure f) { return values[static_cast<std::size_t>(f)]; }
  constexpr const T& operator[](ErrorFigure f) const { return values[static_cast<std::size_t>(f)]; }
  bool operator==(const PerErrorFigure& o) const { return values == o.values; }
  bool operator!=(const PerErrorFigure& o) const { return values != o.values; }
};

}  // namespace uuvtrack::sim
