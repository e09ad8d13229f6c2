// How far off is Eq. (25)-(26)? (study/rotation_study.h, `ascent rotation-study`): the report's
// Problem 1 (missions/rally6/problem-1.yaml) with its converged tilt, flown planar and corrected
// after the fact, against the same tilt flown in 3-D over the rotating Earth.
//
// Where the references come from: no stored numbers. At environment.rotation_rate = 0 the
// correction is exact (v0 = 0, and the planar flight is the 3-D one in the launch plane, the
// contract's "3-D flight over a rotating Earth"), so the two columns must agree with each other;
// with the real rate the point of the study is that they do not, so the test asserts only the
// size of the difference due east.
//
// Why the tolerances are what they are:
//  * rotation 0, flown with dopri5 at 1e-12 (set here; the contract's condition for the two models
//    to agree to 1e-9 relative on the state and 1e-10 rad on psi), asserted at the contract's
//    bounds: inertial speed to 1e-9 relative (measured at most 1.5e-12), inertial flight-path angle
//    to 1e-10 rad (measured at most 7e-12), perigee and apogee to 1 mm (measured at most 6e-6 m
//    and 3.5e-5 m: the apogee of a near-circular orbit amplifies the state's error by ~1e3),
//    inclination to 1e-12 rad (measured below 7e-16: the flight stays in its plane to rounding).
//    Azimuths 0, 45, 90, 200 and 300 deg at 28.5 deg: north, east and west, polar and not. (This
//    test found that Eq. (25)-(26) took the report's omega_E whatever environment.rotation_rate
//    said: at rotation 0 the planar column was still corrected by 0.41 km/s due east.);
//  * the real rate, the mission's own RK4 mesh, due east: the flown inertial speed differs from
//    the Eq. (25)-(26) one by more than 1 m/s (measured -137.6 m/s, 1.6 %: Coriolis and
//    centrifugal terms act during the whole ascent, not just v0 added at the end) and by less than 5 % (the
//    same rocket, the same tilt: the correction is of the right size).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "loader/load_mission.h"
#include "study/rotation_study.h"

namespace ascent {
namespace {

constexpr double kPi = 3.14159265358979323846;
double rad(double deg) { return deg * kPi / 180.0; }

MissionSettings problem_1() {
  MissionSettings m = load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/missions/rally6/problem-1.yaml");
  LaunchSiteSettings site;  // Problem 1 has none: the report's 28.5 deg, as `ascent rotation-study` sets it
  site.latitude_rad = rad(28.5);
  m.launch_site = site;
  return m;
}

TEST(RotationStudy, WithoutRotationTheCorrectionIsTheFlight) {
  MissionSettings m = problem_1();
  m.environment.rotation_rate_rad_s = 0.0;
  m.integrator.method = IntegratorMethod::dopri5;
  m.integrator.tolerance = 1e-12;
  const std::vector<double> azimuths = {rad(0), rad(45), rad(90), rad(200), rad(300)};
  const RotationStudy study = run_rotation_study(m, azimuths);
  ASSERT_EQ(study.rows.size(), azimuths.size());
  for (const RotationStudyRow& row : study.rows) {
    SCOPED_TRACE(row.azimuth_rad * 180.0 / kPi);
    ASSERT_TRUE(row.flown) << row.flown_status;
    const Injection& p = row.planar;
    const Injection& f = *row.flown;
    std::printf("azimuth %g deg: dv/v %.3g, dpsi %.3g rad, dperigee %.3g m, dapogee %.3g m, di %.3g rad\n",
                row.azimuth_rad * 180.0 / kPi, (f.inertial_speed_m_s - p.inertial_speed_m_s) / p.inertial_speed_m_s,
                f.inertial_flight_path_angle_rad - p.inertial_flight_path_angle_rad,
                f.perigee_altitude_m - p.perigee_altitude_m, f.apogee_altitude_m - p.apogee_altitude_m,
                f.inclination_rad - p.inclination_rad);
    EXPECT_NEAR(f.inertial_speed_m_s, p.inertial_speed_m_s, 1e-9 * p.inertial_speed_m_s);
    EXPECT_NEAR(f.inertial_flight_path_angle_rad, p.inertial_flight_path_angle_rad, 1e-10);
    EXPECT_NEAR(f.perigee_altitude_m, p.perigee_altitude_m, 1e-3);
    EXPECT_NEAR(f.apogee_altitude_m, p.apogee_altitude_m, 1e-3);
    EXPECT_NEAR(f.inclination_rad, p.inclination_rad, 1e-12);
  }
}

TEST(RotationStudy, DueEastTheFlownSpeedIsNotTheCorrectedOne) {
  const RotationStudy study = run_rotation_study(problem_1(), {rad(90)});
  ASSERT_EQ(study.rows.size(), 1u);
  const RotationStudyRow& east = study.rows.front();
  ASSERT_TRUE(east.flown) << east.flown_status;
  const double planar = east.planar.inertial_speed_m_s;
  const double flown = east.flown->inertial_speed_m_s;
  std::printf("due east: planar %.6f km/s, flown %.6f km/s, delta %.3f m/s\n", planar / 1000, flown / 1000,
              flown - planar);
  EXPECT_GT(std::abs(flown - planar), 1.0);
  EXPECT_LT(std::abs(flown - planar), 0.05 * planar);
}

TEST(RotationStudy, TheCsvHasTheContractsHeaderAndARowPerAzimuth) {
  const RotationStudy study = run_rotation_study(problem_1(), {rad(90), rad(270)});
  const std::string csv = rotation_study_csv(study.rows);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "azimuth_deg,planar_inertial_speed_km_s,flown_inertial_speed_km_s,delta_inertial_speed_km_s,"
            "planar_inertial_flight_path_angle_deg,flown_inertial_flight_path_angle_deg,"
            "delta_inertial_flight_path_angle_deg,planar_perigee_altitude_km,flown_perigee_altitude_km,"
            "delta_perigee_altitude_km,planar_apogee_altitude_km,flown_apogee_altitude_km,delta_apogee_altitude_km,"
            "planar_inclination_deg,flown_inclination_deg,delta_inclination_deg,flown_status");
  std::size_t lines = 0;
  for (char c : csv) lines += c == '\n';
  EXPECT_EQ(lines, 3u);
  EXPECT_EQ(csv.find("\n90,"), csv.find('\n'));
}

}  // namespace
}  // namespace ascent
