// The names and SI units of an optimisation's numbers, for every output that shows them
// (summary.json, the text report, the live progress line). Values stay SI, as a target's do; the
// unit is the one its path or goal has in the field table, named as loader/si_units.h names a
// target's: "s" for burn4.duration, "rad" for burn1.attitude.pitch.2, "m" for semi_major_axis.
#pragma once

#include <string>
#include <string_view>

#include "settings/mission_settings.h"
#include "solve/optimization_flight.h"  // objective_name, constraint_goal_name

namespace ascent {

// The SI unit of an objective by its name (OptimizationResult::objective): "kg" for final_mass and
// payload, "s" for final_time, the goal's for a goal key; "" when dimensionless or unknown.
const char* objective_unit(std::string_view objective);

// The SI unit of the number at `path` in `mission` (loader/number_paths.h); "" when
// dimensionless or when the mission has no number there.
const char* variable_unit(const MissionSettings& mission, std::string_view path);

// The SI unit of a constraint by its goal key (OptimizationConstraint::goal): the goal's, or Pa
// for max_dynamic_pressure and m/s^2 for max_acceleration (the limits are SI like the rest).
const char* constraint_unit(std::string_view goal);

// An SI value as the text outputs show it, unit included: km and km/s as the burnout table
// (loader/si_units.h), an acceleration in g as `events` has it, anything else in its SI unit;
// shortest round-trip. "6700.25 km", "4 g", "130 s", "0.5" for a dimensionless value.
std::string report_text(double si_value, const char* si_unit);

// A multiplier (objective SI per constraint SI) per the constraint's report unit: "-42.1 kg/km",
// "-0.0123 kg/kPa"; "-" when none was computed.
std::string multiplier_text(double multiplier_si, const char* objective_si_unit, const char* constraint_si_unit);

}  // namespace ascent
