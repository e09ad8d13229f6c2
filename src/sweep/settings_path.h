// The contract's paths (STAGE_ID.FIELD, STAGE_ID.tilt.FIELD, environment.FIELD, integrator.FIELD,
// launch.pitch_over.FIELD, targets.N.FIELD, vehicle.payload) resolved, once per sweep, to a place in MissionSettings that a case writes its
// value into directly: no YAML and no text per case. The kind of each value (and, for integer
// fields, its limits) comes from the loader's field table, the single source of the mission's shape.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "settings/mission_settings.h"
#include "units/quantity.h"

namespace ascent::sweep {

enum class Place {
  stage_field,           // a StageField of stages[index] (what a target may vary too)
  stage_intervals,       // stages[index].intervals
  environment,           // a number of `environment`
  integrator_tolerance,  // integrator.tolerance (dopri5)
  pitch_over,            // a number of launch.pitch_over
  target,                // a number of targets[index]
  vehicle_payload,       // vehicle.payload: the stages of motion are derived again from the vehicle
};

enum class EnvironmentField { gravitational_parameter, earth_radius, sea_level_pressure };
enum class PitchOverField { altitude, time, flight_path_angle };
enum class TargetField { goal_value, goal_tolerance, tolerance, max_iterations };

struct SettingsPath {
  std::string text;  // "burn1.tilt.amplitude"
  Place place = Place::stage_field;
  std::size_t index = 0;  // the stage or the target
  StageField stage_field = StageField::duration;
  EnvironmentField environment_field = EnvironmentField::earth_radius;
  PitchOverField pitch_over_field = PitchOverField::altitude;
  TargetField target_field = TargetField::tolerance;
  std::size_t item = 0;  // a target's goal (goal_value, goal_tolerance) or varied value (tolerance)

  units::Kind kind = units::Kind::dimensionless;  // what the value measures; SI in settings
  bool is_integer = false;                        // intervals, max_iterations
  std::int64_t minimum = 0, maximum = 0;          // the field table's limits, for integers
};

// Every number of this mission a sweep can vary, in a stable order (stages, environment,
// targets, vehicle). A target's own `vary` is left out: the target solves for it.
std::vector<SettingsPath> sweepable_paths(const MissionSettings& mission);

// The path `text` of `mission`; throws InputError (file "--vary", exit 2) naming the nearest
// path when there is none, and saying why when it names a target's own `vary`.
SettingsPath resolve_settings_path(const MissionSettings& mission, std::string_view text);

// The value at `path`, SI.
double read_value(const MissionSettings& mission, const SettingsPath& path);

// Writes `value` (SI; an integer field takes it truncated, the caller has checked it). A vehicle
// value (changes_vehicle) leaves the stages of motion stale until derive_stages(mission)
// (vehicle/derive_stages.h); a duration is then written into the vehicle's plan too.
void write_value(MissionSettings& mission, const SettingsPath& path, double value);

// True for the values whose change requires the stages of motion to be derived again: the
// payload, and in the vehicle form a stage's duration (the propellant a burn leaves).
inline bool changes_vehicle(const MissionSettings& mission, const SettingsPath& path) {
  return path.place == Place::vehicle_payload ||
         (mission.vehicle && path.place == Place::stage_field && path.stage_field == StageField::duration);
}

// Empty when a case's settings can be flown; otherwise why not, naming the value, e.g.
// "burn1: duration -3 s is not positive". The checks are those a changed value can break.
std::string settings_out_of_range(const MissionSettings& mission);

}  // namespace ascent::sweep
