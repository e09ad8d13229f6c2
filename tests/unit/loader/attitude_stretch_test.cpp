// `stretch: true` on an attitude table (interface.md, "Optimal ascent"): node times are fractions
// of the stage's duration. The reference is the table itself: a node at fraction f of a stage of
// duration T is the angle at stage time f T, exactly (the product is the one rounding), whatever T
// is; linear between nodes as without stretch (physics/rotating_earth.h). Delta III's mission
// (missions/benchmarks/delta-iii.yaml) with phase4's pitch table written as fractions.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "base/input_error.h"
#include "loader/load_mission.h"
#include "physics/forces.h"
#include "physics/rotating_earth.h"
#include "solve/solve_mission.h"

namespace ascent {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::string delta_iii_with(const std::string& phase4_pitch) {
  std::ifstream in(std::string(ASCENT_SOURCE_DIR) + "/missions/benchmarks/delta-iii.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string old = "pitch: [[0 s, 25 deg], [220 s, 10 deg], [440 s, -5 deg], [700 s, -15 deg]]";
  const std::size_t at = s.find(old);
  if (at == std::string::npos) throw std::logic_error("delta-iii.yaml's phase4 table moved");
  s.replace(at, old.size(), phase4_pitch);
  if (phase4_pitch.find("stretch") != std::string::npos) {  // then phase4's heading in fractions too
    const std::string heading = "heading: [[0 s, 90 deg], [700 s, 90 deg]]";
    const std::size_t h = s.find(heading);
    if (h == std::string::npos) throw std::logic_error("delta-iii.yaml's phase4 heading moved");
    s.replace(h, heading.size(), "heading: [[0, 90 deg], [1, 90 deg]]");
  }
  s = s.substr(0, s.find("\noptimize:"));  // a plain flight
  return s;
}

const std::string kStretched = "pitch: [[0, 25 deg], [0.5, 10 deg], [1, -15 deg]]\n      stretch: true";

TEST(AttitudeStretch, NodeTimesAreFractionsOfTheStagesDurationWhateverItIs) {
  for (const char* duration : {"650 s", "500 s"}) {
    const MissionSettings m = load_mission_text(delta_iii_with(kStretched), "stretched.yaml", {{"phase4.duration", duration}});
    const StageSettings& phase4 = m.stages.back();
    ASSERT_TRUE(phase4.attitude && phase4.attitude->stretch);
    EXPECT_EQ(phase4.attitude->pitch[1].time_s, 0.5);  // kept as written
    const StageModel model = make_stage_model(phase4);
    const double T = phase4.duration_s;
    EXPECT_EQ(attitude_angle_rad(model.attitude.pitch, T), -15.0 * kDeg) << duration;
    EXPECT_NEAR(attitude_angle_rad(model.attitude.pitch, 0.5 * T), 10.0 * kDeg, 1e-15) << duration;
    EXPECT_NEAR(attitude_angle_rad(model.attitude.pitch, 0.25 * T), 17.5 * kDeg, 1e-15) << duration;
  }
}

TEST(AttitudeStretch, AStretchedTableFliesAsTheSameTableInStageTimes) {
  // 650 s: fractions 0, 0.5, 1 are 0, 325, 650 s; the two missions fly the same trajectory.
  const Summary stretched = solve_mission(load_mission_text(delta_iii_with(kStretched), "stretched.yaml", {}));
  const Summary timed = solve_mission(load_mission_text(
      delta_iii_with("pitch: [[0 s, 25 deg], [325 s, 10 deg], [650 s, -15 deg]]"), "timed.yaml", {}));
  ASSERT_TRUE(stretched.ok()) << stretched.reason;
  ASSERT_TRUE(timed.ok()) << timed.reason;
  EXPECT_EQ(stretched.final->mass_kg, timed.final->mass_kg);
  EXPECT_EQ(stretched.final->altitude_m, timed.final->altitude_m);
  EXPECT_EQ(stretched.final->speed_m_s, timed.final->speed_m_s);
}

TEST(AttitudeStretch, AFractionPastOneIsAnInputErrorAtItsNode) {
  try {
    load_mission_text(delta_iii_with("pitch: [[0, 25 deg], [0.5, 10 deg], [1.5, -15 deg]]\n      stretch: true"),
                      "past.yaml", {});
    FAIL() << "accepted a node at 1.5 of the duration";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("phase4.attitude.pitch.3"), std::string::npos) << what;
    EXPECT_NE(what.find("from 0 to 1"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace ascent
