// The vehicle form of a mission turned into the stages of motion the flight uses. The report
// derives its program inputs from Table 6 by SMZ = M0, SMD = T_vac / I_sp, TH = T_vac, VSLR = x and
// TBD * SMD = M_p (Appendix D's example); here the same relations are applied exactly (the report
// rounded SMD to 2200 and 700 lb/s), in SI: mdot = T_vac / (g0 I_sp), g0 = 9.80665 m/s^2, which is
// SMD = T_vac / I_sp when T_vac is in lbf and mdot in lb/s (1 lbf = g0 * 1 lb exactly).
//
// Mass bookkeeping: the vehicle is the payload, every vehicle stage still attached (its stage
// mass less the propellant burnt) and their jettison masses. A spent stage stays attached until
// the next burn's ignition drops every stage below the one that burns (the report keeps the first
// stage through the first coast: 136000 lb), or until a stage of motion drops it explicitly.
// Pure functions, no I/O; the loader calls them when binding, a sweep or the capability search
// writes a changed value through set_values() (solve/set_values.h), which derives the stages again.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "base/standard_gravity.h"
#include "settings/mission_settings.h"

namespace ascent {

// A vehicle stage's propellant flow: as given, or T_vac / (g0 I_sp).
double vehicle_mass_flow_kg_s(const VehicleStageSettings& stage);

// Its vacuum I_sp: as given, or T_vac / (g0 mass flow).
double vehicle_vacuum_isp_s(const VehicleStageSettings& stage);

// x of Eq. (5), vacuum over sea-level thrust: thrust_ratio as given, or from isp_sea_level or
// thrust_sea_level (the contract's "Vehicle keys in the analyst's words"); 1 with none of them.
double vehicle_thrust_ratio(const VehicleStageSettings& stage);

// Table 6's M0 of vehicle stage k: its stage mass and jettison mass, and everything above it,
// the payload on top.
double vehicle_ignition_mass_kg(const VehicleSettings& vehicle, std::size_t k);

// Why the stages of motion cannot be derived: at the stage of motion `motion_index` (key
// `key` of it), or, when `vehicle_index` is set, at that vehicle stage.
struct VehicleProblem {
  std::size_t motion_index = 0;
  std::optional<std::size_t> vehicle_index;
  std::string key;
  std::string found;
  std::string expected;
};

struct DerivedVehicle {
  std::vector<StageSettings> stages;               // the stages of motion, derived fields filled in
  std::vector<std::vector<std::size_t>> dropped;   // per stage of motion: vehicle stages dropped at its start
  std::optional<VehicleProblem> problem;           // set: `stages` is incomplete and must not be flown
};

// `motion_stages` gives each stage of motion's id, intervals and tilt (kept as they are); the
// rest (duration, initial mass, mass flow, thrust, thrust ratio, diameter) comes from the vehicle
// and its plan. A coast's thrust ratio is that of the stage last burnt; a stage of motion's
// diameter is that of the lowest stage attached (the top stage's once all are gone).
DerivedVehicle derive_vehicle(const VehicleSettings& vehicle, const std::vector<StageSettings>& motion_stages);

// In the vehicle form, the stage values the vehicle sets (initial mass, mass flow, thrust, thrust
// ratio, diameter): a target or a sweep must vary the vehicle instead. A stage's duration and
// tilt stay the mission's, and a changed duration is derived again (set_values() writes it into
// the vehicle's plan).
bool derived_from_vehicle(StageField field);

// `stages` re-derived from `vehicle`. Throws std::invalid_argument with the problem
// ("burn1.duration: ...; expected ...") when they cannot be (the loader rejects such missions, so
// only a change made after loading can cause it); `stages` is then unchanged.
void derive_stages(const VehicleSettings& vehicle, std::vector<StageSettings>& stages);

}  // namespace ascent
