// The conic state extrapolation UPFG's Block 7 uses (guidance/conic_extrapolation.h), against
// Kepler's problem solved by hand.
//
// Reference values: an ellipse started at perigee, r0 = r_p x, v0 = v_p y, has after dt the mean
// anomaly M = n dt (n = sqrt(mu / a^3)); Kepler's equation E - e sin E = M solved by Newton in
// the test, the position is (a (cos E - e), a sqrt(1 - e^2) sin E) and the velocity
// sqrt(mu a)/r (-sin E, sqrt(1 - e^2) cos E) (Bate, Mueller & White, Sec. 4.2). A hyperbola is
// checked by its invariants (energy and angular momentum), and a backwards step by returning.
//
// Tolerances: the universal-variable iteration stops at a relative step of 1e-12 in x, and
// f, g cost a few roundings of numbers of size r ~ 7e6 m: 1e-5 m and 1e-8 m/s leave a margin of
// ~100 over the errors seen (~1e-7 m).
#include <gtest/gtest.h>

#include <cmath>

#include "guidance/conic_extrapolation.h"

namespace ascent {
namespace {

constexpr double mu = 3.986012e14;

TEST(ConicExtrapolation, EllipseFromPerigeeMatchesKeplersEquation) {
  const double rp = 6578145.0, ra = 7378145.0;
  const double a = 0.5 * (rp + ra), e = (ra - rp) / (ra + rp);
  const double vp = std::sqrt(mu * (2.0 / rp - 1.0 / a));
  for (const double dt : {10.0, 600.0, 2500.0, 7000.0}) {
    const double M = std::sqrt(mu / (a * a * a)) * dt;
    double E = M;
    for (int i = 0; i < 50; ++i) E -= (E - e * std::sin(E) - M) / (1.0 - e * std::cos(E));
    const double r = a * (1.0 - e * std::cos(E));
    const auto s = propagate_conic(mu, {rp, 0, 0}, {0, vp, 0}, dt);
    ASSERT_TRUE(s.has_value());
    EXPECT_NEAR(s->position_m.x, a * (std::cos(E) - e), 1e-5) << dt;
    EXPECT_NEAR(s->position_m.y, a * std::sqrt(1 - e * e) * std::sin(E), 1e-5) << dt;
    EXPECT_NEAR(s->position_m.z, 0.0, 1e-9);
    EXPECT_NEAR(s->velocity_m_s.x, -std::sqrt(mu * a) / r * std::sin(E), 1e-8) << dt;
    EXPECT_NEAR(s->velocity_m_s.y, std::sqrt(mu * a) / r * std::sqrt(1 - e * e) * std::cos(E), 1e-8) << dt;
  }
}

TEST(ConicExtrapolation, HyperbolaKeepsEnergyAndAngularMomentum) {
  const Vec3 r0{7.0e6, 1.0e6, -5.0e5}, v0{-2000.0, 11000.0, 3000.0};
  const auto s = propagate_conic(mu, r0, v0, 3000.0);
  ASSERT_TRUE(s.has_value());
  const auto energy = [](const Vec3& r, const Vec3& v) { return 0.5 * dot(v, v) - mu / norm(r); };
  EXPECT_GT(energy(r0, v0), 0.0);
  EXPECT_NEAR(energy(s->position_m, s->velocity_m_s), energy(r0, v0), 1e-6);
  const Vec3 h0 = cross(r0, v0), h1 = cross(s->position_m, s->velocity_m_s);
  EXPECT_NEAR(norm(h1 - h0) / norm(h0), 0.0, 1e-13);
}

TEST(ConicExtrapolation, BackwardsReturnsToTheStart) {
  const Vec3 r0{6.6e6, 0.0, 1.0e6}, v0{100.0, 7600.0, 500.0};
  const auto forth = propagate_conic(mu, r0, v0, 1234.5);
  ASSERT_TRUE(forth.has_value());
  const auto back = propagate_conic(mu, forth->position_m, forth->velocity_m_s, -1234.5);
  ASSERT_TRUE(back.has_value());
  EXPECT_NEAR(norm(back->position_m - r0), 0.0, 1e-5);
  EXPECT_NEAR(norm(back->velocity_m_s - v0), 0.0, 1e-8);
}

TEST(ConicExtrapolation, StumpffSeriesJoinsTheClosedForms) {
  // At |z| = 1e-6 the series and the closed forms must agree to rounding of the closed form
  // (its cancellation 1 - cos sqrt z loses ~7 digits: 1e-9).
  for (const double z : {1.0000001e-6, -1.0000001e-6}) {
    EXPECT_NEAR(stumpff_c(z), 0.5 - z / 24.0, 1e-9);
    EXPECT_NEAR(stumpff_s(z), 1.0 / 6.0 - z / 120.0, 1e-9);
  }
}

}  // namespace
}  // namespace ascent
