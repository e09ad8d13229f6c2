#include "loader/si_units.h"

#include <string_view>

#include "loader/field_table.h"

namespace ascent {

namespace {

// A kind's SI unit name; the table's names are literals, so .data() ends with a NUL.
const char* si_name(units::Kind kind) {
  const auto& units = units::info(kind).units;
  return units.empty() ? "" : units.front().name.data();
}

}  // namespace

const char* si_unit(StageField field) { return si_name(loader::varied_kind(field)); }

const char* si_unit(GoalKind goal) { return si_name(loader::goal_spec(goal).unit); }

ReportValue in_report_units(const char* si_unit, double si_value) {
  const std::string_view unit = si_unit;
  if (unit == "m") return {si_value / 1000.0, "km"};
  if (unit == "m/s") return {si_value / 1000.0, "km/s"};
  return {si_value, si_unit};
}

const char* goal_name(GoalKind goal) { return loader::goal_spec(goal).key.data(); }

}  // namespace ascent
