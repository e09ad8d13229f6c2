#include "settings/si_units.h"

#include <string_view>

namespace ascent {

const char* si_unit(StageField field) {
  switch (field) {
    case StageField::duration:
    case StageField::tilt_start:
    case StageField::tilt_duration: return "s";
    case StageField::initial_mass: return "kg";
    case StageField::mass_flow: return "kg/s";
    case StageField::vacuum_thrust: return "N";
    case StageField::thrust_ratio: return "";
    case StageField::diameter: return "m";
    case StageField::tilt_amplitude: return "rad/s";
  }
  return "";
}

const char* si_unit(GoalKind goal) {
  switch (goal) {
    case GoalKind::flight_path_angle: return "rad";
    case GoalKind::altitude:
    case GoalKind::range: return "m";
    case GoalKind::speed: return "m/s";
  }
  return "";
}

ReportValue in_report_units(const char* si_unit, double si_value) {
  const std::string_view unit = si_unit;
  if (unit == "m") return {si_value / 1000.0, "km"};
  if (unit == "m/s") return {si_value / 1000.0, "km/s"};
  return {si_value, si_unit};
}

const char* goal_name(GoalKind goal) {
  switch (goal) {
    case GoalKind::flight_path_angle: return "flight_path_angle";
    case GoalKind::altitude: return "altitude";
    case GoalKind::speed: return "speed";
    case GoalKind::range: return "range";
  }
  return "";
}

}  // namespace ascent
