// summary.json. Reference: the key list of the contract (/work/shared/spec/interface.md,
// "Outputs of solve") and of the brief; the numbers are hand-built, SI inputs exactly
// representable so that the km and km/s values have a known shortest form. `mission_resolved`
// belongs to the loader and is only checked to be there.
#include "output/summary_json.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace ascent {
namespace {

MissionSettings two_stage_mission() {
  MissionSettings mission;
  mission.name = "unit-mission";
  StageSettings burn;
  burn.id = "burn1";
  burn.duration_s = 120.0;
  burn.initial_mass_kg = 180000.0;
  burn.mass_flow_kg_s = 1000.0;
  burn.vacuum_thrust_n = 3.0e6;
  burn.diameter_m = 3.0;
  burn.intervals = 40;
  burn.tilt = TiltSettings{-0.001, 10.0, 25.0};
  StageSettings coast;
  coast.id = "coast1";
  coast.duration_s = 10.0;
  coast.initial_mass_kg = 60000.0;
  coast.diameter_m = 3.0;
  coast.intervals = 10;
  mission.stages = {burn, coast};
  TargetSettings target;
  target.vary = {{"burn1.tilt.amplitude", {0, StageField::tilt_amplitude}, -0.001, 2e-6}};
  target.second_guess = -0.005;
  target.goals = {{GoalKind::flight_path_angle, 0.0, 1e-6, {}}};
  target.at_stage_index = 1;
  mission.targets = {target};
  return mission;
}

Summary ok_summary() {
  Summary summary;
  summary.mission = "unit-mission";
  summary.targets.push_back(
      {{"burn1.tilt.amplitude"}, false, {-0.0080681}, true, {1.5e-7}, {{{-0.001}, {1.25}}, {{-0.005}, {0.5}}, {{-0.0080681}, {1.5e-7}}}});
  summary.stages.push_back({"burn1", {120.0, 2181.5, 0.75, 45250.0, 30500.0, 60000.0}});
  summary.stages.push_back({"coast1", {130.0, 2100.25, 0.5, 64000.0, 52000.0, 60000.0}});
  summary.final = summary.stages.back().end;
  return summary;
}

// The document up to `"mission_resolved"`, the part this writer decides.
std::string own_part(const std::string& json) {
  const std::size_t at = json.find("\"mission_resolved\": ");
  EXPECT_NE(at, std::string::npos) << json;
  return json.substr(0, at);
}

TEST(SummaryJson, OkSummaryHasEveryKeyInOrderWithKilometres) {
  const std::string expected = std::string(R"({
  "mission": "unit-mission",
  "ascent_version": ")") + ASCENT_VERSION + R"(",
  "status": "ok",
  "termination": "ok",
  "targets": [
    {
      "vary": "burn1.tilt.amplitude",
      "value": -0.0080681,
      "converged": true,
      "residual": 1.5e-07,
      "iterations": [
        {
          "value": -0.001,
          "residual": 1.25
        },
        {
          "value": -0.005,
          "residual": 0.5
        },
        {
          "value": -0.0080681,
          "residual": 1.5e-07
        }
      ]
    }
  ],
  "stages": [
    {
      "id": "burn1",
      "end": {
        "time_s": 120,
        "speed_km_s": 2.1815,
        "flight_path_angle_rad": 0.75,
        "altitude_km": 45.25,
        "range_km": 30.5,
        "mass_kg": 60000
      }
    },
    {
      "id": "coast1",
      "end": {
        "time_s": 130,
        "speed_km_s": 2.10025,
        "flight_path_angle_rad": 0.5,
        "altitude_km": 64,
        "range_km": 52,
        "mass_kg": 60000
      }
    }
  ],
  "final": {
    "time_s": 130,
    "speed_km_s": 2.10025,
    "flight_path_angle_rad": 0.5,
    "altitude_km": 64,
    "range_km": 52,
    "mass_kg": 60000
  },
  )";
  EXPECT_EQ(own_part(summary_json(ok_summary(), two_stage_mission())), expected);
}

TEST(SummaryJson, DocumentIsClosedAndNewlineTerminated) {
  const std::string json = summary_json(ok_summary(), two_stage_mission());
  ASSERT_GE(json.size(), 3u);
  EXPECT_EQ(json.substr(json.size() - 2), "}\n");
  EXPECT_EQ(std::count(json.begin(), json.end(), '{'), std::count(json.begin(), json.end(), '}'));
  EXPECT_EQ(std::count(json.begin(), json.end(), '['), std::count(json.begin(), json.end(), ']'));
}

