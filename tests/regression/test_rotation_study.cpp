// How far off is Eq. (25)-(26)? (study/rotation_study.h, `ascent rotation-study`): the report's
// Problem 1 (missions/rally6/problem-1.yaml) with its converged tilt, flown planar and corrected
// after the fact, against the same tilt flown in 3-D over the rotating Earth.
//
// Where the references come from. At environment.rotation_rate = 0 the
// correction is exact (v0 = 0, and the planar flight is the 3-D one in the launch plane, the
// contract's "3-D flight over a rotating Earth"), so the two columns must agree with each other;
// with the real rate the point of the study is that they do not, and the test holds the difference
// to an independent 3-D reference's figures (below).
//
// Why the tolerances are what they are:
//  * rotation 0, flown with dopri5 at 1e-12 (the study's tolerance argument; the contract's condition for the two models
//    to agree to 1e-9 relative on the state and 1e-10 rad on psi), asserted at the contract's
//    bounds: inertial speed to 1e-9 relative (measured at most 1.5e-12), inertial flight-path angle
//    to 1e-10 rad (measured at most 7e-12), perigee and apogee to 1 mm (measured at most 6e-6 m
//    and 3.5e-5 m: the apogee of a near-circular orbit amplifies the state's error by ~1e3),
//    inclination to 1e-12 rad (measured below 7e-16: the flight stays in its plane to rounding).
//    Azimuths 0, 45, 90, 200 and 300 deg at 28.5 deg: north, east and west, polar and not. (This
//    test found that Eq. (25)-(26) took the report's omega_E whatever environment.rotation_rate
//    said: at rotation 0 the planar column was still corrected by 0.41 km/s due east.);
//  * the real rate (issue 23, and issue 25's weak test made tight): the study solves and flies
//    with dopri5 (at 1e-10), and an independent 3-D reference (issue 23: "an independent 3-D
//    reference agreed to 3e-9 on 26 unseen cases", its tilt re-solved and flown exactly) gave
//    90 deg: dv_I -0.131 km/s; 210 deg: dv_I -1.556 km/s, di -0.451 deg, v_I 6.668 km/s and a
//    perigee of -2874 km. Those figures are rounded to their last digit, so each is asserted to
//    half a unit of it (0.5 m/s, 0.0005 deg, 0.5 km), which holds the study to the reference's
//    printed precision. The study's own integration error is far below that: at 1e-12 instead of
//    1e-10 the same cells move by less than 1e-4 of those half-units (asserted too, at 1e-3 m/s,
//    1e-6 deg, 1e-3 km). Before issue 23 the study flew the mission's RK4 mesh, whose error put
//    210 deg at 5.536 km/s (dv -2.689 km/s, di -1.120 deg): each assertion below fails on that.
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
  const std::vector<double> azimuths = {rad(0), rad(45), rad(90), rad(200), rad(300)};
  const RotationStudy study = run_rotation_study(m, azimuths, 1e-12);  // the study flies dopri5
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
  const RotationStudy study = run_rotation_study(problem_1(), {rad(90), rad(210)});
  const RotationStudy finer = run_rotation_study(problem_1(), {rad(90), rad(210)}, 1e-12);
  ASSERT_EQ(study.rows.size(), 2u);
  ASSERT_EQ(finer.rows.size(), 2u);
  for (const RotationStudy* s : {&study, &finer}) {
    for (const RotationStudyRow& row : s->rows) ASSERT_TRUE(row.flown) << row.flown_status;
  }
  const auto dv_m_s = [](const RotationStudyRow& row) {
    return row.flown->inertial_speed_m_s - row.planar.inertial_speed_m_s;
  };
  const auto di_deg = [](const RotationStudyRow& row) {
    return (row.flown->inclination_rad - row.planar.inclination_rad) * 180.0 / kPi;
  };
  const RotationStudyRow& east = study.rows[0];
  const RotationStudyRow& south_west = study.rows[1];
  std::printf("90 deg: dv %.4f m/s; 210 deg: dv %.4f m/s, di %.6f deg, v_I %.4f m/s, perigee %.4f km\n",
              dv_m_s(east), dv_m_s(south_west), di_deg(south_west), south_west.flown->inertial_speed_m_s,
              south_west.flown->perigee_altitude_m / 1000.0);
  EXPECT_NEAR(dv_m_s(east), -131.0, 0.5);
  EXPECT_NEAR(dv_m_s(south_west), -1556.0, 0.5);
  EXPECT_NEAR(di_deg(south_west), -0.451, 0.0005);
  EXPECT_NEAR(south_west.flown->inertial_speed_m_s, 6668.0, 0.5);
  EXPECT_NEAR(south_west.flown->perigee_altitude_m / 1000.0, -2874.0, 0.5);
  for (std::size_t k = 0; k < 2; ++k) {
    SCOPED_TRACE(k);
    EXPECT_NEAR(dv_m_s(study.rows[k]), dv_m_s(finer.rows[k]), 1e-3);
    EXPECT_NEAR(di_deg(study.rows[k]), di_deg(finer.rows[k]), 1e-6);
    EXPECT_NEAR(study.rows[k].flown->perigee_altitude_m, finer.rows[k].flown->perigee_altitude_m, 1.0);
  }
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
