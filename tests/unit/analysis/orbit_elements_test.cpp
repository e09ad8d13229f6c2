// Orbit elements from a state, against vis-viva computed by hand, and the report's Fig. 3
// relation. Reference values: the two-body formulas (energy v^2/2 - mu/r, h = r v cos(psi),
// e = sqrt(1 + 2 E h^2 / mu^2)), evaluated in the comments with the report's K and R. Tolerances
// are double-precision rounding of a few operations (1e-9 relative) unless stated.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/orbit_elements.h"

namespace ascent {
namespace {

constexpr double kMu = 3.986012e14;
constexpr double kRadius = 6378145.0;

TEST(OrbitElements, CircularSpeedGivesACircle) {
  const double r = kRadius + 185.2e3;
  const double v = std::sqrt(kMu / r);  // 7793.04 m/s, the reference page's circular speed
  EXPECT_NEAR(v, 7793.04, 0.01);
  const OrbitElements o = orbit_from_state(kMu, r, v, 0.0, kRadius);
  EXPECT_EQ(o.kind, OrbitKind::closed);
  EXPECT_NEAR(o.eccentricity, 0.0, 1e-7);
  EXPECT_NEAR(o.semi_major_axis_m, r, 1e-6 * r);
  EXPECT_NEAR(o.period_s, 2 * M_PI * std::sqrt(r * r * r / kMu), 1e-9 * o.period_s);
}

TEST(OrbitElements, ReportEastLaunchApogeeNear1063Nmi) {
  // Reference page: 8.246 km/s horizontal at 185.2 km puts the apogee near 1063 nmi.
  // By hand: E = 8245.84^2/2 - mu/6563345 = -26734 J/kg, a = mu/(2*26734) = 7.4549e6 m,
  // r_a = 2a - r_p = 8.3465e6 m, altitude 1.9684e6 m = 1062.7 nmi.
  const double r = kRadius + 185.2e3;
  const OrbitElements o = orbit_from_state(kMu, r, 8245.8407605, 0.0, kRadius);
  EXPECT_EQ(o.kind, OrbitKind::closed);
  EXPECT_NEAR(o.perigee_radius_m, r, 1e-6 * r);
  EXPECT_NEAR((o.apogee_radius_m - kRadius) / 1852.0, 1062.71, 0.01);
  EXPECT_NEAR(apogee_radius_from_perigee_speed(kMu, r, 8245.8407605), o.apogee_radius_m, 1e-6 * o.apogee_radius_m);
}

TEST(OrbitElements, AnyFlightPathAngle) {
  // Same energy and angular momentum from the apogee of that ellipse, reached climbing at psi:
  // a state at r with psi != 0 has h = r v cos(psi); choose v and psi and check both invariants.
  const double r = 7.0e6, v = 7600.0, psi = 0.1;
  const OrbitElements o = orbit_from_state(kMu, r, v, psi, kRadius);
  const double energy = v * v / 2 - kMu / r;
  EXPECT_NEAR(o.semi_major_axis_m, -kMu / (2 * energy), 1e-6);
  const double h = r * v * std::cos(psi);
  // r_p r_a = a^2 (1 - e^2) * ... = h^2 / mu * a: the product of apsides is p * a.
  EXPECT_NEAR(o.perigee_radius_m * o.apogee_radius_m, h * h / kMu * o.semi_major_axis_m, 1e-9 * r * r);
  EXPECT_LT(o.perigee_radius_m, r);
  EXPECT_GT(o.apogee_radius_m, r);
}

TEST(OrbitElements, SuborbitalAndEscapeSaidPlainly) {
  const double r = kRadius + 100e3;
  EXPECT_EQ(orbit_from_state(kMu, r, 3000.0, 0.5, kRadius).kind, OrbitKind::suborbital);
  const double escape = std::sqrt(2 * kMu / r);
  const OrbitElements e = orbit_from_state(kMu, r, escape * 1.01, 0.0, kRadius);
  EXPECT_EQ(e.kind, OrbitKind::escape);
  EXPECT_GT(e.eccentricity, 1.0);
  EXPECT_TRUE(std::isnan(e.apogee_radius_m));
  EXPECT_TRUE(std::isnan(e.period_s));
  EXPECT_TRUE(std::isnan(apogee_radius_from_perigee_speed(kMu, r, 7000.0)));  // below circular
}

// A vertical climb and a state at rest have no angular momentum: p = 0, e = 1, and the apogee
// is where the energy runs out. By hand, 2000 m/s straight up at 100 km: mu/r = 3.986012e14 /
// 6478145 = 6.15301e7 J/kg, r_a = mu / (mu/r - v^2/2) = 3.986012e14 / 5.95301e7 = 6.69579e6 m,
// 317.643 km up; at rest (the apex of a vertical flight) the apogee is the point itself.
TEST(Regression, ApogeeOfAPurelyRadialStateIsWhereItsEnergyRunsOut) {
  const double r = kRadius + 100e3;
  const OrbitElements climb = orbit_from_state(kMu, r, 2000.0, M_PI / 2.0, kRadius);
  EXPECT_EQ(climb.kind, OrbitKind::suborbital);
  EXPECT_NEAR(climb.apogee_radius_m - kRadius, 317642.5, 0.1);
  const OrbitElements at_rest = orbit_from_state(kMu, r, 0.0, M_PI / 2.0, kRadius);
  EXPECT_NEAR(at_rest.apogee_radius_m, r, 1e-9 * r);
  EXPECT_TRUE(std::isfinite(at_rest.period_s));
}

}  // namespace
}  // namespace ascent
