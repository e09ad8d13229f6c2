#include "solve/flight_failure.h"

#include <fmt/format.h>

#include "physics/rotating_earth.h"

namespace ascent {
namespace {

const char* failure_words(Termination termination) {
  switch (termination) {
    case Termination::ground_impact: return "ground impact";
    case Termination::no_lift_off: return "no lift-off: the thrust does not exceed the weight at launch";
    case Termination::mass_exhausted: return "mass exhausted";
    case Termination::non_finite_state: return "the state became non-finite";
    case Termination::integration_failed:
      return "the integrator could not complete a step (dopri5's step fell to rounding, or an event crossing "
             "could not be landed on)";
    default: return termination_name(termination);
  }
}

// "ground impact (altitude -1.97 km, speed 1.84 km/s)": what stopped a flight, and the state there.
std::string what_happened(const FlightOutcome& outcome) {
  if (outcome.step_cap_reached) {
    return fmt::format(
        "dopri5 took {} steps in this stage, its cap, far more than any valid mission needs: a steering angle or "
        "another value that this stage cannot be flown with (altitude {:.6g} km, speed {:.6g} km/s)",
        outcome.step_cap_reached, outcome.state.altitude_m / 1000.0, outcome.state.speed_m_s / 1000.0);
  }
  if (outcome.termination == Termination::guidance_failed) return "guidance failed: " + outcome.guidance.failure;
  return fmt::format("{} (altitude {:.6g} km, speed {:.6g} km/s)", failure_words(outcome.termination),
                     outcome.state.altitude_m / 1000.0, outcome.state.speed_m_s / 1000.0);
}

// The ground-impact state as the summary's `impact`: in 3-D the point below it on the Earth as it
// has turned by then (the same latitude and longitude as a trajectory row's, fill_eci_record).
Impact impact_of(const MissionSettings& mission, const FlightOutcome& outcome) {
  Impact impact;
  impact.time_s = outcome.time_s;
  impact.speed_m_s = outcome.state.speed_m_s;
  impact.range_m = outcome.state.range_m;
  if (mission.flight.model == FlightModel::rotating_earth && mission.launch_site) {
    const LaunchSiteSettings& site = *mission.launch_site;
    const LaunchFrame frame = launch_frame(site.latitude_rad, site.longitude_rad, site.azimuths_rad.front(),
                                           mission.environment.earth_radius_m);
    StateRecord record;
    fill_eci_record(mission.environment, frame, outcome.time_s, outcome.eci, record);
    impact.speed_m_s = record.speed_m_s;
    impact.latitude_rad = record.latitude_rad;
    impact.longitude_rad = record.longitude_rad;
  }
  return impact;
}

}  // namespace

std::string trial_failure_text(const MissionSettings& mission, const FlightOutcome& outcome) {
  return fmt::format("flight failed in stage {} at t = {:.6g} s: {}", mission.stages[outcome.stage_index].id,
                     outcome.time_s, what_happened(outcome));
}

void fail_flight(Summary& summary, const MissionSettings& mission, const FlightOutcome& outcome,
                 const std::string& context) {
  summary.termination = outcome.termination;
  summary.failed_stage = mission.stages[outcome.stage_index].id;
  summary.failed_time_s = outcome.time_s;
  summary.reason = what_happened(outcome) + context;
  if (outcome.termination == Termination::ground_impact) summary.impact = impact_of(mission, outcome);
  if (outcome.termination == Termination::guidance_propellant) {
    // "burn2 burned out with 143.2 m/s still to go"
    summary.reason = fmt::format("{} burned out with {:.1f} m/s still to go", mission.stages[outcome.stage_index].id,
                                 outcome.guidance.velocity_to_go_m_s) +
                     context;
  }
}

}  // namespace ascent
