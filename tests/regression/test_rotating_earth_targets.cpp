// Targets, goals and outputs of the 3-D model (flight: rotating_earth) on the report's vehicle,
// against the planar solve of the same mission (missions/rally6/problem-1.yaml and
// fig7-two-goals.yaml, the report's Appendix D):
//  * with the Earth's rotation 0 the 3-D flight is the planar one in the launch plane, so the
//    secant target converges to the planar amplitude. Flown with dopri5 at 1e-12: on the report's
//    RK4 mesh (h = 3 s) the two models' truncation errors differ (RK4 in v, psi, y, x against RK4
//    in r, v), by 1.5e-3 of the amplitude; converged, they agree to the target's own tolerance;
//  * over the rotating Earth the same target converges to another amplitude (the pad's 408 m/s and
//    the Coriolis term change the ascent): with dopri5 at 1e-12 to the amplitude that the
//    independent re-flight (scripts/check/reflight.py, the contract's equations under scipy's
//    DOP853, not src/physics) needs for psi = 0, found by a secant over its flights:
//      ascent solve missions/rotating-earth/cape-canaveral-due-east.yaml --out cape
//      (its mission-resolved.yaml with `method: dopri5`, `tolerance: 1e-12`: cape-dp.yaml)
//      scripts/check/reflight_tilt_target.py cape-dp.yaml burn1 -0.009 -0.0091
//    gives -0.009008312275183243 rad/s (final psi 4e-11 rad). psi moves by 86 rad per rad/s of
//    amplitude and the two integrations agree on psi to 6e-11 rad (cli.reflight), so the two
//    amplitudes should agree to about 1e-12 rad/s (measured with the CLI: 1.7e-13); asserted 1e-11;
//  * an orbit goal (the flown perigee) is reached by Newton's method on both tilts, and the
//    inclination of a due-east launch comes out within a degree of the latitude (28.5 deg): the
//    pad's eastward speed and the ascent's own drift tilt it by less than that.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "loader/load_mission.h"
#include "solve/solve_mission.h"

namespace ascent {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kReflightAmplitudeRadS = -0.009008312275183243;  // reflight_tilt_target.py, above

MissionSettings rally6(const std::string& name) {
  return load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/missions/rally6/" + name + ".yaml");
}

MissionSettings in_3d(MissionSettings m, double rotation_rate_rad_s) {
  m.flight.model = FlightModel::rotating_earth;
  m.environment.rotation_rate_rad_s = rotation_rate_rad_s;
  LaunchSiteSettings site;
  site.latitude_rad = 28.5 * kDeg;
  site.longitude_rad = -80.6 * kDeg;
  site.azimuths_rad = {90.0 * kDeg};
  m.launch_site = site;
  return m;
}

TEST(RotatingEarthTargets, WithoutRotationTheTiltConvergesToThePlanarOne) {
  MissionSettings planar = rally6("problem-1");
  planar.integrator.method = IntegratorMethod::dopri5;
  planar.integrator.tolerance = 1e-12;
  planar.targets[0].vary[0].tolerance = 1e-12;
  const Summary a = solve_mission(planar);
  const Summary b = solve_mission(in_3d(planar, 0.0));
  ASSERT_TRUE(a.ok()) << a.reason;
  ASSERT_TRUE(b.ok()) << b.reason;
  EXPECT_NEAR(b.targets[0].values[0], a.targets[0].values[0], 1e-9);
  EXPECT_NEAR(b.final->speed_m_s, a.final->speed_m_s, 1e-9 * a.final->speed_m_s);
  EXPECT_NEAR(b.final->range_m, a.final->range_m, 1e-9 * a.final->range_m);
}

TEST(RotatingEarthTargets, OverTheTurningEarthTheTargetConvergesElsewhere) {
  MissionSettings planar = rally6("problem-1");
  planar.integrator.method = IntegratorMethod::dopri5;
  planar.integrator.tolerance = 1e-12;
  planar.targets[0].vary[0].tolerance = 1e-12;
  const Summary a = solve_mission(planar);
  const Summary b = solve_mission(in_3d(planar, 7.292116e-5));
  ASSERT_TRUE(a.ok()) << a.reason;
  ASSERT_TRUE(b.ok()) << b.reason;
  EXPECT_LE(std::fabs(b.final->flight_path_angle_rad), 1e-6);
  // The amplitude the independent re-flight needs (see the top of the file).
  EXPECT_NEAR(b.targets[0].values[0], kReflightAmplitudeRadS, 1e-11);
  // The planar solve needs -8.068e-3 (Appendix D): the turning Earth moves the answer by 9.4e-4,
  // eight orders of magnitude beyond the agreement above.
  EXPECT_GT(std::fabs(a.targets[0].values[0] - kReflightAmplitudeRadS), 9e-4);
  ASSERT_EQ(b.injections.size(), 1u);
  EXPECT_TRUE(b.injections[0].flown);
}

TEST(RotatingEarthTargets, TheFlownPerigeeIsAGoalNewtonReaches) {
  MissionSettings m = in_3d(rally6("fig7-two-goals"), 7.292116e-5);
  m.targets[0].goals[1].kind = GoalKind::perigee_altitude;  // altitude -> perigee altitude, 185.2 km
  m.targets[0].goals[1].tolerance = 1.0;
  const Summary s = solve_mission(m);
  ASSERT_TRUE(s.ok()) << s.reason;
  ASSERT_EQ(s.injections.size(), 1u);
  EXPECT_NEAR(s.injections[0].perigee_altitude_m, 185200.0, 1.0);
  EXPECT_NEAR(s.injections[0].inclination_rad, 28.5 * kDeg, 1.0 * kDeg);
  EXPECT_LE(std::fabs(s.final->flight_path_angle_rad), 1e-6);
}

}  // namespace
}  // namespace ascent
