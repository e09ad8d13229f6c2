// A target that varies a list (Newton's method) in the outputs: the summary's `vary`, `value`,
// `residual` and each iterate's are lists in the order of `vary`, `goals` names the residuals'
// order (interface.md, "Several variables, several goals": "its value in the summary is a list in
// the order of vary"); the text report gets a column per value and per goal; the live log one
// line per flight. Reference values are hand-picked, exactly representable numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "output/iteration_log.h"
#include "output/summary_json.h"
#include "output/text_report.h"

namespace ascent {
namespace {

MissionSettings two_goal_mission() {
  MissionSettings m;
  m.name = "unit-mission";
  m.stages.resize(2);
  m.stages[0].id = "burn1";
  m.stages[1].id = "burn2";
  TargetSettings t;
  t.method = TargetMethod::newton;
  t.vary = {{"burn1.tilt.amplitude", {0, StageField::tilt_amplitude}, -0.006, 1e-9},
            {"burn2.duration", {1, StageField::duration}, 150.0, 1e-6}};
  t.at_stage_index = 1;
  t.goals = {{GoalKind::flight_path_angle, 0.0, 1e-6, {}}, {GoalKind::altitude, 185200.0, 1.0, {}}};
  m.targets = {t};
  return m;
}

Summary two_goal_summary() {
  Summary s;
  s.mission = "unit-mission";
  TargetResult r;
  r.vary_paths = {"burn1.tilt.amplitude", "burn2.duration"};
  r.several = true;
  r.values = {-0.005, 151.5};
  r.converged = true;
  r.residuals = {0.125, -0.5};
  r.iterations = {{{-0.006, 150.0}, {0.25, -3000.0}}, {{-0.005, 151.5}, {0.125, -0.5}}};
  s.targets = {r};
  return s;
}

TEST(SeveralTargetsOutput, SummaryJsonHasListsInTheOrderOfVary) {
  const std::string json = summary_json(two_goal_summary(), two_goal_mission());
  const std::string expected = R"("targets": [
    {
      "vary": [
        "burn1.tilt.amplitude",
        "burn2.duration"
      ],
      "value": [
        -0.005,
        151.5
      ],
      "converged": true,
      "residual": [
        0.125,
        -0.5
      ],
      "goals": [
        "flight_path_angle",
        "altitude"
      ],
      "iterations": [
        {
          "value": [
            -0.006,
            150
          ],
          "residual": [
            0.25,
            -3000
          ]
        },)";
  EXPECT_NE(json.find(expected), std::string::npos) << json;
}

TEST(SeveralTargetsOutput, TextReportHasAColumnPerValueAndGoal) {
  const std::string text = text_report(two_goal_summary(), two_goal_mission());
  for (const char* line :
       {"target 1: vary [burn1.tilt.amplitude, burn2.duration] for flight_path_angle = 0 rad, altitude = 185.2 km at the "
        "end of burn2\n",
        "  trial  burn1.tilt.amplitude (rad/s)  burn2.duration (s)  flight_path_angle residual (rad)  altitude residual (m)\n",
        "      1                        -0.006                 150                              0.25                  -3000\n",
        "  converged: burn1.tilt.amplitude = -0.005 rad/s, burn2.duration = 151.5 s, residuals flight_path_angle 0.125 "
        "rad, altitude -0.5 m\n"}) {
    EXPECT_NE(text.find(line), std::string::npos) << line << "is not in\n" << text;
  }
}

TEST(SeveralTargetsOutput, LiveLogHasOneLinePerFlight) {
  const MissionSettings m = two_goal_mission();
  EXPECT_EQ(vary_label(m.targets[0]), "[burn1.tilt.amplitude, burn2.duration]");
  const TrialEvent trial{0, 3, {-0.006, 150.0}, {0.25, -3000.0}, std::nan("")};
  EXPECT_EQ(format_trial_lines(trial, vary_label(m.targets[0])),
            std::vector<std::string>{"targets.1 [burn1.tilt.amplitude, burn2.duration]  trial 3: values [-0.006, 150], "
                                     "residuals [0.25, -3000]"});
}

}  // namespace
}  // namespace ascent
