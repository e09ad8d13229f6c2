// AngleOfAttackWatch (analysis/angle_of_attack_watch.h): warn when |alpha| > 10 deg (the report's
// range for the Eq. 7-8 fits, after Ehricke) while q >= 1 kPa (where aerodynamics matter).
//
// The mesh points are made up to sit on either side of each limit; times, angles and pressures are
// compared with == because the watch only copies them.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/angle_of_attack_watch.h"

namespace {

using ascent::AngleOfAttackWatch;

const double kDeg = 3.14159265358979323846 / 180.0;

TEST(AngleOfAttackWatch, NeedsBothTheAngleAndThePressure) {
  AngleOfAttackWatch watch;
  watch.observe("burn1", 1.0, -10.0 * kDeg, 50000.0, true);  // at the limit: inside
  watch.observe("burn1", 2.0, -30.0 * kDeg, 999.0, true);    // thin air
  watch.observe("burn1", 3.0, -30.0 * kDeg, 50000.0, false); // no aerodynamic force at all
  EXPECT_TRUE(watch.warnings().empty());
}

TEST(AngleOfAttackWatch, OneWarningPerEpisodeWithItsLargestAngle) {
  AngleOfAttackWatch watch;
  watch.observe("burn1", 10.0, 5.0 * kDeg, 20000.0, true);
  watch.observe("burn1", 11.0, -11.0 * kDeg, 20000.0, true);
  watch.observe("burn1", 12.0, -15.0 * kDeg, 18000.0, true);
  watch.observe("burn1", 13.0, 12.0 * kDeg, 16000.0, true);
  watch.observe("burn1", 14.0, 2.0 * kDeg, 15000.0, true);     // ends the episode
  watch.observe("burn1", 15.0, 20.0 * kDeg, 15000.0, true);    // a second one
  watch.observe("coast1", 15.0, 20.0 * kDeg, 15000.0, true);   // a new stage: a third
  ASSERT_EQ(watch.warnings().size(), 3u);
  const ascent::AngleOfAttackWarning& first = watch.warnings()[0];
  EXPECT_EQ(first.stage, "burn1");
  EXPECT_EQ(first.start_time_s, 11.0);
  EXPECT_EQ(first.end_time_s, 13.0);
  EXPECT_EQ(first.time_s, 12.0);
  EXPECT_EQ(first.alpha_rad, -15.0 * kDeg);
  EXPECT_EQ(first.dynamic_pressure_pa, 18000.0);
  EXPECT_EQ(watch.warnings()[1].start_time_s, 15.0);
  EXPECT_EQ(watch.warnings()[2].stage, "coast1");
  EXPECT_EQ(describe(first),
            "angle of attack -15 deg at t = 12 s in stage burn1 (q = 18 kPa; |alpha| above 10 deg from t = 11 s to "
            "13 s): outside the range where the aerodynamic fits of Eq. (7)-(8) hold");
}

}  // namespace
