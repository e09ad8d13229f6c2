// The summary's injection (analysis/injection.h, solve/launch_site_injections.h) against hand
// computations and the report's Earth-rotation example.
// - Vis-viva and the angular momentum by hand: a = mu / (2 mu/r - v^2), h = r v cos(psi),
//   e = sqrt(1 - h^2 / (mu a)), r_p = a (1 - e), r_a = a (1 + e), T = 2 pi sqrt(a^3 / mu).
// - The inclination two ways: Eq. (26) (cos i = sin a cos L0, the spherical triangle of the
//   ground track, the equator and the meridian) and the angle between the orbit normal r x v and
//   the Earth's axis, r and v built in an Earth-centred frame at latitude L0 (the report's
//   flat-Earth correction takes the injection point at the launch latitude).
// - The report's example (reference page): L0 = 28.5 deg, v' = 7.833 km/s, y1 = 64 km, due east:
//   v = 8.24584 km/s, i = 28.5 deg; over the launch azimuths, the perigee falls below 100 nmi for
//   187.06 < a0 < 352.95 deg and below the surface for 194.91 < a0 < 345.10 deg, found here from
//   launch_site_injections' rows on a 0.01 deg grid. The bands are symmetric about 270 deg (the
//   speed depends on sin a0 only), and bisection of the same formulas puts the edges at 187.05997
//   / 352.94010 and 194.90911 / 345.09089 deg: the reference page's lower edges are the first rows
//   inside each band, its upper edges the first rows past it (352.95, 345.10). So the rows inside
//   run 187.06-352.94 and 194.91-345.09, asserted to half a grid step.
// Tolerances: 1e-9 relative for closed forms (a few roundings), 1e-12 rad for angles.
#include "analysis/injection.h"
#include "solve/launch_site_injections.h"

#include <cmath>

#include <gtest/gtest.h>

