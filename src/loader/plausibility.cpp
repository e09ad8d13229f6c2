#include "loader/plausibility.h"

#include <fmt/format.h>

#include "base/standard_gravity.h"

namespace ascent::loader {
namespace {

// The key a stage of motion's burn values come from: the vehicle stage it burns in the vehicle
// form ("vehicle.first"), else the stage of motion itself ("burn1").
std::string source_of(const MissionSettings& mission, std::size_t i) {
  if (mission.vehicle && i < mission.vehicle->motion.size() && mission.vehicle->motion[i].burns) {
    return "vehicle." + mission.vehicle->stages[*mission.vehicle->motion[i].burns].id;
  }
  return mission.stages[i].id;
}

}  // namespace

std::vector<std::string> implausible_values(const MissionSettings& mission) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < mission.stages.size(); ++i) {
    const StageSettings& s = mission.stages[i];
    if (!(s.vacuum_thrust_n > 0.0 && s.mass_flow_kg_s > 0.0)) continue;  // a coast
    const std::string from = source_of(mission, i);
    const bool derived = mission.vehicle && i < mission.vehicle->motion.size() && !mission.vehicle->motion[i].duration_s;
    if (s.duration_s > kMaxPlausibleBurn_s) {
      out.push_back(fmt::format(
          "{}.duration: a burn of {:.6g} s{} at a mass flow of {:.6g} kg/s, far longer than any launch stage burns "
          "(an hour at most); is a unit missing from {}.vacuum_thrust, mass_flow or specific_impulse (a bare number "
          "is SI: 60 is 60 N)?",
          s.id, s.duration_s, derived ? " (derived: the propellant left over the mass flow)" : "", s.mass_flow_kg_s,
          from));
    }
    const double thrust_to_weight = s.vacuum_thrust_n / (s.initial_mass_kg * kStandardGravity_m_s2);
    if (thrust_to_weight < kMinPlausibleThrustToWeight || thrust_to_weight > kMaxPlausibleThrustToWeight) {
      out.push_back(fmt::format(
          "{}.vacuum_thrust: a thrust-to-weight ratio at ignition of {:.3g} ({:.6g} N on {:.6g} kg), where launch "
          "stages ignite between {} and {}; is a unit missing from {}.vacuum_thrust or a mass (a bare number is SI: "
          "60 is 60 N, 1000 is 1000 kg)?",
          from, thrust_to_weight, s.vacuum_thrust_n, s.initial_mass_kg, kMinPlausibleThrustToWeight,
          kMaxPlausibleThrustToWeight, from));
    }
  }
  return out;
}

}  // namespace ascent::loader
