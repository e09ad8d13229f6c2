// Mass at staging: a stage of motion begins with at most the mass the one before it ended with
// (a drop takes mass away; nothing adds any). The loader checks it on the mission as written, the
// solver and the sweep on every trial or case value, since a varied duration, mass flow or mass
// moves a stage's end mass.
#pragma once

#include <cstddef>
#include <vector>

#include "settings/mission_settings.h"

namespace ascent {

// The rounding the comparison forgives, relative to the end mass: Problem 1's masses meet exactly
// in lb and differ by 7e-12 relative once converted to kg.
constexpr double kStagingMassSlack = 1e-9;

// The mass flown: at the flown flow (thrust_scale; x 1 is exact, so unscaled stages are unchanged).
inline double stage_end_mass_kg(const StageSettings& stage) {
  return stage.initial_mass_kg - stage.mass_flow_kg_s * (stage.thrust_scale * stage.vehicle_thrust_scale) * stage.duration_s;
}

// How much more stage i (> 0) begins with than stage i - 1 ends with, when that is more than the
// slack; 0 otherwise.
inline double staging_mass_growth_kg(const std::vector<StageSettings>& stages, std::size_t i) {
  const double end_kg = stage_end_mass_kg(stages[i - 1]);
  const double growth_kg = stages[i].initial_mass_kg - end_kg;
  return growth_kg > kStagingMassSlack * end_kg ? growth_kg : 0.0;
}

}  // namespace ascent
