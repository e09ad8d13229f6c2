#include "solve/guidance_summary.h"

#include "analysis/inertial_orbit.h"
#include "loader/field_table.h"

namespace ascent {

std::optional<GuidanceSummary> guidance_summary(const MissionSettings& mission, const FlightOutcome& outcome) {
  if (!mission.guidance || !outcome.guidance.cut_off) return std::nullopt;
  const GuidanceSettings& g = *mission.guidance;
  const GuidanceOutcome& o = outcome.guidance;
  GuidanceSummary s;
  s.law = std::string(loader::name_of(loader::guidance_law_choices(), g.law));
  s.from = g.from;
  s.target_perigee_altitude_m = g.target.perigee_altitude_m;
  s.target_apogee_altitude_m = g.target.apogee_altitude_m;
  s.target_inclination_rad = g.target.inclination_rad.value_or(o.target_inclination_rad);
  s.cutoff_stage = mission.stages.at(o.cutoff_stage).id;
  s.cutoff_time_s = o.cutoff_time_s;
  s.cycles = o.cycles;
  s.propellant_remaining_kg = o.propellant_remaining_kg;
  const Injection flown = injection_from_eci(mission.environment.gravitational_parameter_m3_s2,
                                             mission.environment.earth_radius_m, o.cutoff_state.position_m,
                                             o.cutoff_state.velocity_m_s);
  s.perigee_error_m = flown.perigee_altitude_m - s.target_perigee_altitude_m;
  s.apogee_error_m = flown.apogee_altitude_m - s.target_apogee_altitude_m;
  s.inclination_error_rad = flown.inclination_rad - s.target_inclination_rad;
  return s;
}

}  // namespace ascent
