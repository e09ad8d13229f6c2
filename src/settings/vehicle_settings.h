// A vehicle described physically, as the report's Table 6 gives it: its stages (masses, specific
// impulse or mass flow, thrust, diameter) and a payload. The stages of motion that fly it name the
// vehicle stage they burn; src/vehicle/derive_stages.h turns the two into the plain StageSettings
// the flight uses (the report's SMZ = M0, SMD = T_vac / I_sp, TBD * SMD = M_p). SI throughout.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ascent {

// One stage of the vehicle (a rocket stage, not a stage of motion).
struct VehicleStageSettings {
  std::string id;
  double stage_mass_kg = 0.0;       // M_s, Table 6's "stage wt.": structure and propellant, not what it carries
  double propellant_mass_kg = 0.0;  // M_p, Table 6's "total propellant wt."
  std::optional<double> specific_impulse_s;  // vacuum I_sp; exactly one of it and mass_flow_kg_s is set
  std::optional<double> mass_flow_kg_s;      // given directly instead of I_sp
  double vacuum_thrust_n = 0.0;     // T_vac
  // The sea-level performance, at most one of three ways (none: x = 1, no loss at sea level):
  std::optional<double> thrust_ratio;       // x of Eq. (5): vacuum over sea-level thrust
  std::optional<double> isp_sea_level_s;    // x = isp / isp_sea_level, the mass flow being the same
  std::optional<double> thrust_sea_level_n; // x = vacuum_thrust / thrust_sea_level
  double diameter_m = 0.0;          // reference diameter while this is the lowest stage attached
  double jettison_mass_kg = 0.0;    // other mass dropped with this stage: an interstage, a fairing
  std::optional<double> ignition_mass_kg;  // M0 as the mission writes it: a check on the bookkeeping only
  // Flown over stated (contract, "Closed-loop guidance"), for every burn of this stage: thrust and
  // mass flow together, and the thrust at the same flow. Times a stage of motion's own scales.
  double thrust_scale = 1.0;
  double isp_scale = 1.0;
};

// What one stage of motion does with the vehicle.
struct MotionStagePlan {
  std::optional<std::size_t> burns;     // index into VehicleSettings::stages; none: a coast
  std::optional<double> duration_s;     // a coast's length, or a burn of part of the propellant left;
                                        // none for a burn: it burns all the propellant left
  std::optional<std::size_t> drops;     // at the start of this stage of motion, this vehicle stage
                                        // and every one below it still attached are dropped
};

struct VehicleSettings {
  double payload_kg = 0.0;                   // what the last stage of motion carries when every stage is gone
  std::vector<VehicleStageSettings> stages;  // bottom (first to burn) to top
  std::vector<MotionStagePlan> motion;       // one per stage of motion, in MissionSettings::stages order
};

// The payload capability (issue #4): the largest payload for which the mission's targets still
// converge and the flight still meets a condition, found by bisection around the whole targeting.
enum class CapabilityCondition {
  perigee_altitude,  // the perigee altitude of the orbit through the final state, at least `minimum` (m)
  inertial_speed,    // the inertial speed at the final state, at least `minimum` (m/s)
};

struct CapabilitySettings {
  double lower_payload_kg = 0.0;  // a payload that reaches the goal
  double upper_payload_kg = 0.0;  // one that does not
  CapabilityCondition condition = CapabilityCondition::perigee_altitude;
  double minimum = 0.0;           // SI, of the condition's kind
  double tolerance_kg = 0.0;      // bisect until the bracket is at most this wide
};

}  // namespace ascent
