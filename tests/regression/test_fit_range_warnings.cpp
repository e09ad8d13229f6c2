// The angle-of-attack warning on the report's vehicle (solve_mission -> Summary::
// angle_of_attack_warnings; limits in analysis/angle_of_attack_watch.h).
//
// Reference: Appendix D's runs 2 and 3 tilt the second burn to -14 and -22 deg, above 100 km where
// q is below 1 Pa (measured 0.56 Pa at most where |alpha| > 10 deg, against a max q of ~44 kPa):
// the report flies them as valid, so they must not warn. Run 1 stays within 3 deg. A first-burn
// tilt of C = -0.05 rad/s over 25 s from t = 10 s peaks at C td / 4 = -0.3125 rad = -17.9 deg at
// t = 22.5 s, low and slow (q of several kPa): that must warn, in burn1, with its largest angle
// between 10 deg and 17.9 deg (the mesh of 3 s steps need not hit the peak) and q above 1 kPa.
// The same flight with constant or tabulated aerodynamics has no fits to leave: no warning.
#include <gtest/gtest.h>

#include "report_vehicle.h"
#include "solve/solve_mission.h"

namespace ascent::testing {
namespace {

TEST(FitRangeWarnings, ReportRunsDoNotWarn) {
  const MissionSettings run1 = report_mission(TiltSettings{-8.0676834e-3, 10, 25}, std::nullopt);
  const MissionSettings run2 = report_mission(TiltSettings{-0.006, 10, 25}, TiltSettings{-7.03464427e-3, 5, 140});
  const MissionSettings run3 = report_mission(TiltSettings{-0.005, 10, 25}, TiltSettings{-1.0807070e-2, 5, 140});
  for (const MissionSettings* run : {&run1, &run2, &run3}) {
    const Summary summary = solve_mission(*run);
    ASSERT_TRUE(summary.ok()) << summary.reason;
    EXPECT_TRUE(summary.angle_of_attack_warnings.empty())
        << summary.angle_of_attack_warnings.front().stage << " " << summary.angle_of_attack_warnings.front().time_s;
  }
}

TEST(FitRangeWarnings, ASteepFirstBurnTiltWarns) {
  const Summary summary = solve_mission(report_mission(TiltSettings{-0.05, 10, 25}, std::nullopt));
  ASSERT_EQ(summary.angle_of_attack_warnings.size(), 1u);
  const AngleOfAttackWarning& warning = summary.angle_of_attack_warnings.front();
  EXPECT_EQ(warning.stage, "burn1");
  EXPECT_GT(warning.start_time_s, 10.0);
  EXPECT_LT(warning.end_time_s, 35.0);
  EXPECT_LT(warning.alpha_rad, -10.0 * 3.14159265358979323846 / 180.0);
  EXPECT_GE(warning.alpha_rad, -0.3125);
  EXPECT_GE(warning.dynamic_pressure_pa, 1000.0);
}

TEST(Regression, AngleOfAttackWarnedWithoutTheReportsFits) {
  // The Delta III benchmark (constant C_D) warned of "the aerodynamic fits of Eq. (7)-(8)" at 23
  // deg after lift-off: the warning is about the rally6 model's fits, which a constant model has not.
  MissionSettings steep = report_mission(TiltSettings{-0.05, 10, 25}, std::nullopt);
  steep.environment.aerodynamics = AerodynamicsModel::constant;
  steep.environment.constant_aerodynamics.drag_coefficient = 0.5;
  const Summary summary = solve_mission(steep);
  EXPECT_TRUE(summary.angle_of_attack_warnings.empty());
}

}  // namespace
}  // namespace ascent::testing
