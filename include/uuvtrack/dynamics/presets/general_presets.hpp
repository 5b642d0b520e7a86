#pragma once
/// \file
/// The one registry of general-model vehicle presets: the scenario reader (`general_vehicle:
/// {preset: ...}`) and the Python module (`general_params(name)`) both take their names here.
#include "uuvtrack/core/describe.hpp"
#include "uuvtrack/dynamics/presets/bluerov2_heavy.hpp"
#include "uuvtrack/dynamics/presets/paper_table1.hpp"

namespace uuvtrack {

/// The named general-model vehicles.
enum class GeneralVehiclePreset : unsigned char {
  kBluerov2Heavy = 0,  ///< bluerov2HeavyWu2018(): the BlueROV2 Heavy
  kPaperTable1 = 1,    ///< paperTable1General(): the paper's Table 1 in the general model
};
inline constexpr EnumTable<GeneralVehiclePreset, 2> kGeneralVehiclePresetNames = {{
    {GeneralVehiclePreset::kBluerov2Heavy, "bluerov2_heavy",
     paramDoc("the BlueROV2 Heavy (dynamics/presets/bluerov2_heavy.hpp)")},
    {GeneralVehiclePreset::kPaperTable1, "paper_table1",
     paramDoc("Table 1 of the paper as general-model parameters (docs/equations.md G-6)")},
}};

/// The parameters of a named general-model vehicle.
template <class Scalar>
inline GeneralVehicleParams<Scalar> generalVehiclePreset(GeneralVehiclePreset preset) {
  return preset == GeneralVehiclePreset::kPaperTable1 ? paperTable1General<Scalar>()
                                                      : bluerov2HeavyWu2018<Scalar>();
}

}  // namespace uuvtrack