namespace ascent {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kMu = 3.986012e14;
constexpr double kRadius = 6378145.0;

InjectionSite cape(double y1_m) { return {28.5 * kDeg, y1_m, kMu, kRadius}; }

StateRecord final_state(double speed_m_s, double psi_rad, double altitude_m) {
  StateRecord s;
  s.time_s = 290.0;
  s.speed_m_s = speed_m_s;
  s.flight_path_angle_rad = psi_rad;
  s.altitude_m = altitude_m;
  return s;
}

TEST(Injection, ReportExampleDueEast) {
  const Injection i = injection_at(cape(64e3), final_state(7833.0, 0.0, 185.2e3), 90 * kDeg);
  EXPECT_NEAR(i.inertial_speed_m_s, 8245.84, 0.01);
  EXPECT_NEAR(i.inclination_rad, 28.5 * kDeg, 1e-12);
  EXPECT_NEAR(i.inertial_azimuth_rad, 90 * kDeg, 1e-12);
  EXPECT_EQ(i.orbit, OrbitKind::closed);
  EXPECT_NEAR(i.perigee_altitude_m, 185.2e3, 1e-6);
  EXPECT_NEAR(i.apogee_altitude_m / 1852.0, 1062.71, 0.01);  // vis-viva, the reference page's 1063 nmi
}

TEST(Injection, OrbitElementsAreVisVivaByHand) {
  // A climbing injection, north-east: v' = 7.6 km/s, psi = 0.05 rad at 200 km, a0 = 45 deg.
  const double a0 = 45 * kDeg, psi = 0.05, v = 7600.0, r = kRadius + 200e3;
  const Injection i = injection_at(cape(60e3), final_state(v, psi, 200e3), a0);
  // The inertial velocity by hand (Eq. 25 generalised): east, north, up.
  const double v0 = 7.292116e-5 * (kRadius + 60e3) * std::cos(28.5 * kDeg);
  const double east = v * std::cos(psi) * std::sin(a0) + v0, north = v * std::cos(psi) * std::cos(a0);
  const double up = v * std::sin(psi);
  const double speed = std::sqrt(east * east + north * north + up * up);
  const double gamma = std::atan2(up, std::hypot(east, north));
  EXPECT_NEAR(i.inertial_speed_m_s, speed, 1e-9 * speed);
  EXPECT_NEAR(i.inertial_flight_path_angle_rad, gamma, 1e-12);
  const double a = kMu / (2 * kMu / r - speed * speed);
  const double h = r * speed * std::cos(gamma);
  const double e = std::sqrt(1 - h * h / (kMu * a));
  EXPECT_NEAR(i.semi_major_axis_m, a, 1e-9 * a);
  EXPECT_NEAR(i.eccentricity, e, 1e-9);
  EXPECT_NEAR(i.perigee_altitude_m, a * (1 - e) - kRadius, 1e-9 * a);
  EXPECT_NEAR(i.apogee_altitude_m, a * (1 + e) - kRadius, 1e-9 * a);
  EXPECT_NEAR(i.period_s, 2 * M_PI * std::sqrt(a * a * a / kMu), 1e-9 * i.period_s);
  EXPECT_NEAR(i.rotation_speed_m_s, v0, 1e-9 * v0);
}

TEST(Injection, InclinationIsTheAngleOfTheOrbitNormalToTheAxis) {
  const double latitude = 28.5 * kDeg;
  for (double a0_deg : {10.0, 90.0, 135.0, 200.0, 300.0}) {
    const double a0 = a0_deg * kDeg, v = 7833.0, psi = 0.02;
    const Injection i = injection_at(cape(64e3), final_state(v, psi, 185.2e3), a0);
    // Earth-centred frame, z along the axis, the injection point at longitude 0, latitude L0.
    const double r[3] = {std::cos(latitude), 0.0, std::sin(latitude)};
    const double e_east[3] = {0.0, 1.0, 0.0};
    const double e_north[3] = {-std::sin(latitude), 0.0, std::cos(latitude)};
    const double speed = i.inertial_speed_m_s, g = i.inertial_flight_path_angle_rad, a = i.inertial_azimuth_rad;
    double vel[3];
    for (int k = 0; k < 3; ++k) {
      vel[k] = speed * (std::cos(g) * (std::sin(a) * e_east[k] + std::cos(a) * e_north[k]) + std::sin(g) * r[k]);
    }
    const double hx = r[1] * vel[2] - r[2] * vel[1], hy = r[2] * vel[0] - r[0] * vel[2], hz = r[0] * vel[1] - r[1] * vel[0];
    const double inclination = std::acos(hz / std::sqrt(hx * hx + hy * hy + hz * hz));
    EXPECT_NEAR(i.inclination_rad, inclination, 1e-12) << a0_deg;
    EXPECT_NEAR(std::cos(i.inclination_rad), std::sin(a) * std::cos(latitude), 1e-12) << a0_deg;  // Eq. (26)
  }
}

TEST(Injection, SuborbitalAndEscapeHaveNoPeriod) {
  const Injection sub = injection_at(cape(64e3), final_state(7833.0, 0.0, 185.2e3), 270 * kDeg);
  EXPECT_EQ(sub.orbit, OrbitKind::suborbital);
  EXPECT_LT(sub.perigee_altitude_m, 0.0);
  EXPECT_NEAR(sub.apogee_altitude_m, 185.2e3, 1e-6);  // the injection point is the apogee
  EXPECT_TRUE(std::isnan(sub.period_s));
  const Injection escape = injection_at(cape(64e3), final_state(11500.0, 0.0, 185.2e3), 90 * kDeg);
  EXPECT_EQ(escape.orbit, OrbitKind::escape);
  EXPECT_LT(escape.semi_major_axis_m, 0.0);
  EXPECT_TRUE(std::isnan(escape.apogee_altitude_m));
  EXPECT_TRUE(std::isnan(escape.period_s));
}

// The report's Fig. 8 bands, from a mission's launch site with an azimuth grid.
MissionSettings grid_mission() {
  MissionSettings m;
  m.stages.resize(4);
  LaunchSiteSettings site;
  site.latitude_rad = 28.5 * kDeg;
  site.azimuth_form = AzimuthForm::range;
  for (int k = 0; k <= 36000; ++k) site.azimuths_rad.push_back(k * 0.01 * kDeg);
  site.rotation_stage_index = 1;
  m.launch_site = site;
  return m;
}

Summary report_flight() {
  Summary s;
  s.stages.resize(4);
  s.stages[1].end.altitude_m = 64e3;  // y1, the end of the first coast
  s.final = final_state(7833.0, 0.0, 185.2e3);
  s.stages[3].end = *s.final;
  return s;
}

TEST(Injection, LaunchSiteRowsGiveTheReportsAzimuthBands) {
  const MissionSettings m = grid_mission();
  const std::vector<Injection> rows = launch_site_injections(m, report_flight());
  ASSERT_EQ(rows.size(), m.launch_site->azimuths_rad.size());
  EXPECT_NEAR(rows[9000].inertial_speed_m_s, 8245.84, 0.01);  // 90 deg
  double low_first = -1, low_last = -1, sub_first = -1, sub_last = -1;
  for (const Injection& i : rows) {
    const double a0 = i.launch_azimuth_rad / kDeg;
    if (i.perigee_altitude_m < 185.2e3 - 1e-3) {
      if (low_first < 0) low_first = a0;
      low_last = a0;
    }
    if (i.orbit == OrbitKind::suborbital) {
      if (sub_first < 0) sub_first = a0;
      sub_last = a0;
    }
  }
  EXPECT_NEAR(low_first, 187.06, 0.005);
  EXPECT_NEAR(low_last, 352.95 - 0.01, 0.005);  // the reference's 352.95 is the first row past the band
  EXPECT_NEAR(sub_first, 194.91, 0.005);
  EXPECT_NEAR(sub_last, 345.10 - 0.01, 0.005);  // likewise 345.10
  EXPECT_NEAR(low_first + low_last, 540.0, 0.005);  // symmetric about 270 deg
  EXPECT_NEAR(sub_first + sub_last, 540.0, 0.005);
}

TEST(Injection, NoneWithoutALaunchSiteOrAFinalFlight) {
  MissionSettings m = grid_mission();
  Summary failed = report_flight();
  failed.final.reset();
  EXPECT_TRUE(launch_site_injections(m, failed).empty());
  m.launch_site.reset();
  EXPECT_TRUE(launch_site_injections(m, report_flight()).empty());
}

}  // namespace
}  // namespace ascent

namespace ascent {
namespace {

// Eq. (25)-(26) take omega_E from environment.rotation_rate (interface.md, "Launch site,
// injection and orbit"): v0 = omega_E (R + y1) cos L0, so at rotation_rate 0 the inertial speed is
// the flight's own and at twice the report's rate v0 doubles.
TEST(Injection, TheMissionsRotationRateIsTheCorrections) {
  MissionSettings m = grid_mission();
  const double v0 = launch_site_injections(m, report_flight()).front().rotation_speed_m_s;
  EXPECT_NEAR(v0, 7.292116e-5 * (6378145.0 + 64e3) * std::cos(28.5 * M_PI / 180), 1e-9);
  m.environment.rotation_rate_rad_s = 2 * 7.292116e-5;
  EXPECT_NEAR(launch_site_injections(m, report_flight()).front().rotation_speed_m_s, 2 * v0, 1e-9);
  m.environment.rotation_rate_rad_s = 0.0;
  const Injection still = launch_site_injections(m, report_flight()).front();
  EXPECT_EQ(still.rotation_speed_m_s, 0.0);
  EXPECT_NEAR(still.inertial_speed_m_s, 7833.0, 1e-9);
}

}  // namespace
}  // namespace ascent
