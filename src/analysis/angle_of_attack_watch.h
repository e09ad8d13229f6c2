// Watches the final flight for angles of attack outside the range where the aerodynamic fits
// hold while the air is thick enough for them to matter. The report takes Eq. (7)-(8)'s
// alpha-dependence of drag and lift from Ehricke, "valid for moderate angles of attack (e.g.
// alpha < 10 deg)", and replaces sin alpha by alpha "at least while aerodynamic effects are
// important"; high up, where q is small, larger angles are harmless and expected (the report's
// runs 2-3 reach -14 and -22 deg above 100 km, at q below 1 Pa).
#pragma once

#include <string>
#include <vector>

#include "base/angle_of_attack_warning.h"

namespace ascent {

// |alpha| beyond this: outside the fits' range (the report's 10 deg).
constexpr double kFitAlphaLimit_rad = 10.0 * 3.14159265358979323846 / 180.0;
// q at or above this: aerodynamics matter. At 1 kPa the report's vehicle (S = 7.07 m^2) feels
// at most ~3.5 kN of drag and, at 20 deg, ~6 kN of lift against 0.98-2.9 MN of thrust: a few
// tenths of a percent of the forces, below the 1% the report claims for injection speed, so an
// error in the fits there cannot show. Runs 2-3 exceed 10 deg only below 0.6 Pa; their max q is
// about 44 kPa.
constexpr double kAerodynamicPressure_pa = 1000.0;

class AngleOfAttackWatch {
 public:
  // One mesh point of the flight. `aerodynamic`: the model puts a force on the vehicle (false for
  // aerodynamics: none, where no fit is used).
  void observe(const std::string& stage, double time_s, double alpha_rad, double dynamic_pressure_pa, bool aerodynamic);

  // One warning per episode: consecutive points observed in one stage (mesh points, or dopri5's
  // accepted steps and event points) beyond the limit with q at or above the threshold; it holds
  // the first point's time and the point of largest |alpha|.
  const std::vector<AngleOfAttackWarning>& warnings() const { return warnings_; }

 private:
  std::vector<AngleOfAttackWarning> warnings_;
  bool in_episode_ = false;
};

// "angle of attack -12.3 deg at t = 45 s in stage burn1 (q = 8.1 kPa; |alpha| above 10 deg from
// t = 40 s to 50 s): outside the range where the aerodynamic fits of Eq. (7)-(8) hold".
std::string describe(const AngleOfAttackWarning& warning);

}  // namespace ascent
