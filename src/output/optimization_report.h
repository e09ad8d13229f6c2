// An optimisation in the outputs: summary.json's `optimization` and the text report's section.
// Both show the point the optimiser reports, the optimum or, when none was feasible, the least
// infeasible point. Numbers in summary.json are SI like a target's `value`, each object naming
// its `unit`; the text report shows lengths in km and speeds in km/s as the burnout table does.
// `seconds_per_flight` is in neither (a timing would make the files differ run to run).
#pragma once

#include <string>

#include "base/json_writer.h"
#include "settings/mission_settings.h"
#include "solve/summary.h"

namespace ascent {

// The value of summary.json's `optimization` key, as the next value of `out`.
void write_optimization_json(JsonWriter& out, const OptimizationResult& result, const MissionSettings& mission);

// The text report's section, ending in a blank line:
//   optimisation: maximize final_mass: optimal, 12 iterations, 340 flights
//     final_mass = 7480.2 kg
//     variable        value    min    max  at bound
//     burn4.duration  612.5 s  300 s  700 s  no
//     constraint                              value       violation  tolerance  met
//     semi_major_axis = 24361.14 km at burn4  24361.1 km  0 km       1 km       yes
std::string optimization_text(const OptimizationResult& result, const MissionSettings& mission);

}  // namespace ascent
