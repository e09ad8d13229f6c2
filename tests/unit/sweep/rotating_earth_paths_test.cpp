// --vary of the 3-D model's numbers (interface.md, "3-D flight over a rotating Earth": node
// angles are paths, so sweeps can vary them; "Launch site, injection and orbit": the launch
// site's values are paths): an attitude node goes through set_values() as a stage value with its
// node, one launch azimuth is written into the settings the flight reads (azimuths_rad.front()).
#include <gtest/gtest.h>

#include <cmath>

#include "base/input_error.h"
#include "loader/load_mission.h"
#include "solve/set_values.h"
#include "sweep/settings_path.h"

namespace ascent {
namespace {

MissionSettings fixture() {
  return load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/tests/fixtures/good/rotating-earth-attitude.yaml");
}

TEST(RotatingEarthPaths, ANodeIsAStageValueWithItsNode) {
  MissionSettings m = fixture();
  const sweep::SettingsPath path = sweep::resolve_settings_path(m, "burn1.attitude.heading.2");
  EXPECT_EQ(path.kind, units::Kind::angle);
  const auto value = sweep::mission_value(path, 1.75);
  ASSERT_TRUE(value.has_value());
  EXPECT_EQ(value->parameter.stage_index, 0u);
  EXPECT_EQ(value->parameter.field, StageField::attitude_heading);
  EXPECT_EQ(value->parameter.node, 1u);
  EXPECT_EQ(set_values(m, {*value}, RangeChecks::trial), "");
  EXPECT_EQ(m.stages[0].attitude->heading[1].angle_rad, 1.75);
  EXPECT_EQ(m.stages[0].attitude->heading[0].angle_rad, M_PI / 2);
}

TEST(RotatingEarthPaths, TheLaunchSiteIsSwept) {
  MissionSettings m = fixture();
  for (const char* text : {"launch_site.azimuth", "launch_site.longitude", "launch_site.latitude",
                           "environment.rotation_rate", "environment.j2"}) {
    const sweep::SettingsPath path = sweep::resolve_settings_path(m, text);
    EXPECT_FALSE(sweep::mission_value(path, 0.5).has_value()) << text;  // written directly
    sweep::write_value(m, path, 0.5);
    EXPECT_EQ(sweep::read_value(m, path), 0.5) << text;
  }
  EXPECT_EQ(m.launch_site->azimuths_rad, std::vector<double>{0.5});
  EXPECT_EQ(m.launch_site->longitude_rad, 0.5);
}

TEST(RotatingEarthPaths, ANodeATargetVariesIsNotSwept) {
  const std::string file = std::string(ASCENT_SOURCE_DIR) + "/tests/fixtures/good/rotating-earth-attitude.yaml";
  const MissionSettings m = load_mission_file(file);
  MissionSettings with_target = m;
  TargetSettings t;
  t.vary = {{"burn1.attitude.pitch.3", {0, StageField::attitude_pitch, 2}, 0.7, 1e-9}};
  t.goals = {{GoalKind::altitude, 1e5, 1.0, {}}};
  with_target.targets = {t};
  EXPECT_THROW(sweep::resolve_settings_path(with_target, "burn1.attitude.pitch.3"), InputError);
  EXPECT_NO_THROW(sweep::resolve_settings_path(with_target, "burn1.attitude.pitch.2"));
}

}  // namespace
}  // namespace ascent
