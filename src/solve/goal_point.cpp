#include "solve/goal_point.h"

#include "analysis/inertial_orbit.h"
#include "analysis/injection.h"

namespace ascent {

Injection flown_injection(const EnvironmentSettings& environment, const StateRecord& record, double azimuth_rad) {
  Injection injection = injection_from_eci(environment.gravitational_parameter_m3_s2, environment.earth_radius_m,
                                           record.position_m, record.velocity_m_s);
  injection.launch_azimuth_rad = azimuth_rad;
  return injection;
}

GoalPoint goal_point(const MissionSettings& mission, const TrialFlights& flights, const FlightOutcome& outcome,
                     bool with_injection) {
  GoalPoint point;
  point.state = end_record(flights.plan(), outcome);
  if (!with_injection || !mission.launch_site) return point;
  const LaunchSiteSettings& site = *mission.launch_site;
  if (mission.flight.model == FlightModel::rotating_earth) {
    point.injection = flown_injection(mission.environment, point.state, site.azimuths_rad.front());
    return point;
  }
  const InjectionSite planar{site.latitude_rad, flights.end_altitude_m(site.rotation_stage_index),
                             mission.environment.gravitational_parameter_m3_s2, mission.environment.earth_radius_m,
                             mission.environment.rotation_rate_rad_s};
  point.injection = injection_at(planar, point.state, site.azimuths_rad.front());
  return point;
}

}  // namespace ascent
