// The rows of `ascent sweep`, as the contract fixes them: `case`, one column per --vary path (SI),
// `status`, `reason`, `target1_value`, ... (an optimise mission: `objective_value`, then one
// `value_PATH` per variable, SI), then final_time_s, final_speed_km_s,
// final_flight_path_angle_rad, final_altitude_km, final_range_km, then the extras (final_mass_kg;
// a 3-D mission's row then the orbit of its final state: final_inertial_speed_km_s,
// final_perigee_altitude_km, final_apogee_altitude_km, final_inclination_deg).
// RFC 4180 quoting (a field with a comma, a quote or a line break is quoted, quotes doubled),
// numbers shortest round-trip via fmt `{}` (C locale), non-finite numbers as empty fields, LF line
// ends like every CSV ascent writes. A failed row leaves its value columns empty.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "settings/mission_settings.h"
#include "solve/summary.h"
#include "sweep/sweep_plan.h"

namespace ascent::sweep {

// What one case gave: its target values and final state, or why it failed.
struct CaseOutcome {
  bool ok = false;
  std::string reason;  // empty when ok
  // When ok, SI: each target's values in order; for an optimise mission the objective's value,
  // then each variable's (result_values()).
  std::vector<double> target_values;
  StateRecord final;  // when ok
  // A 3-D mission's rows carry the orbit columns (empty when the case failed); planar rows none.
  bool orbit_columns = false;
  // When ok and orbit_columns: the final state's inertial speed and flown orbit (the summary's
  // injection), NaN where undefined (an escape's apogee, a radial state's inclination).
  double inertial_speed_m_s = StateRecord::none;
  double perigee_altitude_m = StateRecord::none;
  double apogee_altitude_m = StateRecord::none;
  double inclination_rad = StateRecord::none;
  // A guided mission's row ends with its guidance columns (contract, "Closed-loop guidance").
  bool guided = false;
  std::optional<GuidanceSummary> guidance;  // when ok and cut off
};

// Whether `mission`'s rows have the orbit columns: the 3-D model's.
inline bool has_orbit_columns(const MissionSettings& mission) {
  return mission.flight.model == FlightModel::rotating_earth;
}

// The orbit columns' values of an ok case, from its summary (NaN where it has no injection).
void orbit_values(const Summary& summary, CaseOutcome& outcome);

// The result's value columns: one per target, or one per path of a target that varies a list
// (target1_value_1, target1_value_2, ...); for an optimise mission one for the objective and one
// per variable.
std::size_t result_value_columns(const MissionSettings& mission);

// The values of those columns from a solve's summary, into `values` (cleared first): exactly
// result_value_columns(mission) of them, NaN (an empty field) for any the summary lacks.
void result_values(const Summary& summary, const MissionSettings& mission, std::vector<double>& values);

// The header line with its newline.
std::string sweep_csv_header(const MissionSettings& mission, const SweepPlan& plan);

// Appends case `case_number`'s line, newline included, to `out`: its --vary `values`, then the
// outcome (`target_count` target columns, empty when it failed).
void append_sweep_row(std::string& out, std::uint64_t case_number, const std::vector<double>& values,
                      std::size_t target_count, const CaseOutcome& outcome);

// `field` as RFC 4180 writes it: as it is, or quoted with its quotes doubled.
void append_csv_field(std::string& out, std::string_view field);

}  // namespace ascent::sweep
