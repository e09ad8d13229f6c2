#include "output/summary_json.h"

#include "analysis/angle_of_attack_watch.h"
#include "loader/load_mission.h"
#include "output/injection_output.h"
#include "output/guidance_report.h"
#include "output/optimization_report.h"
#include "base/json_writer.h"
#include "loader/si_units.h"
#include "output/vehicle_report.h"

namespace ascent {
namespace {

// A state's keys, into an object the caller has opened; the 3-D model's after the planar ones.
void write_state_keys(JsonWriter& out, const StateRecord& state, FlightModel model) {
  out.key("time_s").value(state.time_s);
  out.key("speed_km_s").value(state.speed_m_s / 1000.0);
  out.key("flight_path_angle_rad").value(state.flight_path_angle_rad);
  out.key("altitude_km").value(state.altitude_m / 1000.0);
  out.key("range_km").value(state.range_m / 1000.0);
  out.key("mass_kg").value(state.mass_kg);
  if (model != FlightModel::rotating_earth) return;
  out.key("latitude_deg").value(degrees_for_output(state.latitude_rad));
  out.key("longitude_deg").value(degrees_for_output(state.longitude_rad));
  out.key("heading_deg").value(degrees_for_output(state.heading_rad));  // null where v_rel is vertical
  out.key("crossrange_km").value(state.crossrange_m / 1000.0);
  out.key("inertial_speed_km_s").value(state.inertial_speed_m_s / 1000.0);
}

void write_state(JsonWriter& out, const StateRecord& state, FlightModel model) {
  out.begin_object();
  write_state_keys(out, state, model);
  out.end_object();
}

// A stage's end; in 3-D also the orbit the flown inertial state is on there.
void write_stage_end(JsonWriter& out, const StageEnd& stage, FlightModel model) {
  out.begin_object();
  write_state_keys(out, stage.end, model);
  if (model == FlightModel::rotating_earth && stage.orbit) {
    out.key("orbit").begin_object();
    write_orbit_keys(out, *stage.orbit);
    out.end_object();
  }
  out.end_object();
}

// A number for the secant method's one value; a list, in the order of `vary`, for Newton's.
void write_numbers(JsonWriter& out, const std::vector<double>& numbers, bool several) {
  if (!several) {
    out.value(numbers.front());
    return;
  }
  out.begin_array();
  for (double number : numbers) out.value(number);
  out.end_array();
}

void write_target(JsonWriter& out, const TargetResult& target, const TargetSettings* settings) {
  out.begin_object();
  out.key("vary");
  if (target.several) {
    out.begin_array();
    for (const std::string& path : target.vary_paths) out.value(path);
    out.end_array();
  } else {
    out.value(target.vary_paths.front());
  }
  out.key("value");
  write_numbers(out, target.values, target.several);
  out.key("converged").value(target.converged);
  out.key("residual");
  write_numbers(out, target.residuals, target.several);
  if (target.several && settings) {  // the order of the residuals
    out.key("goals").begin_array();
    for (const TargetGoal& goal : settings->goals) out.value(goal_name(goal.kind));
    out.end_array();
  }
  out.key("iterations").begin_array();
  for (const TargetIterate& iterate : target.iterations) {
    out.begin_object();
    out.key("value");
    write_numbers(out, iterate.values, target.several);
    out.key("residual");
    write_numbers(out, iterate.residuals, target.several);
    if (iterate.failure) {  // a trial the solver stepped back from, or the one it stopped at
      out.key("failure").value(termination_name(*iterate.failure));
      out.key("reason").value(iterate.failure_reason);
    }
    out.end_object();
  }
  out.end_array();
  out.end_object();
}

// The contract's `budget`: where the ideal speed went, km/s like every speed at this boundary.
void write_budget(JsonWriter& out, const LossBudget& budget) {
  out.begin_object();
  out.key("ideal_delta_v_km_s").value(budget.ideal_delta_v_m_s / 1000.0);
  out.key("gravity_loss_km_s").value(budget.gravity_loss_m_s / 1000.0);
  out.key("drag_loss_km_s").value(budget.drag_loss_m_s / 1000.0);
  out.key("steering_loss_km_s").value(budget.steering_loss_m_s / 1000.0);
  out.key("back_pressure_loss_km_s").value(budget.back_pressure_loss_m_s / 1000.0);
  if (budget.rotation_m_s) out.key("rotation_km_s").value(*budget.rotation_m_s / 1000.0);  // 3-D only
  if (budget.wind_m_s) out.key("wind_km_s").value(*budget.wind_m_s / 1000.0);  // 3-D with a wind only
  out.key("burns").begin_array();
  for (const LossBudget::Burn& burn : budget.burns) {
    out.begin_object();
    out.key("stage").value(burn.stage);
    out.key("ideal_delta_v_km_s").value(burn.ideal_delta_v_m_s / 1000.0);
    out.end_object();
  }
  out.end_array();
  out.end_object();
}

void write_peak(JsonWriter& out, const char* value_key, const Peak& peak) {
  out.begin_object();
  out.key(value_key).value(peak.value);
  out.key("time_s").value(peak.time_s);
  out.key("stage").value(peak.stage);
  out.end_object();
}

void write_events(JsonWriter& out, const FlightEvents& events) {
  out.begin_object();
  out.key("max_dynamic_pressure");
  write_peak(out, "value_pa", events.max_dynamic_pressure_pa);
  out.key("max_acceleration");
  write_peak(out, "value_g", events.max_acceleration_g);
  out.key("max_q_alpha");
  write_peak(out, "value_pa_rad", events.max_q_alpha_pa_rad);
  out.end_object();
}

// One warning: what kind, the sentence stderr shows, and its numbers for scripts.
void write_warning(JsonWriter& out, const AngleOfAttackWarning& warning) {
  out.begin_object();
  out.key("kind").value("angle_of_attack");
  out.key("message").value(describe(warning));
  out.key("stage").value(warning.stage);
  out.key("time_s").value(warning.time_s);
  out.key("alpha_rad").value(warning.alpha_rad);
  out.key("dynamic_pressure_pa").value(warning.dynamic_pressure_pa);
  out.key("start_time_s").value(warning.start_time_s);
  out.key("end_time_s").value(warning.end_time_s);
  out.end_object();
}

}  // namespace

void write_summary_json(JsonWriter& out, const Summary& summary, const MissionSettings& mission) {
  out.begin_object();
  out.key("mission").value(summary.mission.empty() ? mission.name : summary.mission);
  out.key("ascent_version").value(ASCENT_VERSION);
  out.key("status").value(summary.ok() ? "ok" : "failed");
  out.key("termination").value(termination_name(summary.termination));
  if (!summary.ok()) {
    out.key("reason").value(summary.reason);
    if (summary.failed_stage) out.key("stage").value(*summary.failed_stage);
    if (summary.failed_time_s) out.key("time_s").value(*summary.failed_time_s);
  }
  out.key("targets").begin_array();
  for (std::size_t i = 0; i < summary.targets.size(); ++i) {
    write_target(out, summary.targets[i], i < mission.targets.size() ? &mission.targets[i] : nullptr);
  }
  out.end_array();
  // With an optimize block, the solve's result, where a target mission has its targets.
  if (summary.optimization) {
    out.key("optimization");
    write_optimization_json(out, *summary.optimization, mission);
  }
  out.key("stages").begin_array();
  for (const StageEnd& stage : summary.stages) {
    out.begin_object();
    out.key("id").value(stage.id);
    out.key("end");
    write_stage_end(out, stage, summary.flight_model);
    out.end_object();
  }
  out.end_array();
  // Always present, null when the final flight did not complete, so readers need no key test.
  out.key("final");
  if (summary.final) {
    write_state(out, *summary.final, summary.flight_model);
  } else {
    out.null();
  }
  // Where a flight that hit the ground came down (the contract's 3-D section), only then.
  if (summary.impact) {
    const Impact& impact = *summary.impact;
    out.key("impact").begin_object();
    out.key("time_s").value(impact.time_s);
    if (summary.flight_model == FlightModel::rotating_earth) {
      out.key("latitude_deg").value(degrees_for_output(impact.latitude_rad));
      out.key("longitude_deg").value(degrees_for_output(impact.longitude_rad));
    } else {
      out.key("range_km").value(impact.range_m / 1000.0);
    }
    out.key("speed_km_s").value(impact.speed_m_s / 1000.0);
    out.end_object();
  }
  // Of the final flight, so only there when it completed.
  if (summary.budget) {
    out.key("budget");
    write_budget(out, *summary.budget);
  }
  if (summary.events) {
    out.key("events");
    write_events(out, *summary.events);
  }
  // A guided flight that cut off: its target, cutoff and insertion error.
  if (summary.guidance) {
    out.key("guidance");
    write_guidance_json(out, *summary.guidance);
  }
  // With a launch_site: the first azimuth's (injection-table.csv has every one).
  if (!summary.injections.empty() && mission.launch_site) {
    out.key("injection");
    write_injection_json(out, summary.injections.front(), *mission.launch_site, mission, summary);
  }
  // Only when there are any, like the final flight's other findings.
  if (!summary.angle_of_attack_warnings.empty()) {
    out.key("warnings").begin_array();
    for (const AngleOfAttackWarning& warning : summary.angle_of_attack_warnings) write_warning(out, warning);
    out.end_array();
  }
  write_vehicle_json(out, summary, mission);  // the vehicle form's derived stages, the capability
  out.key("mission_resolved");
  write_resolved_mission(out, mission);
  out.end_object();
}

std::string summary_json(const Summary& summary, const MissionSettings& mission) {
  JsonWriter out;
  write_summary_json(out, summary, mission);
  return out.str();
}

}  // namespace ascent
