// The stdout text report. Reference: the layout this writer defines (docs in text_report.h),
// checked on hand-built summaries: the status line, each target with every iterate, and the
// burnout table whose header names the units and whose columns line up.
#include "output/text_report.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "output/text_table.h"

namespace ascent {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

MissionSettings mission_with_one_target() {
  MissionSettings mission;
  mission.name = "unit-mission";
  mission.stages.resize(2);
  mission.stages[0].id = "burn1";
  mission.stages[1].id = "coast1";
  TargetSettings target;
  target.vary = {{"burn1.tilt.amplitude", {0, StageField::tilt_amplitude}, 0.0, 2e-6}};
  target.at_stage_index = 1;
  target.goals = {{GoalKind::flight_path_angle, 0.0, 1e-6, {}}};
  mission.targets = {target};
  return mission;
}

Summary ok_summary() {
  Summary summary;
  summary.mission = "unit-mission";
  summary.targets.push_back({{"burn1.tilt.amplitude"}, false, {-0.0080681}, true, {1.5e-7}, {{{-0.001}, {1.25}}, {{-0.0080681}, {1.5e-7}}}});
  summary.stages.push_back({"burn1", {120.0, 2181.5, 0.75, 45250.0, 30500.0, 61234.5}});
  summary.stages.push_back({"coast1", {130.0, 2100.25, 1.5e-7, 64000.0, 794000.0, 4535.9}});
  summary.final = summary.stages.back().end;
  return summary;
}

TEST(TextReport, OkReportReadsLikeTheReport) {
  const std::string expected =
      "unit-mission: ok\n"
      "\n"
      "target 1: vary burn1.tilt.amplitude for flight_path_angle = 0 rad at the end of coast1\n"
      "  trial  value (rad/s)  residual (rad)\n"
      "      1         -0.001            1.25\n"
      "      2     -0.0080681         1.5e-07\n"
      "  converged: burn1.tilt.amplitude = -0.0080681 rad/s, residual 1.5e-07 rad\n"
      "\n"
      "burnout, at the end of each stage of motion\n"
      "stage   time (s)  speed (km/s)  flight-path angle (rad)  altitude (km)  range (km)  mass (kg)\n"
      "burn1    120.000      2.181500              0.750000000        45.2500     30.5000   61234.50\n"
      "coast1   130.000      2.100250              0.000000150        64.0000    794.0000    4535.90\n";
  EXPECT_EQ(text_report(ok_summary(), mission_with_one_target()), expected);
}

// Issue 11, item 15: a goal written `40 deg` came back as 0.6981317007977318 rad. An angle the
// mission wrote in degrees is shown in degrees (to 12 significant digits, so 40 and not
// 40.00000000000001); one written in rad or bare stays rad, and lengths stay in km.
TEST(Regression, AGoalWrittenInDegreesIsReportedInDegrees) {
  MissionSettings mission = mission_with_one_target();
  mission.targets[0].goals = {{GoalKind::flight_path_angle, 40.0 * M_PI / 180.0, 1e-6, "deg"},
                              {GoalKind::altitude, 185200.0, 1.0, "nmi"}};
  const std::vector<std::string> lines = lines_of(text_report(ok_summary(), mission));
  ASSERT_GE(lines.size(), 3u);
  EXPECT_EQ(lines[2], "target 1: vary burn1.tilt.amplitude for flight_path_angle = 40 deg, altitude = 185.2 km at the end "
                      "of coast1");
  mission.targets[0].goals = {{GoalKind::flight_path_angle, 0.5, 1e-6, "rad"}};
  EXPECT_EQ(lines_of(text_report(ok_summary(), mission))[2],
            "target 1: vary burn1.tilt.amplitude for flight_path_angle = 0.5 rad at the end of coast1");
}

TEST(TextReport, FailedReportOpensWithTheFailureAndHasNoTable) {
  Summary summary;
  summary.mission = "unit-mission";
  summary.termination = Termination::ground_impact;
  summary.reason = "ground impact";
  summary.failed_stage = "coast1";
  summary.failed_time_s = 212.5;
  summary.targets.push_back({{"burn1.tilt.amplitude"}, false, {-0.02}, false, {std::nan("")}, {{{-0.001}, {1.25}}, {{-0.02}, {std::nan("")}}}});
  const std::vector<std::string> lines = lines_of(text_report(summary, mission_with_one_target()));
  ASSERT_GE(lines.size(), 3u);
  EXPECT_EQ(lines.front(), "unit-mission: flight failed in stage coast1 at t = 212.5 s: ground impact");
  EXPECT_NE(std::find(lines.begin(), lines.end(), "  not converged: burn1.tilt.amplitude = -0.02 rad/s, residual nan rad"),
            lines.end());
  EXPECT_EQ(lines.back(), "no burnout table: the final flight did not complete");
}

TEST(TextReport, FailedTrialSaysWhyInItsResidualColumn) {
  Summary summary = ok_summary();
  TargetIterate failed{{-0.005}, {std::nan("")}, Termination::ground_impact, "flight failed in stage burn1"};
  summary.targets.front().iterations.insert(summary.targets.front().iterations.begin() + 1, failed);
  const std::vector<std::string> lines = lines_of(text_report(summary, mission_with_one_target()));
  const auto row = std::find_if(lines.begin(), lines.end(),
                                [](const std::string& l) { return l.find("-0.005") != std::string::npos; });
  ASSERT_NE(row, lines.end());
  EXPECT_NE(row->find("failed: ground_impact"), std::string::npos) << *row;
  EXPECT_EQ(row->find("nan"), std::string::npos) << *row;
}

TEST(TextTable, ColumnsAreAsWideAsTheirWidestCellAndLinesHaveNoTrailingSpaces) {
  TextTable table({{"id", TextTable::Align::left}, {"n"}, {"note", TextTable::Align::left}});
  table.add_row({"a", "1000", "x"});
  table.add_row({"longer", "2", ""});
  EXPECT_EQ(table.render(">"),
            ">id         n  note\n"
            ">a       1000  x\n"
            ">longer     2\n");
  EXPECT_THROW(table.add_row({"too", "few"}), std::logic_error);
}

}  // namespace
}  // namespace ascent
