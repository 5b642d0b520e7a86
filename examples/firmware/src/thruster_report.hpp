#pragma once
// The summary line of the thruster examples (main_thrusters.cpp, main_nav.cpp, main_std6.cpp):
// pose errors, thruster commands sent, saturation and rejected samples, one format for all,
// as scripts/firmware-ci.sh parses it.
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <type_traits>

#include "run_report.hpp"
#include "trace.h"

namespace fw {

/// "S<tag> <errors> commands=.. samples=.. per_thruster=a,b,.. thruster_saturated=..
/// dof_saturated=.. rejected=..", flushed; steps: the control steps of the run.
template <class Controller>
inline void printThrusterSummary(fw_line& line, char tag, const ErrorStats& errors,
                                 const Controller& controller, int steps, std::uint32_t saturated,
                                 std::uint32_t dof_saturated) {
  const auto& commands = controller.outputStatus().commands;
  constexpr int kN = static_cast<int>(std::tuple_size<std::decay_t<decltype(commands)>>::value);
  std::uint32_t sent = 0;
  for (std::uint32_t c : commands) sent += c;
  fw_line_str(&line, "S ");
  fw_line_char(&line, tag);
  printErrors(line, errors);
  fw_line_str(&line, " commands=");
  fw_line_u32(&line, sent);
  fw_line_str(&line, " samples=");
  fw_line_u32(&line, static_cast<std::uint32_t>(kN * steps));
  fw_line_str(&line, " per_thruster=");
  for (int i = 0; i < kN; ++i) {
    if (i > 0) fw_line_char(&line, ',');
    fw_line_u32(&line, commands[static_cast<std::size_t>(i)]);
  }
  fw_line_str(&line, " thruster_saturated=");
  fw_line_u32(&line, saturated);
  fw_line_str(&line, " dof_saturated=");
  fw_line_u32(&line, dof_saturated);
  fw_line_str(&line, " rejected=");
  fw_line_u32(&line, controller.status().rejected_samples);
  fw_line_flush(&line);
}

}  // namespace fw
