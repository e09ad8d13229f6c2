// --vary of a path an optimisation varies is refused, as a target's own vary is (interface.md,
// "Sweeps" and "Optimal ascent"): every case's optimiser would overwrite the swept value. Other
// numbers of the mission stay sweepable.
#include <gtest/gtest.h>

#include <algorithm>

#include "base/input_error.h"
#include "loader/load_mission.h"
#include "sweep/settings_path.h"

namespace ascent {
namespace {

MissionSettings fixture() {
  return load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/tests/fixtures/good/optimize-rotating-earth.yaml");
}

TEST(OptimizePaths, AVariableIsNotSweepable) {
  const MissionSettings m = fixture();
  std::vector<std::string> paths;
  for (const sweep::SettingsPath& p : sweep::sweepable_paths(m)) paths.push_back(p.text);
  for (const char* varied : {"burn1.attitude.pitch.3", "burn2.duration", "launch_site.azimuth"}) {
    EXPECT_EQ(std::count(paths.begin(), paths.end(), varied), 0) << varied;
  }
  for (const char* other : {"burn1.attitude.pitch.2", "burn1.duration", "launch_site.latitude"}) {
    EXPECT_EQ(std::count(paths.begin(), paths.end(), other), 1) << other;
  }
}

TEST(OptimizePaths, VaryOfAVariableSaysWhy) {
  const MissionSettings m = fixture();
  try {
    sweep::resolve_settings_path(m, "burn2.duration");
    FAIL() << "burn2.duration resolved";
  } catch (const InputError& e) {
    EXPECT_EQ(e.kind(), InputError::Kind::semantic);
    EXPECT_EQ(std::string(e.what()),
              "--vary: burn2.duration: found a value optimize varies, expected a value optimize does not vary: each "
              "case's optimisation would overwrite it (its start, min and max are optimize.vary's)");
  }
  EXPECT_EQ(sweep::resolve_settings_path(m, "burn1.duration").text, "burn1.duration");
}

}  // namespace
}  // namespace ascent
