// Writing the values a solve or a sweep varies into a mission, in the one way that keeps the
// vehicle form's stages of motion current. In the vehicle form the stages' masses, flows and
// thrusts are derived from the vehicle (vehicle/derive_stages.h), and two of the values that vary
// feed that derivation: a burn's duration (the propellant it leaves to the stages after it) and
// the payload. set_values() derives the stages again whenever it wrote one of those, so a target's
// trial, a sweep case and the payload capability never fly stale stages, and none of them has to
// remember to derive.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "loader/number_paths.h"
#include "loader/settings_access.h"
#include "settings/mission_settings.h"

namespace ascent {

// A value to write: a field of a stage of motion (what a target varies), the vehicle's payload,
// or a number of one of the vehicle's stages (its isp, a mass: the field table's member).
struct MissionValue {
  enum class Place { stage_field, vehicle_payload, vehicle_stage };
  Place place = Place::stage_field;
  StageParameter parameter;         // with stage_field
  double value = 0.0;               // SI
  std::size_t vehicle_stage = 0;    // with vehicle_stage: which one, and its member
  loader::NumberAccess vehicle_member;

  static MissionValue stage(StageParameter parameter, double value) { return {Place::stage_field, parameter, value, 0, {}}; }
  static MissionValue payload(double payload_kg) { return {Place::vehicle_payload, {}, payload_kg, 0, {}}; }
  static MissionValue of_vehicle_stage(std::size_t stage, loader::NumberAccess member, double value) {
    return {Place::vehicle_stage, {}, value, stage, member};
  }
};

// The value at `path` as set_values() writes it, when it is a stage of motion's value a target may
// vary or one of the vehicle's (those the vehicle form derives its stages from, or that the
// derivation rewrites); none for the rest, which the path writes itself.
std::optional<MissionValue> mission_value_of(const loader::NumberPath& path, double value);

// Which ranges set_values() checks besides the derivation. Their order is part of the messages: a
// value that breaks both its stage's range and the vehicle's propellant (a burn longer than the
// whole vehicle lasts) is reported by the check that runs first, and each caller has always had
// its own order.
enum class RangeChecks {
  none,   // the derivation only: the caller then checks every setting at once (a sweep case)
  trial,  // each stage written, as written, before the derivation, and the staging masses after it
          // (a target's trial: a value is judged as the solver set it)
};

// Writes `values` into `stages` in order (in the vehicle form, `vehicle` not null, a duration
// into the vehicle's plan too), then, when one of them is a value the vehicle derives the stages
// from, derives `stages` again from `vehicle`. Empty, or why the values cannot fly: the
// derivation's problem ("burn1.duration: burning ...; expected ..."), or with RangeChecks::trial
// a stage's or the staging's (solve/stage_parameter.h), worded as those say it. When the
// derivation fails, `stages` hold the values written and are otherwise as before. A value the
// vehicle itself sets (derived_from_vehicle: a mass, a flow) would be overwritten by the
// derivation; the loader and the sweep reject such paths in the vehicle form.
std::string set_values(std::vector<StageSettings>& stages, VehicleSettings* vehicle,
                       const std::vector<MissionValue>& values, RangeChecks checks);

// The same on the mission's own stages and vehicle.
std::string set_values(MissionSettings& mission, const std::vector<MissionValue>& values, RangeChecks checks);

// `mission` (vehicle form) at another payload, its stages derived again: the capability search's
// trial and the flight it reports. Throws std::invalid_argument with the derivation's problem when
// the stages cannot be derived (the payload alone never makes a loaded vehicle underivable).
MissionSettings with_payload(MissionSettings mission, double payload_kg);

}  // namespace ascent
