#include "solve/set_values.h"

#include <stdexcept>

#include "loader/field_table.h"
#include "solve/stage_parameter.h"
#include "vehicle/derive_stages.h"

namespace ascent {
namespace {

// The values the vehicle form derives the stages of motion from (the loader and the sweep let a
// target or a case vary no other value the vehicle sets).
bool feeds_derivation(const MissionValue& v) {
  return v.place != MissionValue::Place::stage_field || v.parameter.field == StageField::duration ||
         v.parameter.field == StageField::thrust_scale;  // a derived burn's length follows the flown flow
}

// Empty, or why the stages cannot be derived (a burn longer than its propellant lasts).
std::string derive_again(const VehicleSettings& vehicle, std::vector<StageSettings>& stages) {
  try {
    derive_stages(vehicle, stages);
  } catch (const std::invalid_argument& problem) {
    return problem.what();
  }
  return {};
}

}  // namespace

std::optional<MissionValue> mission_value_of(const loader::NumberPath& path, double value) {
  if (path.in_stage()) {
    std::optional<StageParameter> parameter = loader::varied_parameter_of(path.suffix());
    if (!parameter) return std::nullopt;
    parameter->stage_index = path.stage_index();
    return MissionValue::stage(*parameter, value);
  }
  if (!path.in_vehicle()) return std::nullopt;
  if (path.route.size() == 1) return MissionValue::payload(value);  // the vehicle block's own number
  return MissionValue::of_vehicle_stage(path.route.back().item, path.field->number, value);
}

std::string set_values(std::vector<StageSettings>& stages, VehicleSettings* vehicle,
                       const std::vector<MissionValue>& values, RangeChecks checks) {
  bool derive = false;
  for (const MissionValue& v : values) {
    if (v.place != MissionValue::Place::stage_field && vehicle == nullptr) {
      throw std::logic_error("set_values: a vehicle value without a vehicle");
    }
    if (v.place == MissionValue::Place::vehicle_payload) {
      vehicle->payload_kg = v.value;
    } else if (v.place == MissionValue::Place::vehicle_stage) {
      v.vehicle_member.set(&vehicle->stages.at(v.vehicle_stage), v.value);
    } else {
      set_stage_parameter(stages[v.parameter.stage_index], v.parameter, v.value);
      // The derivation takes every stage's duration from the vehicle's plan.
      if (vehicle != nullptr && v.parameter.field == StageField::duration) {
        vehicle->motion.at(v.parameter.stage_index).duration_s = v.value;
      }
    }
    derive = derive || (vehicle != nullptr && feeds_derivation(v));
  }
  if (checks == RangeChecks::trial) {
    for (const MissionValue& v : values) {
      if (v.place != MissionValue::Place::stage_field) continue;
      if (std::string problem = stage_out_of_range(stages[v.parameter.stage_index]); !problem.empty()) return problem;
    }
  }
  if (derive) {
    if (std::string problem = derive_again(*vehicle, stages); !problem.empty()) return problem;
  }
  if (checks == RangeChecks::trial) return staging_out_of_range(stages);
  return {};
}

std::string set_values(MissionSettings& mission, const std::vector<MissionValue>& values, RangeChecks checks) {
  return set_values(mission.stages, mission.vehicle ? &*mission.vehicle : nullptr, values, checks);
}

MissionSettings with_payload(MissionSettings mission, double payload_kg) {
  const std::string problem = set_values(mission, {MissionValue::payload(payload_kg)}, RangeChecks::none);
  if (!problem.empty()) throw std::invalid_argument(problem);
  return mission;
}

}  // namespace ascent
