// The payload capability search: an outer bisection around the whole targeting.
//
// References: missions/vehicle/table6-payload-capability.yaml (Table 6 in vehicle form, the
// report's Run 3 steering, perigee at least 185.2 km). What is asserted is the search's own
// logic, which needs no external numbers: the bracket ends are flown first; every payload shown
// to reach lies at or below the capability and every other above it; the final bracket is at
// most `tolerance` wide; the flight summarised is the capability payload's; a trial is the same
// flight as loading the mission with --set vehicle.payload (so a sweep that sets the payload and
// derives again flies what the command line flies); each failure mode ends with
// capability_not_bracketed and says which end broke. The capability itself (about 4581 kg) is
// the mission's expect block's business; here only a 10 kg window around it guards the wiring.
//
// BracketReasonReadAfterTheMove (fixed): failed(std::move(lower), format(..., lower.trial.reason))
// read the reason after the move under clang, whose argument order differs from g++'s, so the
// message ended in "does not reach the goal: " with nothing after it. The two failure tests
// below assert the whole reason; CI's sanitizer build compiles them with clang.
#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>

#include "loader/load_mission.h"
#include "solve/payload_capability.h"
#include "solve/set_values.h"

namespace ascent {
namespace {

constexpr double kLb = 0.45359237;
const std::string kMission = std::string(ASCENT_SOURCE_DIR) + "/missions/vehicle/table6-payload-capability.yaml";

MissionSettings capability_mission(const std::vector<Override>& overrides = {}) {
  return load_mission_file(kMission, overrides);
}

TEST(PayloadCapability, BisectsToTheLargestPayloadThatReaches) {
  const MissionSettings m = capability_mission();
  const Summary s = solve_mission(m);
  ASSERT_TRUE(s.ok()) << s.reason;
  ASSERT_TRUE(s.capability);
  const CapabilityResult& c = *s.capability;
  EXPECT_NEAR(c.payload_kg, 4581.0, 10.0);
  ASSERT_GE(c.trials.size(), 3u);
  EXPECT_EQ(c.trials[0].payload_kg, m.capability->lower_payload_kg);
  EXPECT_EQ(c.trials[1].payload_kg, m.capability->upper_payload_kg);
  for (const CapabilityTrial& t : c.trials) {
    if (t.reached) {
      EXPECT_LE(t.payload_kg, c.payload_kg);
      EXPECT_GE(*t.margin, 0.0);
      EXPECT_TRUE(t.reason.empty());
    } else {
      EXPECT_GE(t.payload_kg, c.not_reaching_kg);
      EXPECT_FALSE(t.reason.empty());
    }
  }
  EXPECT_GT(c.not_reaching_kg, c.payload_kg);
  EXPECT_LE(c.not_reaching_kg - c.payload_kg, m.capability->tolerance_kg);
  EXPECT_GE(c.margin, 0.0);
  // The summary's flight is the capability payload's: the final coast carries the payload alone.
  ASSERT_TRUE(s.final);
  EXPECT_NEAR(s.final->mass_kg, c.payload_kg, 1e-9);
  EXPECT_NEAR(capability_condition_value(CapabilityCondition::perigee_altitude, m, s) - m.capability->minimum, c.margin,
              1e-6);
}

TEST(PayloadCapability, ATrialIsTheFlightOfTheSetPayload) {
  const Summary s = solve_mission(capability_mission());
  ASSERT_TRUE(s.capability);
  const CapabilityTrial& trial = s.capability->trials.at(3);
  // The same payload from the command line, without the capability block's search.
  MissionSettings set = load_mission_file(kMission, {{"vehicle.payload", fmt::format("{}", trial.payload_kg)}});
  set.capability.reset();
  const Summary flown = solve_mission(set);
  ASSERT_TRUE(flown.ok());
  EXPECT_EQ(capability_condition_value(CapabilityCondition::perigee_altitude, set, flown) - 185200.0, *trial.margin);
  // And as a sweep would apply it: set_values() sets the payload and derives the stages again.
  MissionSettings swept = capability_mission();
  swept.capability.reset();
  ASSERT_EQ(set_values(swept, {MissionValue::payload(trial.payload_kg)}, RangeChecks::none), "");
  for (std::size_t i = 0; i < swept.stages.size(); ++i) {
    EXPECT_EQ(swept.stages[i].initial_mass_kg, set.stages[i].initial_mass_kg) << swept.stages[i].id;
  }
}

TEST(PayloadCapability, IsDeterministic) {
  const Summary a = solve_mission(capability_mission());
  const Summary b = solve_mission(capability_mission());
  ASSERT_TRUE(a.capability && b.capability);
  ASSERT_EQ(a.capability->trials.size(), b.capability->trials.size());
  for (std::size_t i = 0; i < a.capability->trials.size(); ++i) {
    EXPECT_EQ(a.capability->trials[i].payload_kg, b.capability->trials[i].payload_kg);
    EXPECT_EQ(a.capability->trials[i].margin, b.capability->trials[i].margin);
  }
}

TEST(PayloadCapability, ALowerPayloadThatMissesFails) {
  const Summary s = solve_mission(capability_mission({{"capability.bracket", "[15000 lb, 20000 lb]"}}));
  EXPECT_EQ(s.termination, Termination::capability_not_bracketed);
  EXPECT_EQ(s.reason.rfind("the bracket's lower payload 6803.89 kg does not reach the goal: perigee altitude ", 0), 0u)
      << s.reason;
  ASSERT_TRUE(s.capability);
  EXPECT_EQ(s.capability->trials.size(), 1u);  // the upper end is not flown
}

TEST(PayloadCapability, AnUpperPayloadThatReachesFails) {
  const Summary s = solve_mission(capability_mission({{"capability.bracket", "[1000 lb, 5000 lb]"}}));
  EXPECT_EQ(s.termination, Termination::capability_not_bracketed);
  EXPECT_NE(s.reason.find("the bracket's upper payload 2267.96 kg still reaches the goal"), std::string::npos) << s.reason;
  EXPECT_NE(s.reason.find("raise its upper payload"), std::string::npos) << s.reason;
  ASSERT_TRUE(s.capability);
  EXPECT_EQ(s.capability->trials.size(), 2u);
}

// A payload whose targeting fails has no margin: it does not reach, and says why.
TEST(PayloadCapability, ATargetingFailureDoesNotReach) {
  const Summary s = solve_mission(capability_mission({{"targets.1.max_iterations", "1"}}));
  EXPECT_EQ(s.termination, Termination::capability_not_bracketed);
  EXPECT_NE(s.reason.find("lower payload"), std::string::npos) << s.reason;
  EXPECT_NE(s.reason.find("no convergence in 1 secant update"), std::string::npos) << s.reason;
  ASSERT_TRUE(s.capability);
  EXPECT_FALSE(s.capability->trials.front().margin);
}

TEST(PayloadCapability, InertialSpeedWithoutALaunchSiteIsTheFinalSpeed) {
  MissionSettings m = capability_mission({{"vehicle.payload", "9000 lb"}});
  m.capability.reset();
  const Summary s = solve_mission(m);
  ASSERT_TRUE(s.ok() && s.final);
  EXPECT_EQ(capability_condition_value(CapabilityCondition::inertial_speed, m, s), s.final->speed_m_s);
  // A lighter payload than the capability's: above circular speed, so the injection point is the
  // perigee and the condition is the injection altitude.
  const double radius_m = m.environment.earth_radius_m + s.final->altitude_m;
  ASSERT_GT(s.final->speed_m_s, std::sqrt(m.environment.gravitational_parameter_m3_s2 / radius_m));
  EXPECT_NEAR(capability_condition_value(CapabilityCondition::perigee_altitude, m, s), s.final->altitude_m, 1.0);
}

// With a launch site the inertial-speed condition is the rotating Earth's (Eq. 25): the summary's
// injection speed, not the final speed. Due east from 28.5 deg adds ~0.41 km/s, so a floor of
// 8.2 km/s is met near the perigee-altitude capability (measured: 4595.17 kg, 14 kg more).
TEST(PayloadCapability, InertialSpeedWithALaunchSiteIsTheInjectionSpeed) {
  MissionSettings m = capability_mission();
  LaunchSiteSettings site;
  site.latitude_rad = 28.5 * M_PI / 180.0;
  site.azimuths_rad = {M_PI / 2.0};
  site.rotation_stage_index = 1;
  m.launch_site = site;
  m.capability->condition = CapabilityCondition::inertial_speed;
  m.capability->minimum = 8200.0;
  const Summary s = solve_mission(m);
  ASSERT_TRUE(s.ok()) << s.reason;
  ASSERT_TRUE(s.capability && !s.injections.empty());
  EXPECT_EQ(capability_condition_value(CapabilityCondition::inertial_speed, m, s), s.injections.front().inertial_speed_m_s);
  EXPECT_GT(s.injections.front().inertial_speed_m_s, s.final->speed_m_s + 400.0);
  EXPECT_GE(s.injections.front().inertial_speed_m_s, 8200.0);
  EXPECT_LE(s.capability->not_reaching_kg - s.capability->payload_kg, m.capability->tolerance_kg);
  // A regression guard on this program's value: the bisection stops within its 1 kg tolerance of
  // the true capability, so two tolerances allow any bracket pattern.
  EXPECT_NEAR(s.capability->payload_kg, 4595.17, 2.0);
}

}  // namespace
}  // namespace ascent
