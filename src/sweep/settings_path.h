// The numbers a sweep varies (`--vary PATH=SPEC`), resolved once per sweep to a place in
// MissionSettings that a case writes its value into directly: no YAML and no text per case. Every
// number the field table binds is found by loader/number_paths.h, the resolver a target's `vary:`
// shares (STAGE_ID.FIELD, STAGE_ID.tilt.FIELD, environment.FIELD, integrator.FIELD,
// launch.pitch_over.FIELD, launch_site.FIELD, vehicle.payload, vehicle.STAGE_ID.FIELD); a
// target's own numbers (targets.N.FIELD) are resolved here, as their binding is by hand.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "loader/number_paths.h"
#include "loader/range_check.h"
#include "settings/mission_settings.h"
#include "solve/set_values.h"
#include "units/quantity.h"

namespace ascent::sweep {

enum class Place {
  number,  // a number the field table binds (`number`)
  target,  // a number of targets[index]
};

enum class TargetField { goal_value, goal_tolerance, tolerance, max_iterations };

struct SettingsPath {
  std::string text;  // "burn1.tilt.amplitude"
  Place place = Place::number;
  loader::NumberPath number;  // Place::number
  std::size_t index = 0;      // Place::target: the target
  TargetField target_field = TargetField::tolerance;
  std::size_t item = 0;  // a target's goal (goal_value, goal_tolerance) or varied value (tolerance)

  units::Kind kind = units::Kind::dimensionless;  // what the value measures; SI in settings
  bool is_integer = false;                        // intervals, max_iterations
  std::int64_t minimum = 0, maximum = 0;          // the field table's limits, for integers
};

// Every number of this mission a sweep can vary, in a stable order (stages, the other blocks in
// the table's order, targets). A target's own `vary` is left out: the target solves for it; so
// is every path optimize varies.
std::vector<SettingsPath> sweepable_paths(const MissionSettings& mission);

// The rows a sweep adds to the number paths (loader/path_patterns.h), as a Markdown table's rows
// in its columns (path, a value of, what it is): a target's goal values and tolerances, which
// add_target_paths() names per target.
std::string target_path_patterns_markdown();

// The path `text` of `mission`; throws InputError (file "--vary", exit 2) naming the nearest
// path when there is none, and saying why when it names a target's own `vary` or an optimize
// variable.
SettingsPath resolve_settings_path(const MissionSettings& mission, std::string_view text);

// The value at `path`, SI.
double read_value(const MissionSettings& mission, const SettingsPath& path);

// The value at `path` as set_values() (solve/set_values.h) writes it, when it is a stage of
// motion's value or the vehicle's: those the vehicle form derives its stages from, or that the
// derivation rewrites. None for the rest, which write_value() writes.
std::optional<MissionValue> mission_value(const SettingsPath& path, double value);

// Writes `value` (SI; an integer field takes it truncated, the caller has checked it). For a
// value mission_value() takes, use set_values() instead, which keeps the stages derived.
void write_value(MissionSettings& mission, const SettingsPath& path, double value);

using loader::settings_out_of_range;

}  // namespace ascent::sweep
