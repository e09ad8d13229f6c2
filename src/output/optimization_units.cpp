#include "output/optimization_units.h"

#include <cmath>

#include <fmt/format.h>

#include "base/standard_gravity.h"
#include "loader/field_table.h"
#include "loader/number_paths.h"
#include "loader/si_units.h"
#include "units/quantity.h"

namespace ascent {
namespace {


// A kind's SI unit is the first the units table lists; its names are literals (NUL-terminated).
const char* si_name(units::Kind kind) {
  const auto& names = units::info(kind).units;
  return names.empty() ? "" : names.front().name.data();
}

const loader::GoalSpec* goal_by_key(std::string_view key) {
  for (const loader::GoalSpec& goal : loader::goals()) {
    if (goal.key == key) return &goal;
  }
  return nullptr;
}

}  // namespace

const char* objective_unit(std::string_view objective) {
  if (objective == "final_mass" || objective == "payload") return "kg";
  if (objective == "final_time") return "s";
  const loader::GoalSpec* goal = goal_by_key(objective);
  return goal ? si_name(goal->unit) : "";
}

const char* variable_unit(const MissionSettings& mission, std::string_view path) {
  const auto number = loader::find_number_path(mission, path);
  return number && number->field ? si_name(number->field->unit) : "";
}

const char* constraint_unit(std::string_view goal) {
  if (goal == "max_dynamic_pressure") return si_name(units::Kind::pressure);
  // Acceleration is a kind of its own (m/s^2, g); its SI name is written out so that this does
  // not depend on where the units table lists it.
  if (goal == "max_acceleration") return "m/s^2";
  const loader::GoalSpec* spec = goal_by_key(goal);
  return spec ? si_name(spec->unit) : "";
}

std::string report_text(double si_value, const char* si_unit) {
  ReportValue v = in_report_units(si_unit, si_value);
  if (std::string_view(si_unit) == "m/s^2") v = {si_value / kStandardGravity_m_s2, "g"};
  return *v.unit ? fmt::format("{} {}", v.value, v.unit) : fmt::format("{}", v.value);
}

std::string multiplier_text(double multiplier_si, const char* objective_si_unit, const char* constraint_si_unit) {
  if (!std::isfinite(multiplier_si)) return "-";
  // One report unit of the constraint in SI (1 km = 1000 m), so the cost is per the unit a
  // reader thinks in: kg per km of perigee, per kPa of max q.
  ReportValue one = in_report_units(constraint_si_unit, 1.0);
  if (std::string_view(constraint_si_unit) == "m/s^2") one = {1.0 / kStandardGravity_m_s2, "g"};
  if (std::string_view(constraint_si_unit) == "Pa") one = {1e-3, "kPa"};  // max q is read in kPa
  const double per = multiplier_si / one.value;
  const std::string unit = *one.unit ? fmt::format("{}/{}", objective_si_unit, one.unit) : objective_si_unit;
  return unit.empty() ? fmt::format("{:.6g}", per) : fmt::format("{:.6g} {}", per, unit);
}

}  // namespace ascent
