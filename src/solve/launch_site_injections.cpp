#include "solve/launch_site_injections.h"

#include "analysis/injection.h"
#include "solve/goal_point.h"

namespace ascent {

std::vector<Injection> launch_site_injections(const MissionSettings& mission, const Summary& summary) {
  std::vector<Injection> out;
  if (!mission.launch_site || !summary.final || summary.stages.size() != mission.stages.size()) return out;
  const LaunchSiteSettings& launch = *mission.launch_site;
  if (mission.flight.model == FlightModel::rotating_earth) {
    // Flown, not corrected: the orbit of the final inertial state, for the one azimuth flown.
    out.push_back(flown_injection(mission.environment, *summary.final, launch.azimuths_rad.front()));
    return out;
  }
  const InjectionSite site =
      planar_injection_site(mission, summary.stages.at(launch.rotation_stage_index).end.altitude_m);
  for (double azimuth_rad : launch.azimuths_rad) out.push_back(injection_at(site, *summary.final, azimuth_rad));
  return out;
}

}  // namespace ascent
