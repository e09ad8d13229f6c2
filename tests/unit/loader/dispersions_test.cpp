// The dispersion keys, from the YAML to the settings and back. Reference: interface.md,
// "Dispersions and Monte Carlo statistics": environment.density_scale (default 1, > 0),
// environment.wind {table: [[altitude, speed, from], ...]} (3-D only) and environment.wind_scale
// (default 1); both scales are number paths (--set, --vary). The values below are the text's,
// converted by hand (km * 1000, deg * pi / 180). Each rule the loader refuses has its bad fixture
// (tests/fixtures/bad/README.md, BadFixtures: density-scale-zero, wind-in-planar-model,
// rotating-earth-wind-*); here are the boundaries beside them.
#include <gtest/gtest.h>

#include <cmath>

#include "loader/load_mission.h"
#include "loader/mission_yaml.h"
#include "loader/number_paths.h"
#include "loader_test_support.h"

namespace ascent {
namespace {

using testing::edited;
using testing::error_of;

constexpr double kDeg = M_PI / 180.0;

std::string windy_fixture(const std::string& table = "[[0 km, 0 m/s, 270 deg], [12 km, 40 m/s, 260 deg]]") {
  return edited(testing::read_source_file("tests/fixtures/good/rotating-earth-attitude.yaml"), "  j2: 1.08263e-3\n",
                "  j2: 1.08263e-3\n  wind: {table: " + table + "}\n");
}

MissionSettings loaded(const std::string& text, const std::vector<Override>& overrides = {}) {
  return load_mission_text(text, "m.yaml", overrides);
}

TEST(Dispersions, DefaultsAreTheContracts) {
  const MissionSettings m = loaded(testing::minimal_mission());
  EXPECT_EQ(m.environment.density_scale, 1.0);
  EXPECT_EQ(m.environment.wind_scale, 1.0);
  EXPECT_FALSE(m.environment.wind);
}

TEST(Dispersions, TheWindTableReachesTheSettingsInSI) {
  const MissionSettings m = loaded(windy_fixture());
  ASSERT_TRUE(m.environment.wind);
  const std::vector<WindRow>& rows = m.environment.wind->rows;
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].altitude_m, 0.0);
  EXPECT_EQ(rows[0].speed_m_s, 0.0);
  EXPECT_EQ(rows[0].from_azimuth_rad, 270 * kDeg);
  EXPECT_EQ(rows[1].altitude_m, 12000.0);
  EXPECT_EQ(rows[1].speed_m_s, 40.0);
  EXPECT_EQ(rows[1].from_azimuth_rad, 260 * kDeg);
  // One row is a table, in any unit of speed.
  EXPECT_EQ(loaded(windy_fixture("[[3 km, 0.01 km/s, -10 deg]]")).environment.wind->rows[0].speed_m_s, 10.0);
}

TEST(Dispersions, BothScalesArePaths) {
  const MissionSettings m = loaded(windy_fixture(), {{"environment.density_scale", "1.05"}, {"environment.wind_scale", "0.5"}});
  EXPECT_EQ(m.environment.density_scale, 1.05);
  EXPECT_EQ(m.environment.wind_scale, 0.5);
  for (const char* path : {"environment.density_scale", "environment.wind_scale"}) {
    EXPECT_TRUE(loader::find_number_path(m, path).has_value()) << path;
  }
  // The table's rows are no paths: the scale disperses the wind.
  EXPECT_FALSE(loader::find_number_path(m, "environment.wind.table.2").has_value());
  // The density scale is the planar model's too.
  EXPECT_EQ(loaded(testing::minimal_mission(), {{"environment.density_scale", "0.9"}}).environment.density_scale, 0.9);
}

TEST(Dispersions, TheBoundsOnEitherSide) {
  // A wind scale of 0 is no wind (allowed); a density scale must stay above 0.
  EXPECT_EQ(error_of(windy_fixture(), {{"environment.wind_scale", "0"}}), "loaded");
  EXPECT_NE(error_of(windy_fixture(), {{"environment.wind_scale", "-0.1"}}).find("environment.wind_scale"),
            std::string::npos);
  EXPECT_NE(error_of(windy_fixture(), {{"environment.density_scale", "-1"}}).find("greater than 0"), std::string::npos);
  // Speeds of 0, azimuths of a full turn either way: allowed.
  EXPECT_EQ(error_of(windy_fixture("[[0 km, 0 m/s, -360 deg], [1 km, 0 m/s, 360 deg]]")), "loaded");
  EXPECT_NE(error_of(windy_fixture("[[0 km, 0 m/s, 270 deg], [0 km, 1 m/s, 270 deg]]")).find("strictly increasing"),
            std::string::npos);
}

TEST(Dispersions, TheResolvedMissionKeepsTheWindAndLeavesDefaultScalesOut) {
  const MissionSettings m = loaded(windy_fixture(), {{"environment.wind_scale", "0.5"}});
  const std::string yaml = resolved_mission_yaml(m);
  EXPECT_NE(yaml.find("wind_scale: 0.5"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.find("density_scale"), std::string::npos) << yaml;  // at its default: as before
  const MissionSettings again = load_mission_text(yaml, "r.yaml");
  ASSERT_TRUE(again.environment.wind);
  ASSERT_EQ(again.environment.wind->rows.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(again.environment.wind->rows[i].altitude_m, m.environment.wind->rows[i].altitude_m);
    EXPECT_EQ(again.environment.wind->rows[i].speed_m_s, m.environment.wind->rows[i].speed_m_s);
    EXPECT_EQ(again.environment.wind->rows[i].from_azimuth_rad, m.environment.wind->rows[i].from_azimuth_rad);
  }
  EXPECT_EQ(again.environment.wind_scale, 0.5);
  // A planar mission's file reads as it did before the dispersions.
  EXPECT_EQ(resolved_mission_yaml(loaded(testing::minimal_mission())).find("scale"), std::string::npos);
}

}  // namespace
}  // namespace ascent
