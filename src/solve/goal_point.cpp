#include "solve/goal_point.h"

#include <cmath>

#include "analysis/inertial_orbit.h"
#include "analysis/injection.h"

namespace ascent {

Injection flown_injection(const EnvironmentSettings& environment, const StateRecord& record, double azimuth_rad) {
  Injection injection = injection_from_eci(environment.gravitational_parameter_m3_s2, environment.earth_radius_m,
                                           record.position_m, record.velocity_m_s);
  injection.launch_azimuth_rad = azimuth_rad;
  return injection;
}

InjectionSite planar_injection_site(const MissionSettings& mission, double rotation_altitude_m) {
  const LaunchSiteSettings& site = mission.launch_site.value();
  return InjectionSite{site.latitude_rad, rotation_altitude_m, mission.environment.gravitational_parameter_m3_s2,
                       mission.environment.earth_radius_m, mission.environment.rotation_rate_rad_s};
}

Injection injection_at_end(const MissionSettings& mission, const StateRecord& state, double rotation_altitude_m) {
  const LaunchSiteSettings& site = mission.launch_site.value();
  if (mission.flight.model == FlightModel::rotating_earth) {
    return flown_injection(mission.environment, state, site.azimuths_rad.front());
  }
  return injection_at(planar_injection_site(mission, rotation_altitude_m), state, site.azimuths_rad.front());
}

GoalPoint goal_point(const MissionSettings& mission, const TrialFlights& flights, const FlightOutcome& outcome,
                     bool with_injection) {
  GoalPoint point;
  point.state = end_record(flights.plan(), outcome);
  if (!with_injection || !mission.launch_site) return point;
  const double y1 = mission.flight.model == FlightModel::planar
                        ? flights.end_altitude_m(mission.launch_site->rotation_stage_index)
                        : std::nan("");
  point.injection = injection_at_end(mission, point.state, y1);
  return point;
}

}  // namespace ascent
