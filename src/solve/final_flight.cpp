#include "solve/final_flight.h"

#include <cmath>
#include <type_traits>

#include "analysis/angle_of_attack_watch.h"
#include "analysis/impact_point.h"
#include "solve/launch_site_injections.h"
#include "flight/flight_plan.h"
#include "flight/fly.h"
#include "physics/forces.h"
#include "physics/loss_budget.h"
#include "physics/state.h"
#include "physics/wind.h"
#include "settings/staging_mass.h"
#include "solve/flight_failure.h"
#include "solve/flight_loads.h"
#include "solve/located_peaks.h"
#include "solve/goal_point.h"
#include "solve/guidance_summary.h"

namespace ascent {
namespace {

// What every row carries, whichever model flew it: the point and the budget so far.
TrajectoryRow row_of(std::size_t i, const StateRecord& point, const LossIntegrals& losses) {
  TrajectoryRow row;
  row.stage_index = i;
  row.state = point;
  row.ideal_delta_v_m_s = losses.ideal_m_s;
  row.gravity_loss_m_s = losses.gravity_m_s;
  row.drag_loss_m_s = losses.drag_m_s;
  row.steering_loss_m_s = losses.steering_m_s;
  row.back_pressure_loss_m_s = losses.back_pressure_m_s;
  row.rotation_loss_m_s = losses.rotation_m_s;
  return row;
}

TrajectoryRow trajectory_row(const FlightPlan& plan, std::size_t i, double stage_time_s, const StateRecord& point,
                             const BudgetedState& x, const StageModel* /*flown: guidance is 3-D only*/ = nullptr) {
  const ForceSample f = evaluate_forces(plan.stages[i].model, plan.environment, stage_time_s, x.state);
  TrajectoryRow row = row_of(i, point, x.losses);
  row.alpha_rad = f.alpha_rad;
  row.thrust_n = f.thrust_n;
  row.drag_n = f.drag_n;
  row.lift_n = f.lift_per_sin_alpha_n * std::sin(f.alpha_rad);
  row.mach = f.mach;
  row.dynamic_pressure_pa = f.dynamic_pressure_pa;
  row.acceleration_g = sensed_acceleration_m_s2(f, point.mass_kg) / kStandardGravity_m_s2;
  return row;
}

// The same row of a 3-D flight: the forces of physics/rotating_earth.h, the sensed acceleration
// their specific force, and the instantaneous impact point.
TrajectoryRow trajectory_row(const FlightPlan& plan, std::size_t i, double stage_time_s, const StateRecord& point,
                             const BudgetedEciState& x, const StageModel* flown = nullptr) {
  // A guided stage's model as flown (its steering), which the flight loop hands its rows.
  const StageModel& stage = flown != nullptr ? *flown : plan.stages[i].model;
  const EciForceSample f = eci_forces(stage, plan.environment, plan.frame, stage_time_s, x.state,
                                      rises_vertically(stage, stage_time_s, x.state));
  TrajectoryRow row = row_of(i, point, x.losses);
  row.alpha_rad = f.alpha_rad;
  row.thrust_n = f.thrust_n;
  row.drag_n = f.drag_n;
  row.lift_n = f.lift_n;
  row.mach = f.mach;
  row.dynamic_pressure_pa = f.dynamic_pressure_pa;
  row.acceleration_g = norm(f.specific_force) / kStandardGravity_m_s2;
  const ImpactPoint impact =
      impact_point(plan.environment.gravitational_parameter_m3_s2, plan.environment.earth_radius_m,
                   plan.environment.rotation_rate_rad_s, point.time_s, point.position_m, point.velocity_m_s);
  row.impact_latitude_rad = impact.latitude_rad;
  row.impact_longitude_rad = impact.longitude_rad;
  row.body_axis = f.body_axis;
  return row;
}

void track_peak(Peak& peak, double value, double time_s, const std::string& stage) {
  if (peak.stage.empty() || value > peak.value) peak = {value, time_s, stage};
}

void track_events(FlightEvents& events, const TrajectoryRow& row, const std::string& stage) {
  track_peak(events.max_dynamic_pressure_pa, row.dynamic_pressure_pa, row.state.time_s, stage);
  track_peak(events.max_acceleration_g, row.acceleration_g, row.state.time_s, stage);
  track_peak(events.max_q_alpha_pa_rad, row.dynamic_pressure_pa * std::fabs(row.alpha_rad), row.state.time_s, stage);
}

// The rocket equation per burn, from the vacuum exhaust speed v_e = T_vac / mdot. Every stage with
// thrust is a burn, as it is for the integral of T_vac / M beside it: a stage the sum skipped
// would open a gap between the two that no step size closes. Without mass flow (which the loader
// and the trials reject) the ideal is the equation's limit T_vac t / m0, what the integral gives.
LossBudget loss_budget(const std::vector<StageSettings>& stages, const LossIntegrals& losses) {
  LossBudget budget;
  for (const StageSettings& stage : stages) {
    if (!(stage.vacuum_thrust_n > 0.0)) continue;
    const double ideal =
        stage.mass_flow_kg_s > 0.0
            ? stage.vacuum_thrust_n / stage.mass_flow_kg_s * (stage.isp_scale * stage.vehicle_isp_scale) *
                  std::log(stage.initial_mass_kg / stage_end_mass_kg(stage))
            : stage.vacuum_thrust_n * stage.duration_s / stage.initial_mass_kg;
    budget.burns.push_back({stage.id, ideal});
    budget.ideal_delta_v_m_s += ideal;
  }
  budget.gravity_loss_m_s = losses.gravity_m_s;
  budget.drag_loss_m_s = losses.drag_m_s;
  budget.steering_loss_m_s = losses.steering_m_s;
  budget.back_pressure_loss_m_s = losses.back_pressure_m_s;
  budget.integrated_ideal_m_s = losses.ideal_m_s;
  return budget;
}

// A failed final flight still completed the stages before the one it failed in: their ends, as a
// flight that completes reports them (the contract's ground impact).
void add_completed_stage_ends(const std::vector<StageSettings>& stages, const std::vector<StateRecord>& stage_ends,
                              const FlightOutcome& outcome, Summary& summary) {
  for (std::size_t i = 0; i < outcome.stage_index; ++i) summary.stages.push_back({stages[i].id, stage_ends[i], std::nullopt});
}

// The final flight without details: the bare state, flown to the same numbers, each stage's end
// recorded; or the last trial's, when that was this very flight (solve/trial_flights.h).
void fly_final_states(const MissionSettings& mission, const std::vector<StageSettings>& stages, TrialFlights& flights,
                      Summary& summary) {
  // A guided flight's summary needs its cutoff, which only flying it again gives.
  const std::vector<StateRecord>* flown = mission.guidance ? nullptr : flights.stage_ends_from_launch(stages);
  if (flown != nullptr) {
    for (std::size_t i = 0; i < stages.size(); ++i) summary.stages.push_back({stages[i].id, (*flown)[i], std::nullopt});
    summary.final = flown->back();
    return;
  }
  const FlightPlan plan = make_flight_plan(mission, stages);
  std::vector<StateRecord> stage_ends(stages.size());
  auto observe = [&](std::size_t i, double stage_time_s, double time_s, const auto& x) {
    stage_ends[i] = state_record(plan, i, stage_time_s, time_s, x);
  };
  const FlightOutcome outcome = fly_model(plan, 0, stages.size() - 1, FlightStart{}, observe);
  if (outcome.termination != Termination::ok) {
    fail_flight(summary, mission, outcome, "");
    add_completed_stage_ends(stages, stage_ends, outcome, summary);
    return;
  }
  for (std::size_t i = 0; i < stages.size(); ++i) summary.stages.push_back({stages[i].id, stage_ends[i], std::nullopt});
  summary.final = stage_ends.back();
  summary.guidance = guidance_summary(mission, outcome);
}

// The 3-D model's orbit at every stage end, from its flown inertial state.
void add_stage_orbits(const MissionSettings& mission, Summary& summary) {
  if (mission.flight.model != FlightModel::rotating_earth || !mission.launch_site) return;
  for (StageEnd& end : summary.stages)
    end.orbit = flown_injection(mission.environment, end.end, mission.launch_site->azimuths_rad.front());
}

}  // namespace

void add_stage_ends_before_impact(const MissionSettings& mission, const std::vector<StageSettings>& stages,
                                  Summary& summary) {
  const FlightPlan plan = make_flight_plan(mission, stages);
  std::vector<StateRecord> stage_ends(stages.size());
  auto observe = [&](std::size_t i, double stage_time_s, double time_s, const auto& x) {
    stage_ends[i] = state_record(plan, i, stage_time_s, time_s, x);
  };
  const FlightOutcome outcome = fly_model(plan, 0, stages.size() - 1, FlightStart{}, observe);
  if (outcome.termination != Termination::ground_impact) return;  // not the trial's flight after all
  add_completed_stage_ends(stages, stage_ends, outcome, summary);
  add_stage_orbits(mission, summary);
}

void fly_final_flight(const MissionSettings& mission, const std::vector<StageSettings>& stages, TrialFlights& flights,
                      const SolveObservers& observers, Summary& summary) {
  if (!observers.final_flight_details) {
    fly_final_states(mission, stages, flights, summary);
    summary.injections = launch_site_injections(mission, summary);
    add_stage_orbits(mission, summary);
    return;
  }
  const FlightPlan plan = make_flight_plan(mission, stages);
  const std::size_t last = stages.size() - 1;
  std::vector<StateRecord> stage_ends(stages.size());
  FlightEvents events;
  AngleOfAttackWatch fit_range;
  // The warning is about the report's fits (Eq. (7)-(8)); a constant or tabulated model has none.
  const bool fitted_aerodynamics = mission.environment.aerodynamics == AerodynamicsModel::rally6;
  // The maxima of q and of the acceleration located within steps (solve/located_peaks.h), as an
  // optimisation's limits read them; the rows' samples remain what trajectory.csv shows.
  LocatedPeaks<State> planar(plan);
  LocatedPeaks<EciState> spatial(plan);
  auto observe = [&](std::size_t i, double stage_time_s, double time_s, const auto& x,
                     const StageModel* flown = nullptr, double time_to_go_s = std::nan("")) {
    if constexpr (std::is_same_v<std::decay_t<decltype(x.state)>, State>) {
      planar.observe(i, stage_time_s, time_s, x.state);
    } else {
      spatial.observe(i, stage_time_s, time_s, x.state);
    }
    const StateRecord point = state_record(plan, i, stage_time_s, time_s, x.state);
    stage_ends[i] = point;
    TrajectoryRow row = trajectory_row(plan, i, stage_time_s, point, x, flown);
    row.time_to_go_s = time_to_go_s;
    track_events(events, row, mission.stages[i].id);
    fit_range.observe(mission.stages[i].id, time_s, row.alpha_rad, row.dynamic_pressure_pa,
                      fitted_aerodynamics && (row.drag_n != 0.0 || row.lift_n != 0.0));
    if (observers.on_trajectory) observers.on_trajectory(row);
  };
  LossIntegrals losses;
  const FlightOutcome outcome = fly_model_with_budget(plan, 0, last, FlightStart{}, observe, losses);
  summary.angle_of_attack_warnings = fit_range.warnings();
  if (outcome.termination != Termination::ok) {
    fail_flight(summary, mission, outcome, "");
    add_completed_stage_ends(stages, stage_ends, outcome, summary);
    add_stage_orbits(mission, summary);
    return;
  }
  for (std::size_t i = 0; i <= last; ++i) summary.stages.push_back({stages[i].id, stage_ends[i], std::nullopt});
  summary.final = stage_ends[last];
  summary.budget = loss_budget(stages, losses);
  if (mission.flight.model == FlightModel::rotating_earth) summary.budget->rotation_m_s = losses.rotation_m_s;
  if (flies_wind(mission.environment)) summary.budget->wind_m_s = losses.wind_m_s;  // else no key: as before
  const bool spatial_model = mission.flight.model == FlightModel::rotating_earth;
  const LocatedPeak& q = spatial_model ? spatial.dynamic_pressure() : planar.dynamic_pressure();
  const LocatedPeak& g = spatial_model ? spatial.acceleration() : planar.acceleration();
  if (q.seen) events.max_dynamic_pressure_pa = {q.value, q.time_s, mission.stages[q.stage_index].id};
  if (g.seen) events.max_acceleration_g = {g.value / kStandardGravity_m_s2, g.time_s, mission.stages[g.stage_index].id};
  summary.events = events;
  summary.guidance = guidance_summary(mission, outcome);
  summary.injections = launch_site_injections(mission, summary);
  add_stage_orbits(mission, summary);
}

}  // namespace ascent
