// The cap on one stage's work and the interrupt polled inside a flight (issue 23, item 8).
// Mission: tests/fixtures/good/rotating-earth-attitude.yaml flown with dopri5 (the 3-D model's
// attitude table is where a wild angle makes the integrator resolve millions of turns). A 1e9 deg
// node flew for 50 s in one flight before the cap; it now stops at the cap with
// integration_failed, saying so. The cap is lowered here (IntegratorSettings::max_steps_per_stage)
// so the test costs milliseconds: what is checked, the failure and its words, does not depend on
// its size. The valid flight's margin is checked against the same lowered cap: it fits in 1/200
// of the default. Nothing here reads a clock.
#include <gtest/gtest.h>

#include <csignal>
#include <string>

#include "base/interrupt.h"
#include "loader/load_mission.h"
#include "../loader/loader_test_support.h"
#include "solve/solve_mission.h"

namespace ascent {
namespace {

MissionSettings fixture_dopri5(const std::vector<Override>& overrides = {}) {
  const std::string text = testing::read_source_file("tests/fixtures/good/rotating-earth-attitude.yaml") +
                           "integrator:\n  method: dopri5\n";
  return load_mission_text(text, "m.yaml", overrides);
}

TEST(Regression, WildAttitudeAngleFlewForMinutes) {
  MissionSettings m = fixture_dopri5({{"burn1.attitude.pitch.3", "1e9 deg"}});
  m.integrator.max_steps_per_stage = 5000;
  const Summary s = solve_mission(m);
  EXPECT_EQ(s.termination, Termination::integration_failed);
  ASSERT_TRUE(s.failed_stage.has_value());
  EXPECT_EQ(*s.failed_stage, "burn1");
  // 5000 and 100 per known time: the table's 4 + 2 nodes and the rise's end, less the duplicates.
  EXPECT_NE(s.reason.find("dopri5 took 5"), std::string::npos) << s.reason;
  EXPECT_NE(s.reason.find("steps in this stage, its cap"), std::string::npos) << s.reason;
}

TEST(FlightWork, AValidFlightFitsFarBelowTheCap) {
  MissionSettings m = fixture_dopri5();
  const std::size_t default_cap = m.integrator.max_steps_per_stage;
  m.integrator.max_steps_per_stage = default_cap / 200;
  const Summary s = solve_mission(m);
  EXPECT_EQ(s.termination, Termination::ok) << s.reason;
}

TEST(FlightWork, AnInterruptStopsAFlightFromInside) {
  const MissionSettings m = fixture_dopri5();
  note_interrupt(SIGTERM);
  // No observer polls (the default observers see nothing): only the flight itself can throw.
  EXPECT_THROW(solve_mission(m), Interrupted);
  clear_interrupt();
  EXPECT_EQ(solve_mission(m).termination, Termination::ok);
}

}  // namespace
}  // namespace ascent
