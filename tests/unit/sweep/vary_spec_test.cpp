// Parsing `--vary PATH=SPEC` (sweep/vary_spec.h, sweep/settings_path.h) against the report's
// missions (missions/rally6: problem-1 varies burn1.tilt.amplitude, problem-4 the two coasts'
// durations). Reference values: the contract's SPEC forms and units table (interface.md, "Sweeps"
// and "Quantities"); each point must be the double the loader makes of the same text, so the
// expected values are units::read_quantity of that text or the plain literal; disperse(P%) has
// 3 sigma = P percent of the mission's own value (120 s here). Tolerances: none, == throughout.
#include <gtest/gtest.h>

#include "sweep/vary_spec.h"
#include "sweep_test_support.h"
#include "units/quantity.h"

namespace {

using namespace ascent;
using namespace ascent::sweep;
using ascent::testing::input_error_of;
using ascent::testing::report_mission;

double quantity(const char* text) { return units::read_quantity(text).si; }

std::vector<double> points(const VarySpec& v) {
  std::vector<double> out;
  for (std::uint64_t i = 0; i < v.point_count(); ++i) out.push_back(v.point(i));
  return out;
}

TEST(VarySpec, ListsTakeUnitsOfThePathsKind) {
  const MissionSettings m = report_mission("problem-1");
  const VarySpec v = parse_vary(m, "burn1.duration=118s, 2 min,120.5");
  EXPECT_EQ(v.form, SpecForm::list);
  EXPECT_EQ(v.path.kind, units::Kind::time);
  EXPECT_EQ(points(v), (std::vector<double>{118.0, 120.0, 120.5}));
  EXPECT_EQ(points(parse_vary(m, "burn1.initial_mass=400000 lb,181 t")),
            (std::vector<double>{quantity("400000 lb"), 181000.0}));
}

TEST(VarySpec, RangePointsAreTheDecimalPointsRoundedOnce) {
  const MissionSettings m = report_mission("problem-4");
  EXPECT_EQ(points(parse_vary(m, "burn1.duration=118s:122s:1s")),
            (std::vector<double>{118.0, 119.0, 120.0, 121.0, 122.0}));
  // Degrees: each point is "<decimal> deg/s" as the loader reads it, not start + i step in binary.
  const VarySpec tilt = parse_vary(m, "burn1.tilt.amplitude=-0.4deg/s:-0.3 deg/s:0.05deg/s");
  EXPECT_EQ(points(tilt), (std::vector<double>{quantity("-0.4 deg/s"), quantity("-0.35 deg/s"), quantity("-0.3 deg/s")}));
  // km and m differ by a power of ten only: computed in decimal all the same.
  EXPECT_EQ(points(parse_vary(m, "environment.earth_radius=6378.1km:6378200m:50m")),
            (std::vector<double>{6378100.0, 6378150.0, 6378200.0}));
  EXPECT_EQ(points(parse_vary(m, "environment.sea_level_pressure=0.1:0.3:0.1")), (std::vector<double>{0.1, 0.2, 0.3}));
}

TEST(VarySpec, IntegerFieldsTakeIntegersWithinTheTablesLimits) {
  const MissionSettings m = report_mission("problem-1");
  EXPECT_EQ(points(parse_vary(m, "burn1.intervals=10:40:10")), (std::vector<double>{10, 20, 30, 40}));
  EXPECT_EQ(points(parse_vary(m, "targets.1.max_iterations=1,50")), (std::vector<double>{1, 50}));
  EXPECT_NE(input_error_of([&] { parse_vary(m, "burn1.intervals=10.5"); }).find("an integer from 1 to 1000000"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] { parse_vary(m, "burn1.intervals=0"); }), "no error");
  EXPECT_NE(input_error_of([&] { parse_vary(m, "burn1.intervals=999999:1000001:1"); }), "no error");
  EXPECT_NE(input_error_of([&] { parse_vary(m, "burn1.intervals=normal(40,2)"); }).find("a list or a range of integers"),
            std::string::npos);
}

