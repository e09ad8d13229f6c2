#include "solve/launch_site_injections.h"

#include "analysis/injection.h"

namespace ascent {

std::vector<Injection> launch_site_injections(const MissionSettings& mission, const Summary& summary) {
  std::vector<Injection> out;
  if (!mission.launch_site || !summary.final || summary.stages.size() != mission.stages.size()) return out;
  const LaunchSiteSettings& launch = *mission.launch_site;
  const InjectionSite site{launch.latitude_rad, summary.stages.at(launch.rotation_stage_index).end.altitude_m,
                           mission.environment.gravitational_parameter_m3_s2, mission.environment.earth_radius_m,
                           mission.environment.rotation_rate_rad_s};
  for (double azimuth_rad : launch.azimuths_rad) out.push_back(injection_at(site, *summary.final, azimuth_rad));
  return out;
}

}  // namespace ascent
