// The sweep's random draws (sweep/draws.h): SplitMix64 seeded from (S, case, column), Box-Muller.
// Reference values:
//  * SplitMix64's published outputs: state 0 gives 0xE220A8397B1DCDAF first; state 1234567 gives
//    6457827717110365317, 3203168211198807973, 9817491932198370423 (Vigna's splitmix64.c).
//  * The keys, uniforms and normals below were computed from the rule written in draws.h (and the
//    README) by an independent Python implementation (integers modulo 2^64, math.log/cos/sqrt).
//  * The moments: 200000 standard normals have a sample mean within 5 / sqrt(n) = 0.011 of 0 and a
//    variance within 5 sqrt(2/n) = 0.016 of 1 (five standard errors; the draws are fixed by the seed,
//    so the test cannot flake).
// Tolerances: == for integers and uniforms (pure integer and exact arithmetic); 4 ulp
// (EXPECT_DOUBLE_EQ) for the normals, whose log and cos come from the C library.
#include <gtest/gtest.h>

#include <cmath>

#include "sweep/draws.h"

namespace {

using namespace ascent::sweep;

TEST(Draws, SplitMix64MatchesItsPublishedOutputs) {
  EXPECT_EQ(splitmix64_mix(0), 0xE220A8397B1DCDAFULL);
  std::uint64_t state = 1234567;
  const std::uint64_t expected[] = {6457827717110365317ULL, 3203168211198807973ULL, 9817491932198370423ULL};
  for (std::uint64_t value : expected) {
    EXPECT_EQ(splitmix64_mix(state), value);
    state += kGoldenGamma;
  }
}

TEST(Draws, FollowTheDocumentedSeedingRule) {
  EXPECT_EQ(draw_key(0, 1, 1), 0x465391958fc61f13ULL);
  EXPECT_EQ(draw_key(42, 7, 2), 0x3da80056e267a8e6ULL);
  EXPECT_EQ(draw_key(~0ULL, 1000000000, 3), 0xff6ad72170b1094fULL);
  EXPECT_EQ(uniform_draw(0, 1, 1), 0.9790978530853444);
  EXPECT_EQ(uniform_draw(42, 7, 2), 0.8991313196505997);
  EXPECT_DOUBLE_EQ(normal_draw(0, 1, 1), -0.03203628916835872);
  EXPECT_DOUBLE_EQ(normal_draw(42, 7, 2), 0.38542730127976016);
  EXPECT_DOUBLE_EQ(normal_draw(~0ULL, 1000000000, 3), -0.295951206886069);
}

TEST(Draws, DependOnSeedCaseAndColumnAlone) {
  // The same triple gives the same draw whenever it is asked for; changing any one changes it.
  EXPECT_EQ(normal_draw(5, 10, 1), normal_draw(5, 10, 1));
  EXPECT_NE(normal_draw(5, 10, 1), normal_draw(6, 10, 1));
  EXPECT_NE(normal_draw(5, 10, 1), normal_draw(5, 11, 1));
  EXPECT_NE(normal_draw(5, 10, 1), normal_draw(5, 10, 2));
}

TEST(Draws, NormalsHaveUnitMomentsAndUniformsStayInTheInterval) {
  const int n = 200000;
  double sum = 0.0, sum_squares = 0.0;
  for (int c = 1; c <= n; ++c) {
    const double z = normal_draw(2024, static_cast<std::uint64_t>(c), 1);
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    sum_squares += z * z;
    const double u = uniform_draw(2024, static_cast<std::uint64_t>(c), 2);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(sum_squares / n - mean * mean, 1.0, 5.0 * std::sqrt(2.0 / n));
}

}  // namespace