TEST(VarySpec, DistributionsHoldTheirParametersInSi) {
  const MissionSettings m = report_mission("problem-1");
  const VarySpec normal = parse_vary(m, "burn1.duration=normal(2 min, 1.5s)");
  EXPECT_EQ(normal.form, SpecForm::distribution);
  EXPECT_EQ(normal.law, Law::normal);
  EXPECT_EQ(normal.first, 120.0);
  EXPECT_EQ(normal.second, 1.5);
  const VarySpec uniform = parse_vary(report_mission("problem-4"), "burn2.tilt.amplitude=uniform(-0.01,-0.005)");
  EXPECT_EQ(uniform.law, Law::uniform);
  EXPECT_EQ(uniform.first, -0.01);
  EXPECT_EQ(uniform.second, -0.005);
  // disperse(3%) of the 120 s burn: normal with mean 120 s and 3 sigma = 3.6 s.
  const VarySpec disperse = parse_vary(m, "burn1.duration=disperse(3%)");
  EXPECT_EQ(disperse.law, Law::normal);
  EXPECT_EQ(disperse.first, 120.0);
  EXPECT_EQ(disperse.second, 120.0 * 3.0 / 300.0);
  EXPECT_NE(input_error_of([&] { parse_vary(m, "burn1.duration=disperse(3)"); }), "no error");
  EXPECT_NE(input_error_of([&] { parse_vary(m, "burn1.duration=uniform(2,1)"); }), "no error");
  EXPECT_NE(input_error_of([&] { parse_vary(m, "burn1.duration=normal(120,-1)"); }), "no error");
  EXPECT_NE(input_error_of([&] { parse_vary(m, "burn1.duration=lognormal(1,2)"); }), "no error");
}

TEST(VarySpec, BadPathsAndValuesAreInputErrorsThatSayWhat) {
  const MissionSettings m = report_mission("problem-1");
  EXPECT_EQ(input_error_of([&] { parse_vary(m, "burn1.tilt.amplitude=-0.01,-0.02"); }),
            "--vary: burn1.tilt.amplitude: found the value targets.1 solves for, expected a value no target varies: "
            "each case's target would overwrite it");
  EXPECT_NE(input_error_of([&] { parse_vary(m, "burn1.duraton=120"); }).find("(did you mean burn1.duration?)"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] { parse_vary(m, "coast1.tilt.start=1"); }).find("which this mission has no number at"),
            std::string::npos);
  // A target's goal is varied by its own key only.
  EXPECT_EQ(points(parse_vary(m, "targets.1.flight_path_angle=0:0.01:0.005")), (std::vector<double>{0, 0.005, 0.01}));
  EXPECT_NE(input_error_of([&] { parse_vary(m, "targets.1.altitude=90km"); }), "no error");
  EXPECT_NE(input_error_of([&] { parse_vary(m, "burn1.duration=5 kg"); }).find("a unit of another kind"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] { parse_vary(m, "burn1.duration=5 sec"); }).find("unknown unit"), std::string::npos);
  EXPECT_NE(input_error_of([&] { parse_vary(m, "burn1.duration=1min:130s:1s"); }).find("units of different factors"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] { parse_vary(m, "burn1.duration=130:120:1"); }).find("stop before start"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] { parse_vary(m, "burn1.duration=120:130:0"); }), "no error");
  EXPECT_NE(input_error_of([&] { parse_vary(m, "burn1.duration=0:1e9:0.1"); }).find("too many points"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] { parse_vary(m, "burn1.duration="); }), "no error");
  EXPECT_NE(input_error_of([&] { parse_vary(m, "burn1.duration=1,,2"); }), "no error");
  EXPECT_NE(input_error_of([&] { parse_vary(m, "=1"); }), "no error");
  EXPECT_NE(input_error_of([&] { parse_vary(m, "burn1.duration"); }), "no error");
}

}  // namespace
