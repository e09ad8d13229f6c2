// The orbit through an ECI state (analysis/inertial_orbit.h). Reference values: states built by
// hand at points whose elements are known exactly (a circle, an ellipse at its perigee or at
// true anomaly 90 deg, the node on the x or y axis), the numbers worked out in each test's
// comments with the textbook two-body relations (vis-viva, h = r x v, e = (v x h)/mu - u, the
// node z x h); and one state built from given elements through the perifocal-to-ECI rotation,
// written out below. Tolerances: angles that come out of atan2 of exact zeros are compared
// exactly; the rest are a few roundings of ~1e-16 each, magnified at most by the orbit's
// geometry, so 1e-12 (relative for lengths and times, radians for angles) with room to spare.
#include "analysis/inertial_orbit.h"

#include <cmath>

#include <gtest/gtest.h>

#include "analysis/orbit_elements.h"

namespace ascent {
namespace {

constexpr double kMu = 3.986004418e14;  // m^3/s^2, WGS 84
constexpr double kRadius = 6378137.0;   // m
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

void expect_relative(double actual, double expected, double tolerance) {
  EXPECT_NEAR(actual, expected, tolerance * std::abs(expected)) << "expected " << expected;
}

// r = 7000 km on x, v = v_c = sqrt(mu/r) = 7546.053290107542 m/s along y (east at longitude 0).
// h = (0, 0, r v_c): i = atan2(0, h_z) = 0 exactly, so no node; e_vec = (r v_c^2/mu - 1, 0, 0),
// zero to rounding, so no perigee. a = 7000 km, perigee = apogee = 621.863 km above R,
// T = 2 pi sqrt(r^3/mu) = 5828.516637686015 s; azimuth atan2(v_east, v_north) = atan2(v_c, 0) = 90 deg.
TEST(InertialOrbit, EquatorialCircleHasNoNodePerigeeOrAnomaly) {
  const double vc = std::sqrt(kMu / 7.0e6);
  const Injection o = injection_from_eci(kMu, kRadius, {7.0e6, 0.0, 0.0}, {0.0, vc, 0.0});
  EXPECT_TRUE(o.flown);
  EXPECT_EQ(o.orbit, OrbitKind::closed);
  EXPECT_EQ(o.inclination_rad, 0.0);
  EXPECT_EQ(o.inertial_flight_path_angle_rad, 0.0);
  EXPECT_EQ(o.inertial_azimuth_rad, kPi / 2.0);
  expect_relative(o.inertial_speed_m_s, 7546.053290107542, 1e-15);
  EXPECT_LT(o.eccentricity, 1e-15);  // the vector form: rounding only, far below the 1e-9 rule
  expect_relative(o.semi_major_axis_m, 7.0e6, 1e-12);
  expect_relative(o.perigee_altitude_m, 621863.0, 1e-9);  // orbit_from_state's e ~1e-8 noise: 0.07 m
  expect_relative(o.period_s, 5828.516637686015, 1e-12);
  EXPECT_TRUE(std::isnan(o.raan_rad));
  EXPECT_TRUE(std::isnan(o.argument_of_perigee_rad));
  EXPECT_TRUE(std::isnan(o.true_anomaly_rad));
  EXPECT_TRUE(std::isnan(o.rotation_speed_m_s));  // the caller's
}

// Perigee 7000 km on +x, e = 0.1: a = r_p/(1 - e) = 7777.777777777778 km, p = a(1 - e^2) = 7700 km,
// apogee 8555.555555555556 km (2177.418555555556 km above R), T = 2 pi sqrt(a^3/mu) = 6826.43998343489 s.
// At true anomaly 90 deg: r = p on +y, v = sqrt(mu/p) (-1, e, 0), sqrt(mu/p) = 7194.879508571157 m/s.
// Equatorial (h on +z): no node, but the perigee exists and the true anomaly is the angle from it
// (+x) to r (+y) about h: 90 deg. Flight-path angle: tan(psi) = e sin(nu)/(1 + e cos(nu)) = 0.1.
// Azimuth at (0, p, 0): east = z x y = -x, north = z, v_east = +7194.88 m/s, so 90 deg.
TEST(InertialOrbit, EquatorialEllipseKeepsItsTrueAnomaly) {
  const double p = 7.7e6;
  const double w = std::sqrt(kMu / p);
  const Injection o = injection_from_eci(kMu, kRadius, {0.0, p, 0.0}, {-w, 0.1 * w, 0.0});
  EXPECT_EQ(o.orbit, OrbitKind::closed);
  EXPECT_EQ(o.inclination_rad, 0.0);
  EXPECT_NEAR(o.eccentricity, 0.1, 1e-15);
  expect_relative(o.semi_major_axis_m, 7777777.777777778, 1e-12);
  expect_relative(o.perigee_altitude_m, 621863.0, 1e-9);  // 7000 km - R: 1e-12 of r_p
  expect_relative(o.apogee_altitude_m, 2177418.555555556, 1e-11);
  expect_relative(o.period_s, 6826.43998343489, 1e-12);
  EXPECT_NEAR(o.inertial_flight_path_angle_rad, std::atan(0.1), 1e-15);
  EXPECT_NEAR(o.inertial_azimuth_rad, kPi / 2.0, 1e-15);
  EXPECT_TRUE(std::isnan(o.raan_rad));
  EXPECT_TRUE(std::isnan(o.argument_of_perigee_rad));
  EXPECT_NEAR(o.true_anomaly_rad, kPi / 2.0, 1e-12);
}

// r = 7000 km on +y, v = v_c along +z (north): h = r x v = (r v_c, 0, 0), cos i = 0, i = 90 deg
// exactly (atan2(|h|, 0)); node z x h = (0, r v_c, 0): raan 90 deg exactly. Circular: no perigee.
// Azimuth: north, 0 deg.
TEST(InertialOrbit, PolarCircle) {
  const double vc = std::sqrt(kMu / 7.0e6);
  const Injection o = injection_from_eci(kMu, kRadius, {0.0, 7.0e6, 0.0}, {0.0, 0.0, vc});
  EXPECT_EQ(o.inclination_rad, kPi / 2.0);
  EXPECT_EQ(o.raan_rad, kPi / 2.0);
  EXPECT_EQ(o.inertial_azimuth_rad, 0.0);
  EXPECT_LT(o.eccentricity, 1e-15);
  EXPECT_TRUE(std::isnan(o.argument_of_perigee_rad));
  EXPECT_TRUE(std::isnan(o.true_anomaly_rad));
}

// The null rule's threshold: |h| below 1e-9 of |r||v| is radial, above it the plane is kept.
// v at angle 1e-10 rad off r (h/(r v) = sin 1e-10) has none; at 1e-8 rad it has one, and its
// inclination is the plane's: r on x, v in the x-z plane, so h along -y and i = 90 deg.
TEST(InertialOrbit, NearlyRadialStateBelowTheThresholdHasNoPlane) {
  const Injection below = injection_from_eci(kMu, kRadius, {7.0e6, 0.0, 0.0}, {1000.0, 0.0, 1000.0 * 1e-10});
  EXPECT_TRUE(std::isnan(below.inclination_rad));
  EXPECT_TRUE(std::isnan(below.raan_rad));
  EXPECT_TRUE(std::isnan(below.argument_of_perigee_rad));
  EXPECT_TRUE(std::isnan(below.true_anomaly_rad));
  const Injection above = injection_from_eci(kMu, kRadius, {7.0e6, 0.0, 0.0}, {1000.0, 0.0, 1000.0 * 1e-8});
  EXPECT_NEAR(above.inclination_rad, kPi / 2.0, 1e-12);
}

// r = 7000 km on +x at perigee, v = v_p (0, -cos 30 deg, sin 30 deg), v_p = sqrt(mu (1 + e)/r_p)
// for e = 0.1: h = (0, -r v_z, r v_y) = r v_p (0, -1/2, -cos 30 deg), cos i = -cos 30 deg, i = 150 deg
// (retrograde). Node z x h = r v_p (1/2, 0, 0): raan 0, exactly (the y component is 0). At
// perigee e_vec points along r (+x), its y and z components exactly 0 (v x h has only an x
// component): argument of perigee 0 and true anomaly 0, exactly. Azimuth: v_east = v_y,
// v_north = v_z, atan2(-cos 30, sin 30) = -60 deg, so 300 deg.
TEST(InertialOrbit, RetrogradeEllipseAtPerigee) {
  const double vp = std::sqrt(kMu * 1.1 / 7.0e6);
  const Injection o =
      injection_from_eci(kMu, kRadius, {7.0e6, 0.0, 0.0}, {0.0, -vp * std::cos(30 * kDeg), vp * std::sin(30 * kDeg)});
  EXPECT_NEAR(o.inclination_rad, 150 * kDeg, 1e-15);
  EXPECT_EQ(o.raan_rad, 0.0);
  EXPECT_NEAR(o.eccentricity, 0.1, 1e-15);
  EXPECT_EQ(o.argument_of_perigee_rad, 0.0);
  EXPECT_EQ(o.true_anomaly_rad, 0.0);
  EXPECT_NEAR(o.inertial_azimuth_rad, 300 * kDeg, 1e-14);
  expect_relative(o.semi_major_axis_m, 7777777.777777778, 1e-12);
}

// r = 7000 km on +y, v = v_c (-cos i0, 0, sin i0), i0 = 51.6 deg: east at +y is z x y = -x, so the
// vehicle heads north-east. h = r v_c (sin i0, 0, cos i0): cos i = cos i0; node z x h =
// r v_c (0, sin i0, 0): raan 90 deg. Circular: the argument of perigee and true anomaly are null,
// the node is not. Azimuth atan2(v_east, v_north) = atan2(cos i0, sin i0) = 90 deg - i0 = 38.4 deg.
TEST(InertialOrbit, InclinedCircleHasANodeButNoPerigee) {
  const double vc = std::sqrt(kMu / 7.0e6);
  const double i0 = 51.6 * kDeg;
  const Injection o =
      injection_from_eci(kMu, kRadius, {0.0, 7.0e6, 0.0}, {-vc * std::cos(i0), 0.0, vc * std::sin(i0)});
  EXPECT_NEAR(o.inclination_rad, i0, 1e-15);
  EXPECT_EQ(o.raan_rad, kPi / 2.0);
  EXPECT_NEAR(o.inertial_azimuth_rad, 38.4 * kDeg, 1e-15);
  EXPECT_LT(o.eccentricity, 1e-15);
  EXPECT_TRUE(std::isnan(o.argument_of_perigee_rad));
  EXPECT_TRUE(std::isnan(o.true_anomaly_rad));
}

struct Elements {
  double a_m, e, i_rad, raan_rad, argp_rad, nu_rad;
};

// The state at given elements: in the perifocal frame (x to the perigee, z along h)
// r = p/(1 + e cos nu) (cos nu, sin nu, 0) and v = sqrt(mu/p) (-sin nu, e + cos nu, 0),
// p = a (1 - e^2); then to ECI by R = Rz(raan) Rx(i) Rz(argp), whose first two columns are
//   R11 = cO cw - sO sw ci   R12 = -cO sw - sO cw ci
//   R21 = sO cw + cO sw ci   R22 = -sO sw + cO cw ci
//   R31 = sw si              R32 = cw si
// (the third column multiplies the perifocal z, which is 0).
void state_from_elements(const Elements& k, Vec3& r, Vec3& v) {
  const double p = k.a_m * (1.0 - k.e * k.e);
  const double rn = p / (1.0 + k.e * std::cos(k.nu_rad));
  const double px = rn * std::cos(k.nu_rad), py = rn * std::sin(k.nu_rad);
  const double w = std::sqrt(kMu / p);
  const double qx = -w * std::sin(k.nu_rad), qy = w * (k.e + std::cos(k.nu_rad));
  const double cO = std::cos(k.raan_rad), sO = std::sin(k.raan_rad);
  const double cw = std::cos(k.argp_rad), sw = std::sin(k.argp_rad);
  const double ci = std::cos(k.i_rad), si = std::sin(k.i_rad);
  const double R11 = cO * cw - sO * sw * ci, R12 = -cO * sw - sO * cw * ci;
  const double R21 = sO * cw + cO * sw * ci, R22 = -sO * sw + cO * cw * ci;
  const double R31 = sw * si, R32 = cw * si;
  r = {R11 * px + R12 * py, R21 * px + R22 * py, R31 * px + R32 * py};
  v = {R11 * qx + R12 * qy, R21 * qx + R22 * qy, R31 * qx + R32 * qy};
}

// Every angle in a different quadrant, none at a wrap: the elements come back to 1e-12.
TEST(InertialOrbit, RecoversTheElementsItWasBuiltFrom) {
  const Elements k{8.0e6, 0.15, 63.4 * kDeg, 250.0 * kDeg, 110.0 * kDeg, 200.0 * kDeg};
  Vec3 r, v;
  state_from_elements(k, r, v);
  const Injection o = injection_from_eci(kMu, kRadius, r, v);
  EXPECT_EQ(o.orbit, OrbitKind::closed);  // perigee 6800 km, above R
  expect_relative(o.semi_major_axis_m, k.a_m, 1e-12);
  EXPECT_NEAR(o.eccentricity, k.e, 1e-12);
  EXPECT_NEAR(o.inclination_rad, k.i_rad, 1e-12);
  EXPECT_NEAR(o.raan_rad, k.raan_rad, 1e-12);
  EXPECT_NEAR(o.argument_of_perigee_rad, k.argp_rad, 1e-12);
  EXPECT_NEAR(o.true_anomaly_rad, k.nu_rad, 1e-12);
  expect_relative(o.perigee_altitude_m + kRadius, k.a_m * (1.0 - k.e), 1e-12);
  expect_relative(o.apogee_altitude_m + kRadius, k.a_m * (1.0 + k.e), 1e-12);
  expect_relative(o.period_s, 2.0 * kPi * std::sqrt(k.a_m * k.a_m * k.a_m / kMu), 1e-12);
}

// i = 1e-6 rad: cos i = 1 - 5e-13, so acos(h_z/|h|) would carry ~1e-10 rad of error (1e-4 of i);
// atan2(|h_xy|, h_z) keeps i to 1e-12 relative. raan and the argument of perigee exist (sin i >
// 1e-9) but the node direction is a difference of order i, so only ~1e-16/i = 1e-10 rad good.
TEST(InertialOrbit, SmallInclinationIsAccurate) {
  const Elements k{8.0e6, 0.15, 1e-6, 40.0 * kDeg, 30.0 * kDeg, 10.0 * kDeg};
  Vec3 r, v;
  state_from_elements(k, r, v);
  const Injection o = injection_from_eci(kMu, kRadius, r, v);
  expect_relative(o.inclination_rad, 1e-6, 1e-12);
  EXPECT_NEAR(o.raan_rad, k.raan_rad, 1e-9);
  EXPECT_NEAR(o.argument_of_perigee_rad, k.argp_rad, 1e-9);
  EXPECT_NEAR(o.true_anomaly_rad, k.nu_rad, 1e-12);
}

// Below sin i = 1e-9 the node is taken not to exist: i = 1e-10 rad.
TEST(InertialOrbit, NoNodeBelowTheThreshold) {
  const Elements k{8.0e6, 0.15, 1e-10, 40.0 * kDeg, 30.0 * kDeg, 10.0 * kDeg};
  Vec3 r, v;
  state_from_elements(k, r, v);
  const Injection o = injection_from_eci(kMu, kRadius, r, v);
  EXPECT_TRUE(std::isnan(o.raan_rad));
  EXPECT_TRUE(std::isnan(o.argument_of_perigee_rad));
  EXPECT_NEAR(o.true_anomaly_rad, k.nu_rad, 1e-12);  // from the perigee, which still exists
}

// A planar state (radius, speed, flight-path angle) put in the equatorial plane: r on +x, v =
// speed (sin psi, cos psi, 0). The size, shape and kind must be orbit_from_state's, which the
// planar model's injection uses, so that the two models report one orbit for one state.
TEST(InertialOrbit, AgreesWithThePlanarOrbitElements) {
  const double r = kRadius + 200e3, speed = 7900.0, psi = 0.05;
  const Injection o = injection_from_eci(kMu, kRadius, {r, 0.0, 0.0}, {speed * std::sin(psi), speed * std::cos(psi), 0.0});
  const OrbitElements planar = orbit_from_state(kMu, r, speed, psi, kRadius);
  // The same function, fed |r|, |v| and psi recovered from the vectors: equal to their rounding.
  EXPECT_EQ(o.orbit, planar.kind);
  expect_relative(o.semi_major_axis_m, planar.semi_major_axis_m, 1e-12);
  expect_relative(o.perigee_altitude_m + kRadius, planar.perigee_radius_m, 1e-12);
  expect_relative(o.period_s, planar.period_s, 1e-12);
  EXPECT_NEAR(o.eccentricity, planar.eccentricity, 1e-12);  // vector form vs sqrt(1 + 2 E h^2/mu^2)
  expect_relative(o.inertial_speed_m_s, speed, 1e-15);
  EXPECT_NEAR(o.inertial_flight_path_angle_rad, psi, 1e-15);
}

// Suborbital and escape states keep orbit_from_state's kinds, and the period is null unless closed.
TEST(InertialOrbit, SuborbitalAndEscape) {
  const double r = kRadius + 100e3;
  const Injection sub = injection_from_eci(kMu, kRadius, {r, 0.0, 0.0}, {0.0, 5000.0, 0.0});
  EXPECT_EQ(sub.orbit, OrbitKind::suborbital);
  EXPECT_TRUE(std::isnan(sub.period_s));
  const Injection esc = injection_from_eci(kMu, kRadius, {r, 0.0, 0.0}, {0.0, 12000.0, 0.0});
  EXPECT_EQ(esc.orbit, OrbitKind::escape);
  EXPECT_TRUE(std::isnan(esc.apogee_altitude_m));
  EXPECT_TRUE(std::isnan(esc.period_s));
  EXPECT_GT(esc.eccentricity, 1.0);
}

// A radial state has no orbit plane: the angles in it are null, not 0/0 garbage.
TEST(InertialOrbit, RadialStateHasNoPlane) {
  const Injection o = injection_from_eci(kMu, kRadius, {7.0e6, 0.0, 0.0}, {1000.0, 0.0, 0.0});
  EXPECT_EQ(o.inertial_flight_path_angle_rad, kPi / 2.0);
  EXPECT_TRUE(std::isnan(o.inertial_azimuth_rad));
  EXPECT_TRUE(std::isnan(o.inclination_rad));
  EXPECT_TRUE(std::isnan(o.raan_rad));
  EXPECT_TRUE(std::isnan(o.true_anomaly_rad));
}

}  // namespace
}  // namespace ascent
