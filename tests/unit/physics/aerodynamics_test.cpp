// Aerodynamic coefficients against Mach number, Eq. (10)-(12) (rally6_coefficients).
//
// Where the reference values come from: computed by hand, in 40-digit arithmetic (mpmath), from
// the readings on /work/shared/reference/rally6-appendix-d.md (the listing's FORCES):
//   C_D0 = 0.25 + 0.3773 exp(-16.6426 (M-1.14)^2)   for M <= 0.88889
//        = 0.6273 - 30.902 |M-1.14|^3.5             for 0.88889 < M <= 1.28
//        = 0.17913 + 0.5318 / M                      for M > 1.28
//   dC_L/dalpha = 4.6 - 0.5 cos(pi M / 1.1),  C_DL = 1.822 - 0.298 cos(pi M / 1.086)   for M <= 1.5
//   dC_L/dalpha = 0.8 + 6 / M,                C_DL = -0.2818 + 3.2727 / M            for M > 1.5
// (the listing's `IF (XM.GT.x)` tests: each branch point belongs to the branch below it).
// Examples: M = 0: C_D0 = 0.25 + 0.3773 exp(-16.6426 * 1.2996) = 0.25 + 0.3773 * 4.04357e-10
// = 0.2500000001525639, dC_L/dalpha = 4.6 - 0.5 = 4.1, C_DL = 1.822 - 0.298 = 1.524.
// M = 10: C_D0 = 0.17913 + 0.05318 = 0.23231, dC_L/dalpha = 0.8 + 0.6 = 1.4,
// C_DL = -0.2818 + 0.32727 = 0.04547.
//
// Tolerances: each coefficient is a handful of double operations on O(1) numbers (exp of an
// argument up to ~22, a power 3.5, a cosine of an argument up to ~5): a few ulp, so 1e-14
// absolute. The branch-point jumps are differences of such values: asserted to 1e-12.
//
// Finding: the fit as printed is continuous at M = 0.88889 (jump -2.6e-6), but NOT at M = 1.28:
// 0.6273 - 30.902 * 0.14^3.5 = 0.59557258326226536 against 0.17913 + 0.5318/1.28 = 0.59459875,
// a jump of -9.738e-4 (-0.16 %). Text Eq. (10) and the listing print the same digits, so src is
// faithful to the report; the "continuous at both to ~3e-5" remark in aerodynamics.cpp and on the
// reference page holds only for 0.88889. The test asserts the jump the formulas give.

#include <gtest/gtest.h>

#include <cmath>

#include "physics/aerodynamics.h"

