// Names of the SI units ascent computes in, for messages and reports that show SI values: the
// field table's kinds (loader/field_table.h) by their SI unit, so no list repeats them.
#pragma once

#include "settings/mission_settings.h"

namespace ascent {

// The unit of a varied stage value: "rad/s" for a tilt amplitude, "s" for a duration, ...
// Empty for a dimensionless value (thrust_ratio).
const char* si_unit(StageField field);

// The unit of a goal quantity: "rad", "m" or "m/s".
const char* si_unit(GoalKind goal);

// A value as the reports print it: lengths in km and speeds in km/s (the report's printed units,
// as the burnout table and summary.json have them), anything else in its SI unit. {value in that
// unit, the unit}; `si_unit` is one of the names above ("m", "m/s", "rad", "" ...).
struct ReportValue {
  double value;
  const char* unit;
};
ReportValue in_report_units(const char* si_unit, double si_value);
inline ReportValue in_report_units(GoalKind goal, double si_value) { return in_report_units(si_unit(goal), si_value); }

// The key a mission file uses for a goal: "flight_path_angle", "altitude", "speed", "range".
const char* goal_name(GoalKind goal);

}  // namespace ascent
