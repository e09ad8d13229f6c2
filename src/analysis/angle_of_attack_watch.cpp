#include "analysis/angle_of_attack_watch.h"

#include <cmath>

#include <fmt/format.h>

namespace ascent {

void AngleOfAttackWatch::observe(const std::string& stage, double time_s, double alpha_rad, double dynamic_pressure_pa,
                                 bool aerodynamic) {
  const bool outside = aerodynamic && std::fabs(alpha_rad) > kFitAlphaLimit_rad &&
                       dynamic_pressure_pa >= kAerodynamicPressure_pa;
  if (!outside) {
    in_episode_ = false;
    return;
  }
  if (!in_episode_ || warnings_.back().stage != stage) {
    AngleOfAttackWarning& episode = warnings_.emplace_back();
    episode.stage = stage;
    episode.start_time_s = episode.end_time_s = episode.time_s = time_s;
    episode.alpha_rad = alpha_rad;
    episode.dynamic_pressure_pa = dynamic_pressure_pa;
    in_episode_ = true;
    return;
  }
  AngleOfAttackWarning& episode = warnings_.back();
  episode.end_time_s = time_s;
  if (std::fabs(alpha_rad) > std::fabs(episode.alpha_rad)) {
    episode.alpha_rad = alpha_rad;
    episode.dynamic_pressure_pa = dynamic_pressure_pa;
    episode.time_s = time_s;
  }
}

std::string describe(const AngleOfAttackWarning& warning) {
  constexpr double kDegrees = 180.0 / 3.14159265358979323846;
  return fmt::format(
      "angle of attack {:.3g} deg at t = {:.6g} s in stage {} (q = {:.3g} kPa; |alpha| above {:.3g} deg from t = {:.6g} s "
      "to {:.6g} s): outside the range where the aerodynamic fits of Eq. (7)-(8) hold",
      warning.alpha_rad * kDegrees, warning.time_s, warning.stage, warning.dynamic_pressure_pa / 1000.0,
      kFitAlphaLimit_rad * kDegrees, warning.start_time_s, warning.end_time_s);
}

}  // namespace ascent