TEST(SummaryJson, FailedSummaryHasReasonStageTimeAndEveryIterateButNoFinal) {
  Summary summary;
  summary.mission = "unit-mission";
  summary.termination = Termination::ground_impact;
  summary.reason = "ground impact";
  summary.failed_stage = "coast1";
  summary.failed_time_s = 212.5;
  summary.targets.push_back({{"burn1.tilt.amplitude"}, false, {-0.02}, false, {std::nan("")}, {{{-0.001}, {1.25}}, {{-0.02}, {std::nan("")}}}});
  const std::string json = summary_json(summary, two_stage_mission());
  const std::string expected = std::string(R"({
  "mission": "unit-mission",
  "ascent_version": ")") + ASCENT_VERSION + R"(",
  "status": "failed",
  "termination": "ground_impact",
  "reason": "ground impact",
  "stage": "coast1",
  "time_s": 212.5,
  "targets": [
    {
      "vary": "burn1.tilt.amplitude",
      "value": -0.02,
      "converged": false,
      "residual": null,
      "iterations": [
        {
          "value": -0.001,
          "residual": 1.25
        },
        {
          "value": -0.02,
          "residual": null
        }
      ]
    }
  ],
  "stages": [],
  "final": null,
  )";
  EXPECT_EQ(own_part(json), expected);
}

TEST(SummaryJson, FailureWithoutAPlaceHasNoStageOrTime) {
  Summary summary;
  summary.mission = "unit-mission";
  summary.termination = Termination::max_iterations;
  summary.reason = "no convergence";
  const std::string json = summary_json(summary, two_stage_mission());
  EXPECT_NE(json.find("\"reason\": \"no convergence\""), std::string::npos);
  EXPECT_EQ(json.find("\"stage\":"), std::string::npos);
  EXPECT_EQ(json.find("\n  \"time_s\":"), std::string::npos);
}

TEST(SummaryJson, NonFiniteStateValuesAreNull) {
  Summary summary = ok_summary();
  summary.final->speed_m_s = std::nan("");
  summary.final->altitude_m = -INFINITY;
  const std::string json = own_part(summary_json(summary, two_stage_mission()));
  const std::string final_part = json.substr(json.find("\"final\""));
  EXPECT_NE(final_part.find("\"speed_km_s\": null"), std::string::npos) << final_part;
  EXPECT_NE(final_part.find("\"altitude_km\": null"), std::string::npos) << final_part;
}

TEST(SummaryJson, BudgetAndEventsOfTheFinalFlightInOutputUnits) {
  Summary summary = ok_summary();
  LossBudget budget;
  budget.ideal_delta_v_m_s = 9750.5;
  budget.gravity_loss_m_s = 1250.25;
  budget.drag_loss_m_s = 125.5;
  budget.steering_loss_m_s = 12.5;
  budget.back_pressure_loss_m_s = 50.0;
  budget.burns = {{"burn1", 9750.5}};
  summary.budget = budget;
  summary.events = FlightEvents{{35250.5, 70.5, "burn1"}, {4.5, 120.0, "burn1"}, {-512.25, 30.0, "burn1"}};
  const std::string json = own_part(summary_json(summary, two_stage_mission()));
  const std::string expected = R"(  "budget": {
    "ideal_delta_v_km_s": 9.7505,
    "gravity_loss_km_s": 1.25025,
    "drag_loss_km_s": 0.1255,
    "steering_loss_km_s": 0.0125,
    "back_pressure_loss_km_s": 0.05,
    "burns": [
      {
        "stage": "burn1",
        "ideal_delta_v_km_s": 9.7505
      }
    ]
  },
  "events": {
    "max_dynamic_pressure": {
      "value_pa": 35250.5,
      "time_s": 70.5,
      "stage": "burn1"
    },
    "max_acceleration": {
      "value_g": 4.5,
      "time_s": 120,
      "stage": "burn1"
    },
    "max_q_alpha": {
      "value_pa_rad": -512.25,
      "time_s": 30,
      "stage": "burn1"
    }
  },
  )";
  const std::size_t at = json.find("  \"budget\"");
  ASSERT_NE(at, std::string::npos) << json;
  EXPECT_EQ(json.substr(at), expected);
}

}  // namespace
}  // namespace ascent
