// Hostile inputs that loaded when they should not, or loaded too slowly (issue 23, items 7, 9 and
// 10): each test is named after the finding it fixes. References: interface.md (the 3-D
// section's latitude strictly between the poles and |azimuth| <= 360 deg; "Bad input": exit 2 at
// the value's line and column), and for the positions the text itself (columns counted by hand
// from how the test builds the line). No test here measures time: the cost of a place is read
// from Source's own count of the bytes it scanned, which is a property of the algorithm.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "base/input_error.h"
#include "loader/load_mission.h"
#include "loader/plausibility.h"
#include "loader/source.h"
#include "loader_test_support.h"

namespace ascent {
namespace {

using loader::Place;
using loader::Source;
using testing::edited;
using testing::error_of;
using testing::minimal_mission;
using testing::read_source_file;

std::string rotating_earth() { return read_source_file("tests/fixtures/good/rotating-earth-attitude.yaml"); }
std::string optimize_3d() { return read_source_file("tests/fixtures/good/optimize-rotating-earth.yaml"); }

// ---- item 7: positions on long lines ---------------------------------------------------------

// A line of a million characters, some of them two-byte (an e acute), ends at the column its
// characters say; every place costs at most two blocks' scan, wherever it is on the line: was
// the whole line up to the place (quadratic over a flow list's values: 39 s for 100 000 nodes).
TEST(Regression, QuadraticLoadingOfLongLines) {
  std::string line;
  std::size_t characters = 0;
  while (line.size() < 1000000) {
    line += (characters % 7 == 0) ? "\xC3\xA9" : "x";
    ++characters;
  }
  const Source source = Source::file("long.yaml", "a: 1\n" + line + "\nb: 2\n");
  const std::size_t line_start = 5;
  const std::size_t calls = 1000;
  for (std::size_t k = 0; k < calls; ++k) {
    // Places spread over the whole line, the last at its end (the line feed).
    const std::size_t offset = line_start + (line.size() * (k + 1)) / calls;
    const Place p = source.place(static_cast<long>(offset));
    EXPECT_EQ(p.line, 2);
    if (k + 1 == calls) EXPECT_EQ(p.column, static_cast<int>(characters) + 1);
  }
  EXPECT_LE(source.place_bytes_scanned(), calls * 2 * Source::kPlaceBlock);
  const Place after = source.place(static_cast<long>(line_start + line.size() + 1));
  EXPECT_EQ(after.line, 3);
  EXPECT_EQ(after.column, 1);
  // Columns count characters, not bytes: the third character, after an e acute and an x.
  EXPECT_EQ(source.place(static_cast<long>(line_start + 3)).column, 3);
}

// End to end: a flow list of 20 000 attitude nodes on one line with a wrong unit in its last
// node is refused at that node's column, counted here from the line as built.
TEST(Regression, LongFlowListErrorIsPlacedAtItsColumn) {
  std::string nodes = "[[0 s, 90 deg]";
  for (int k = 1; k < 20000; ++k) nodes += fmt::format(", [{} s, 89 deg]", k * 0.005);
  // The bad value's column: the line's indent and key, the nodes before, then ", [100.1 s, ".
  const std::size_t bad_column =
      std::string("      pitch: ").size() + nodes.size() + std::string(", [100.1 s, ").size() + 1;
  nodes += ", [100.1 s, 89 furlongs]]";
  const std::string text =
      edited(rotating_earth(), "pitch: [[0 s, 90 deg], [10 s, 90 deg], [60 s, 45 deg], [120 s, 20 deg]]",
             "pitch: " + nodes);
  const std::string error = error_of(text);
  EXPECT_NE(error.find(fmt::format("m.yaml:25:{}:", bad_column)), std::string::npos) << error.substr(0, 300);
}

// ---- item 9: the small ones ------------------------------------------------------------------

TEST(Regression, OptimizeVaryLatitudeUsedThePlanarBounds) {
  const std::string m = optimize_3d();
  const std::string vary_azimuth = "    - {path: launch_site.azimuth, start: 90 deg, min: 80 deg, max: 100 deg}";
  EXPECT_EQ(error_of(edited(m, vary_azimuth, "    - {path: launch_site.latitude, start: 28.5 deg, min: 0 deg, max: 90 deg}")),
            "m.yaml:49:70: optimize.vary.4.max: found \"90 deg\" (launch_site.latitude at 1.5708 rad is not a latitude "
            "between -90 deg and 90 deg, both excluded), expected a max that launch_site.latitude can take: a "
            "latitude between -90 deg and 90 deg, both excluded");
  EXPECT_EQ(error_of(edited(m, vary_azimuth, "    - {path: launch_site.latitude, start: 28.5 deg, min: 0 deg, max: 89 deg}")),
            "loaded");
}

TEST(Regression, PlanarExpectOfA3dOnlyValueFailedOnNaN) {
  const std::string m = minimal_mission();
  const std::string error = error_of(m + "expect:\n  final:\n    latitude: {value: 28 deg, tolerance: 1 deg}\n");
  EXPECT_NE(error.find("expect.final.latitude: found latitude (a value of flight: rotating_earth only"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("expected a value the planar model gives: time, speed, flight_path_angle, altitude, range, mass"),
            std::string::npos)
      << error;
  EXPECT_EQ(error_of(m + "expect:\n  final:\n    mass: {value: 28 kg, tolerance: 1 kg}\n"), "loaded");
}

TEST(Regression, AttitudeNodesASliverApartFailedInDopri5) {
  const std::string m = rotating_earth();
  const std::string table = "pitch: [[0 s, 90 deg], [10 s, 90 deg], [60 s, 45 deg], [120 s, 20 deg]]";
  const std::string error = error_of(edited(m, table, "pitch: [[0 s, 90 deg], [10 s, 90 deg], [10.00000000000001 s, 45 deg], [120 s, 20 deg]]"));
  EXPECT_NE(error.find("burn1.attitude.pitch.3"), std::string::npos) << error;
  EXPECT_NE(error.find("node times at least 1e-06 s apart"), std::string::npos) << error;
  EXPECT_EQ(error_of(edited(m, table, "pitch: [[0 s, 90 deg], [10 s, 90 deg], [10.00001 s, 45 deg], [120 s, 20 deg]]")),
            "loaded");
}

TEST(Regression, AzimuthOf1e308RadWasAccepted) {
  const std::string m = rotating_earth();
  EXPECT_EQ(error_of(edited(m, "azimuth: 90 deg", "azimuth: 1e308 rad")),
            "m.yaml:14:12: launch_site.azimuth: found \"1e308 rad\", expected an azimuth from -360 deg to 360 deg: a "
            "direction, |azimuth| <= 360 deg");
  EXPECT_EQ(error_of(edited(m, "azimuth: 90 deg", "azimuth: 360 deg")), "loaded");
  EXPECT_EQ(error_of(edited(m, "azimuth: 90 deg", "azimuth: -360 deg")), "loaded");
  EXPECT_NE(error_of(edited(m, "azimuth: 90 deg", "azimuth: 361 deg")), "loaded");
  // --set and the range check of a trial or a sweep case refuse it too.
  EXPECT_NE(error_of(m, {{"launch_site.azimuth", "400 deg"}}), "loaded");
  // The planar model's list of azimuths: each one.
  const std::string planar = read_source_file("tests/fixtures/good/full.yaml");
  if (planar.find("azimuth: [") != std::string::npos) {
    EXPECT_NE(error_of(edited(planar, "azimuth: [", "azimuth: [1e308 rad, ")), "loaded");
  }
}

TEST(Regression, UnknownUnitInOptimizeVaryDidNotListTheUnits) {
  const std::string m = optimize_3d();
  EXPECT_EQ(error_of(edited(m, "start: 100 s, min: 60 s", "start: 100 furlongs, min: 60 s")),
            "m.yaml:48:37: optimize.vary.3.start: found \"100 furlongs\" (unknown unit \"furlongs\"), expected a "
            "time like burn2.duration: a number in s or \"<number> <unit>\" with unit s, min");
}

// ---- item 10: values that load but no vehicle has --------------------------------------------

TEST(Regression, ForgottenThrustUnitFlewA277855SecondBurn) {
  // The vehicle form: 60 is 60 N, so the second stage's 105000 lb burn at I_sp 314.3 s lasts a
  // month (the first stage's would be refused: no lift-off).
  const std::string vehicle = read_source_file("missions/vehicle/table6-problem-1.yaml");
  const MissionSettings m =
      load_mission_text(edited(vehicle, "vacuum_thrust: 220000 lbf", "vacuum_thrust: 60"), "m.yaml", {});
  const std::vector<std::string> warnings = loader::implausible_values(m);
  ASSERT_EQ(warnings.size(), 2u);
  // M_p g0 I_sp / T_vac = 47627.2 kg * 9.80665 m/s^2 * 314.3 s / 60 N = 2.44663e6 s.
  EXPECT_EQ(warnings[0].substr(0, warnings[0].find(" s")), "burn2.duration: a burn of 2.44663e+06");
  EXPECT_NE(warnings[0].find("vehicle.second.vacuum_thrust"), std::string::npos) << warnings[0];
  // 60 N / (120000 lb * g0) = 60 / (54431.1 kg * 9.80665 m/s^2) = 1.12e-4.
  EXPECT_NE(warnings[1].find("vehicle.second.vacuum_thrust: a thrust-to-weight ratio at ignition of 0.000112"),
            std::string::npos)
      << warnings[1];
  EXPECT_TRUE(loader::implausible_values(load_mission_text(vehicle, "m.yaml", {})).empty());
}

// The thresholds sit far outside every vehicle this project ships: no mission warns.
TEST(Plausibility, NoShippedMissionWarns) {
  std::size_t missions = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(std::string(ASCENT_SOURCE_DIR) + "/missions")) {
    if (entry.path().extension() != ".yaml") continue;
    const MissionSettings m = load_mission_file(entry.path().string());
    EXPECT_EQ(loader::implausible_values(m), std::vector<std::string>{}) << entry.path();
    ++missions;
  }
  EXPECT_GT(missions, 10u);
}

}  // namespace
}  // namespace ascent
