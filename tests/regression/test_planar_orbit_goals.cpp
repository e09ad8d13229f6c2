// The inertial and orbit goals in the planar model, measured on the post-hoc injection of
// launch_site (Eq. 25-26, analysis/injection.h) at the end of the target's `at` stage. Source:
// missions/rally6/fig7-two-goals.yaml (the report's Fig. 7 injection, rotation speed taken at the
// end of coast1). What must hold is the summary's own injection meeting the goal to the goal's
// tolerance: every trial computes the injection with y1 from the rotation stage as that trial flew
// it (from launch), or, when the target's trials start after the rotation stage, from the flight
// to the stored state. A y1 taken from anywhere else would converge to another value or not at all.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "loader/load_mission.h"
#include "solve/solve_mission.h"

namespace ascent {
namespace {

MissionSettings fig7() {
  return load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/missions/rally6/fig7-two-goals.yaml");
}

TEST(PlanarOrbitGoals, NewtonReachesAPerigeeOfThePostHocInjection) {
  MissionSettings m = fig7();
  m.targets[0].goals[1].kind = GoalKind::perigee_altitude;  // altitude 185.2 km -> perigee 185.2 km
  const Summary s = solve_mission(m);
  ASSERT_TRUE(s.ok()) << s.reason;
  ASSERT_FALSE(s.injections.empty());
  EXPECT_NEAR(s.injections[0].perigee_altitude_m, 185200.0, 1.0);
  EXPECT_FALSE(s.injections[0].flown);
}

TEST(PlanarOrbitGoals, ATargetAfterTheRotationStageTakesY1FromTheStoredFlight) {
  MissionSettings m = fig7();
  m.launch_site->rotation_stage_index = 0;  // y1 at the end of burn1, before the trials' first stage
  TargetSettings& t = m.targets[0];
  t.method = TargetMethod::secant;
  t.vary = {t.vary[1]};  // burn2.tilt.amplitude only
  t.vary[0].start = -0.007;
  t.vary[0].tolerance = 1e-12;
  t.second_guess = -0.008;
  t.goals = {{GoalKind::perigee_altitude, 150e3, 1.0, {}}};
  const Summary s = solve_mission(m);
  ASSERT_TRUE(s.ok()) << s.reason;
  // A y1 of 0 instead of burn1's 42 km would move v0 by 2.7 m/s and this perigee by kilometres.
  EXPECT_NEAR(s.injections[0].perigee_altitude_m, 150e3, 1.0);
}

}  // namespace
}  // namespace ascent
