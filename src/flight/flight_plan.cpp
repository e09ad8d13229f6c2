#include "flight/flight_plan.h"

#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace ascent {
namespace {

// Start times summed in flight order every time, so a flight re-started from a stored state
// sees bit for bit the times a flight from launch sees. Each stage keeps the launch-thrust rule
// its plan was given (make_flight_plan below): it is the integrator's, not the stage's.
//
// The 3-D model's vertical rise lasts until the flight's first tilt window or first attitude stage
// begins (a pitch-over ends it too, in the state). A window lies inside its stage, so the first
// stage with either holds that moment; each stage learns it in its own time, taken from the
// stage's own numbers (the tilt's start, or 0) and never through launch time, whose sum and
// difference would not round back and would leave a sliver of a step beside the tilt's own cut.
void write_stages(std::vector<PlannedStage>& planned, const std::vector<StageSettings>& stages) {
  double start_time_s = 0.0;
  double vertical_until_s = std::numeric_limits<double>::infinity();  // for the stages before that one
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const bool listing_launch_thrust = planned[i].model.listing_launch_thrust;
    planned[i] = {make_stage_model(stages[i]), start_time_s, stages[i].duration_s, stages[i].intervals};
    planned[i].model.listing_launch_thrust = listing_launch_thrust;
    const bool ends_rise = stages[i].attitude || stages[i].tilt;
    if (ends_rise && vertical_until_s == std::numeric_limits<double>::infinity()) {
      planned[i].model.vertical_until_s = stages[i].attitude ? 0.0 : stages[i].tilt->start_s;
      vertical_until_s = -std::numeric_limits<double>::infinity();  // every later stage: over
    } else {
      planned[i].model.vertical_until_s = vertical_until_s;
    }
    start_time_s += stages[i].duration_s;
  }
}


// The same bits: -0 and +0 differ here, NaN equals NaN, so "same" can only mean "flies the same".
bool same_bits(double a, double b) {
  std::uint64_t x = 0, y = 0;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x == y;
}

bool same_nodes(const std::vector<AttitudeNode>& a, const std::vector<AttitudeNode>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_bits(a[i].time_s, b[i].time_s) || !same_bits(a[i].angle_rad, b[i].angle_rad)) return false;
  return true;
}

bool same_model(const StageModel& a, const StageModel& b) {
  return same_bits(a.initial_mass_kg, b.initial_mass_kg) && same_bits(a.mass_flow_kg_s, b.mass_flow_kg_s) &&
         same_bits(a.vacuum_thrust_n, b.vacuum_thrust_n) && same_bits(a.thrust_ratio, b.thrust_ratio) &&
         same_bits(a.reference_area_m2, b.reference_area_m2) && a.has_tilt == b.has_tilt &&
         same_bits(a.tilt.amplitude_rad_s, b.tilt.amplitude_rad_s) && same_bits(a.tilt.start_s, b.tilt.start_s) &&
         same_bits(a.tilt.duration_s, b.tilt.duration_s) && a.listing_launch_thrust == b.listing_launch_thrust &&
         a.has_attitude == b.has_attitude && same_nodes(a.attitude.pitch, b.attitude.pitch) &&
         same_nodes(a.attitude.heading, b.attitude.heading) && same_bits(a.vertical_until_s, b.vertical_until_s);
}

bool burns(const StageSettings& s) { return s.vacuum_thrust_n > 0.0 && s.mass_flow_kg_s > 0.0; }

// The guided stages as stated: the settings' thrust and flow, not the flown (thrust_scale).
void write_guided_stages(PlannedGuidance& g, const std::vector<StageSettings>& stages) {
  g.stated.clear();
  for (std::size_t i = g.first; i < g.end; ++i) {
    const StageSettings& s = stages[i];
    g.stated.push_back({s.vacuum_thrust_n, s.vacuum_thrust_n / s.mass_flow_kg_s, s.initial_mass_kg, s.duration_s});
  }
}

}  // namespace

FlightPlan make_flight_plan(const EnvironmentSettings& environment, const std::vector<StageSettings>& stages) {
  FlightPlan plan;
  plan.environment = environment;
  plan.stages.resize(stages.size());
  write_stages(plan.stages, stages);
  return plan;
}

FlightPlan make_flight_plan(const MissionSettings& mission, const std::vector<StageSettings>& stages) {
  FlightPlan plan = make_flight_plan(mission.environment, stages);
  plan.integrator = mission.integrator;
  plan.pitch_over = mission.launch.pitch_over;
  plan.model = mission.flight.model;
  if (plan.model == FlightModel::rotating_earth && mission.launch_site) {
    const LaunchSiteSettings& site = *mission.launch_site;
    plan.frame = launch_frame(site.latitude_rad, site.longitude_rad, site.azimuths_rad.front(),
                              mission.environment.earth_radius_m);
  }
  // The report's mesh in the report's atmosphere keeps the listing's launch thrust, which is
  // what reproduces Appendix D; everything else takes its limit (physics/forces.h,
  // StageModel::listing_launch_thrust). In another atmosphere T_vac / x is not the thrust at
  // p(0) at all: in vacuum it is 13 % short for the whole first step.
  const bool report_mesh = plan.integrator.method == IntegratorMethod::rk4 && !plan.integrator.split_at_events;
  const bool listing = report_mesh && plan.environment.atmosphere == AtmosphereModel::rally6;
  for (PlannedStage& stage : plan.stages) stage.model.listing_launch_thrust = listing;
  if (plan.model == FlightModel::rotating_earth && mission.guidance) {
    const GuidanceSettings& g = *mission.guidance;
    PlannedGuidance p;
    p.perigee_radius_m = mission.environment.earth_radius_m + g.target.perigee_altitude_m;
    p.apogee_radius_m = mission.environment.earth_radius_m + g.target.apogee_altitude_m;
    p.has_inclination = g.target.inclination_rad.has_value();
    p.inclination_rad = g.target.inclination_rad.value_or(0.0);
    p.cycle_s = g.cycle_s;
    p.first = p.end = g.from_index;
    for (std::size_t i = p.first; i < stages.size(); ++i)
      if (burns(stages[i])) p.end = i + 1;
    write_guided_stages(p, stages);
    plan.guidance = std::move(p);
  }
  return plan;
}

void rewrite_stages(FlightPlan& plan, const std::vector<StageSettings>& stages) {
  if (stages.size() != plan.stages.size()) throw std::invalid_argument("rewrite_stages: the stage count changed");
  write_stages(plan.stages, stages);
  if (plan.guidance) write_guided_stages(*plan.guidance, stages);
}

bool same_stages(const std::vector<PlannedStage>& a, const std::vector<PlannedStage>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!(same_model(a[i].model, b[i].model) && same_bits(a[i].start_time_s, b[i].start_time_s) &&
          same_bits(a[i].duration_s, b[i].duration_s) && a[i].intervals == b[i].intervals))
      return false;
  }
  return true;
}

}  // namespace ascent