namespace {

using ascent::AeroCoefficients;
using ascent::rally6_coefficients;

constexpr double kAbs = 1e-14;

struct Hand {
  double mach, cd0, cdl, cl;
};

constexpr Hand kHand[] = {
    {0.0, 0.2500000001525639, 1.524, 4.1},
    {0.5, 0.25041322281286743, 1.7850270409823268, 4.5288425808633574},
    {0.88889, 0.3821081596851842, 2.0728540083141165, 5.0118391904457228},  // lower C_D0 branch
    {1.0, 0.59557258326226536, 2.1108255053790434, 5.0797464868072487},     // middle C_D0 branch
    {1.28, 0.59557258326226536, 2.074291045817763, 5.0353730385598886},     // middle C_D0 branch
    {1.5, 0.53366333333333333, 1.930642311860882, 4.8077075065009432},      // lower C_L, C_DL branch
    {3.0, 0.35639666666666667, 0.8091, 2.8},
    {10.0, 0.23231, 0.04547, 1.4},
    {25.0, 0.200402, -0.150892, 1.04},  // C_DL < 0 above M = 11.61: a property of the fit
};

TEST(PhysicsAerodynamics, HandValues) {
  for (const Hand& h : kHand) {
    SCOPED_TRACE(h.mach);
    const AeroCoefficients c = rally6_coefficients(h.mach);
    EXPECT_NEAR(c.zero_lift_drag, h.cd0, kAbs);
    EXPECT_NEAR(c.induced_drag, h.cdl, kAbs);
    EXPECT_NEAR(c.lift_slope_per_rad, h.cl, kAbs);
  }
}

double above(double m) { return std::nextafter(m, 2.0 * m); }

TEST(PhysicsAerodynamics, Cd0ContinuousAt0Point88889) {
  // Lower branch at 0.88889: 0.3821081596851842; middle branch there: 0.6273 - 30.902 *
  // 0.25111^3.5 = 0.38210556089975793; jump -2.598785426e-6, well inside the report's "continuous".
  const double at = rally6_coefficients(0.88889).zero_lift_drag;
  const double just_above = rally6_coefficients(above(0.88889)).zero_lift_drag;
  EXPECT_NEAR(at, 0.3821081596851842, kAbs);
  EXPECT_NEAR(just_above, 0.38210556089975793, 1e-13);  // one ulp of M moves it by < 1e-15
  EXPECT_NEAR(just_above - at, -2.598785426e-6, 1e-12);
  EXPECT_LT(std::fabs(just_above - at), 3e-5);
  // From below the lower branch approaches the same value: its slope there is
  // 0.3773 exp(-16.6426 a^2) * 2 * 16.6426 * 0.25111 = 1.10 per unit Mach, so 1e-9 below moves it 1.1e-9.
  EXPECT_NEAR(rally6_coefficients(0.88889 - 1e-9).zero_lift_drag, at - 1.104e-9, 1e-11);
}

TEST(PhysicsAerodynamics, Cd0At1Point28JumpsByTheFormulasNotBy3em5) {
  // Middle branch at 1.28: 0.6273 - 30.902 * 0.14^3.5 = 0.6273 - 30.902 * 1.0267108e-3
  // = 0.59557258326226536; upper branch: 0.17913 + 0.5318 / 1.28 = 0.17913 + 0.41546875
  // = 0.59459875. Jump -9.738332623e-4 (see the file comment: not the 3e-5 claimed).
  const double at = rally6_coefficients(1.28).zero_lift_drag;
  const double just_above = rally6_coefficients(above(1.28)).zero_lift_drag;
  EXPECT_NEAR(at, 0.59557258326226536, kAbs);
  EXPECT_NEAR(just_above, 0.59459875, 1e-13);
  EXPECT_NEAR(just_above - at, -9.738332623e-4, 1e-12);
}

TEST(PhysicsAerodynamics, LiftSlopeAndInducedDragJumpAt1Point5) {
  // dC_L/dalpha: 4.6 - 0.5 cos(pi 1.5 / 1.1) = 4.6 + 0.5 * 0.41541501 = 4.8077075065009432 at 1.5,
  // 0.8 + 6 / 1.5 = 4.8 just above: jump -0.0077075065009432128.
  // C_DL: 1.822 - 0.298 cos(pi 1.5 / 1.086) = 1.822 + 0.298 * 0.36457152 = 1.930642311860882 at 1.5,
  // -0.2818 + 3.2727 / 1.5 = 1.9 just above: jump -0.030642311860882005. (With the text's +0.2818
  // the jump would be +0.533: the listing's sign is the one that nearly joins.)
  const AeroCoefficients at = rally6_coefficients(1.5);
  const AeroCoefficients up = rally6_coefficients(above(1.5));
  EXPECT_NEAR(at.lift_slope_per_rad, 4.8077075065009432, kAbs);
  EXPECT_NEAR(up.lift_slope_per_rad, 4.8, 1e-13);
  EXPECT_NEAR(up.lift_slope_per_rad - at.lift_slope_per_rad, -0.0077075065009432128, 1e-12);
  EXPECT_NEAR(at.induced_drag, 1.930642311860882, kAbs);
  EXPECT_NEAR(up.induced_drag, 1.9, 1e-13);
  EXPECT_NEAR(up.induced_drag - at.induced_drag, -0.030642311860882005, 1e-12);
  // C_D0 has no branch at 1.5: continuous to the ulp of M.
  EXPECT_NEAR(up.zero_lift_drag, at.zero_lift_drag, 1e-14);
}

TEST(PhysicsAerodynamics, NoneModelIsAllZero) {
  ascent::EnvironmentSettings none, rally6;
  none.aerodynamics = ascent::AerodynamicsModel::none;
  for (double m : {0.0, 0.9, 2.0}) {
    const AeroCoefficients c = ascent::aero_coefficients(none, m);
    EXPECT_EQ(c.zero_lift_drag, 0.0);
    EXPECT_EQ(c.induced_drag, 0.0);
    EXPECT_EQ(c.lift_slope_per_rad, 0.0);
  }
  const AeroCoefficients r = ascent::aero_coefficients(rally6, 0.5);
  EXPECT_NEAR(r.zero_lift_drag, 0.25041322281286743, kAbs);
}

}  // namespace
