#include "flight/flight_plan.h"

namespace ascent {

FlightPlan make_flight_plan(const EnvironmentSettings& environment, const std::vector<StageSettings>& stages) {
  FlightPlan plan;
  plan.environment = environment;
  plan.stages.reserve(stages.size());
  // Start times summed in flight order every time, so a flight re-started from a stored state
  // sees bit for bit the times a flight from launch sees.
  double start_time_s = 0.0;
  for (const StageSettings& stage : stages) {
    plan.stages.push_back({make_stage_model(stage), start_time_s, stage.duration_s, stage.intervals});
    start_time_s += stage.duration_s;
  }
  return plan;
}

FlightPlan make_flight_plan(const MissionSettings& mission, const std::vector<StageSettings>& stages) {
  FlightPlan plan = make_flight_plan(mission.environment, stages);
  plan.integrator = mission.integrator;
  plan.pitch_over = mission.launch.pitch_over;
  // The report's mesh in the report's atmosphere keeps the listing's launch thrust, which is
  // what reproduces Appendix D; everything else takes its limit (physics/forces.h,
  // StageModel::listing_launch_thrust). In another atmosphere T_vac / x is not the thrust at
  // p(0) at all: in vacuum it is 13 % short for the whole first step.
  const bool report_mesh = plan.integrator.method == IntegratorMethod::rk4 && !plan.integrator.split_at_events;
  const bool listing = report_mesh && plan.environment.atmosphere == AtmosphereModel::rally6;
  for (PlannedStage& stage : plan.stages) stage.model.listing_launch_thrust = listing;
  return plan;
}

}  // namespace ascent
