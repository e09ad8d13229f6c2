// The instantaneous impact point (analysis/impact_point.h) against hand-worked two-body arcs.
// References: an ellipse through radius R at true anomalies nu (climbing, 0 < nu < pi) and
// 2 pi - nu (falling) is symmetric about its apse line, so from the climbing crossing the impact
// is 2 pi - 2 nu further along the orbit, over the apogee, a period less twice the time from
// perigee to nu that Kepler's equation gives (computed in the test from the elements, not from
// the function's own steps); a non-rotating Earth keeps the ECI geometry, a rotating one moves the
// point west by omega times the flight time. Tolerances: 1e-12 rad on angles (a few roundings of
// atan2 and acos), 1e-9 s on times of flight of about 1000 s.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/impact_point.h"

namespace ascent {
namespace {

constexpr double kMu = 3.986012e14;
constexpr double kR = 6378145.0;

// A state on the equator at longitude 0, on the surface, climbing at 40 deg at 5 km/s due east.
struct Launch {
  Vec3 r{kR, 0.0, 0.0};
  Vec3 v{5000.0 * std::sin(40.0 * M_PI / 180.0), 5000.0 * std::cos(40.0 * M_PI / 180.0), 0.0};
};

TEST(ImpactPoint, ASymmetricArcComesDownTwiceItsHalfAngleAway) {
  const Launch l;
  // The elements by hand: h = |r x v|, p = h^2/mu, e from vis-viva; the crossing anomaly nu from
  // R = p / (1 + e cos nu).
  const double h = kR * 5000.0 * std::cos(40.0 * M_PI / 180.0);
  const double p = h * h / kMu;
  const double energy = 5000.0 * 5000.0 / 2.0 - kMu / kR;
  const double a = -kMu / (2.0 * energy);
  const double e = std::sqrt(1.0 - p / a);
  const double nu = std::acos((p / kR - 1.0) / e);
  const ImpactPoint ip = impact_point(kMu, kR, 0.0, 0.0, l.r, l.v);
  EXPECT_NEAR(ip.latitude_rad, 0.0, 1e-12);
  EXPECT_NEAR(ip.longitude_rad, 2.0 * M_PI - 2.0 * nu, 1e-12);
  const double n = std::sqrt(kMu / (a * a * a));
  const double E = 2.0 * std::atan(std::sqrt((1.0 - e) / (1.0 + e)) * std::tan(nu / 2.0));
  const double from_perigee_s = (E - e * std::sin(E)) / n;
  EXPECT_NEAR(ip.time_of_flight_s, 2.0 * M_PI / n - 2.0 * from_perigee_s, 1e-9);
}

TEST(ImpactPoint, TheTurningEarthMovesThePointWestByItsTurnDuringTheFlight) {
  const Launch l;
  const double omega = 7.292116e-5;
  const ImpactPoint still = impact_point(kMu, kR, 0.0, 0.0, l.r, l.v);
  const ImpactPoint turning = impact_point(kMu, kR, omega, 100.0, l.r, l.v);
  EXPECT_NEAR(turning.longitude_rad, still.longitude_rad - omega * (100.0 + still.time_of_flight_s), 1e-12);
  EXPECT_EQ(turning.time_of_flight_s, still.time_of_flight_s);
}

TEST(ImpactPoint, AnOrbitThatStaysUpHasNone) {
  const Vec3 r{kR + 200e3, 0.0, 0.0};
  const Vec3 v{0.0, std::sqrt(kMu / (kR + 200e3)), 0.0};  // circular at 200 km
  EXPECT_TRUE(std::isnan(impact_point(kMu, kR, 0.0, 0.0, r, v).latitude_rad));
}

TEST(ImpactPoint, OnThePadItIsThePad) {
  const double omega = 7.292116e-5;
  const Vec3 r{kR * std::cos(0.5), 0.0, kR * std::sin(0.5)};
  const Vec3 v{0.0, omega * kR * std::cos(0.5), 0.0};  // at rest in the turning frame
  const ImpactPoint ip = impact_point(kMu, kR, omega, 0.0, r, v);
  EXPECT_NEAR(ip.latitude_rad, 0.5, 1e-12);
  EXPECT_NEAR(ip.longitude_rad, 0.0, 1e-12);
  EXPECT_EQ(ip.time_of_flight_s, 0.0);
}

}  // namespace
}  // namespace ascent
