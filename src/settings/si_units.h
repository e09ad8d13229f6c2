// Names of the SI units ascent computes in, for messages and reports that show SI values.
#pragma once

#include "settings/mission_settings.h"

namespace ascent {

// The unit of a varied stage value: "rad/s" for a tilt amplitude, "s" for a duration, ...
// Empty for a dimensionless value (thrust_ratio).
const char* si_unit(StageField field);

// The unit of a goal quantity: "rad", "m" or "m/s".
const char* si_unit(GoalKind goal);

// A goal as the burnout table prints it: altitude and range in km, speed in km/s (the report's
// printed units), angles in rad. {value in that unit, the unit}.
struct ReportValue {
  double value;
  const char* unit;
};
ReportValue in_report_units(GoalKind goal, double si_value);

// The key a mission file uses for a goal: "flight_path_angle", "altitude", "speed", "range".
const char* goal_name(GoalKind goal);

}  // namespace ascent
