// Binding the vehicle form (the `vehicle` block, a stage of motion's `vehicle_stage` and `drop`)
// and the payload capability, with the semantic checks only they need. The derivation itself is
// vehicle/derive_stages.h; this part turns its problems into InputErrors at the value to change
// and checks every value the file wrote that the derivation also gives (Table 6's ignition
// weights, a resolved mission's stages of motion).
#pragma once

#include <optional>

#include "loader/block_reader.h"
#include "settings/mission_settings.h"

namespace ascent::loader {

// The vehicle block, still without its motion plans (bind_motion_plan adds one per stage of motion).
VehicleSettings bind_vehicle(const BlockReader& vehicle);

// One stage of motion: in the vehicle form its plan (the vehicle stage it burns, what it drops, a
// duration if given) is appended to vehicle->motion; without a vehicle, the keys the raw form
// requires must be there and the vehicle form's keys must not.
void bind_motion_plan(const BlockReader& stage, std::optional<VehicleSettings>& vehicle);

// After every stage of motion is bound: checks the vehicle's values, derives m.stages from the
// vehicle, and checks what the file also wrote (ignition masses, stage-of-motion values) against
// the derivation, unless --set changed a value of the vehicle.
void derive_vehicle_stages(MissionSettings& m, const BlockReader& root);

// The capability block, if any.
std::optional<CapabilitySettings> bind_capability(const BlockReader& root, const MissionSettings& m);

}  // namespace ascent::loader
