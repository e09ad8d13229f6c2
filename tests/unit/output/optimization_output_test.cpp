// An optimisation in summary.json, the text report and the failure line. Reference: the
// contract's keys (/work/shared/spec/interface.md, "Optimal ascent": `status`, `objective` with
// name and value, `iterations`, `evaluations`, `variables[]` with `path`, `value`, `min`, `max`,
// `at_bound`, `constraints[]` with `at`, the goal, `value`, `violation`), the file's conventions
// (SI where a key has no unit in its name, as a target's `value`; null for what is not a number),
// and the text report's layout of the targets' section. The mission and result are hand-built
// (optimization_fixture.h), so every expected number below is worked out from them by hand:
// 6700250 m is 6700.25 km, 250 m is 0.25 km, 4 x 9.80665 m/s^2 is 4 g.
#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "cli/exit_status.h"
#include "optimization_fixture.h"
#include "output/failure_message.h"
#include "output/summary_json.h"
#include "output/text_report.h"

namespace ascent {
namespace {

using testing::infeasible_summary;
using testing::optimal_summary;
using testing::optimise_mission;

// The summary's `optimization` object, from its key to the key after it.
std::string optimization_part(const std::string& json) {
  const std::size_t from = json.find("  \"optimization\": ");
  const std::size_t to = json.find("  \"stages\": ", from);
  EXPECT_NE(from, std::string::npos) << json;
  EXPECT_NE(to, std::string::npos) << json;
  return json.substr(from, to - from);
}

TEST(OptimizationJson, HasTheContractsKeysInSIWithTheirUnits) {
  const std::string expected = R"(  "optimization": {
    "status": "optimal",
    "objective": {
      "name": "final_mass",
      "maximize": true,
      "value": 7480.25,
      "unit": "kg"
    },
    "iterations": 12,
    "evaluations": 340,
    "kkt_residual": 2.5e-06,
    "variables": [
      {
        "path": "burn1.duration",
        "value": 130,
        "min": 100,
        "max": 130,
        "at_bound": true,
        "multiplier": 1.5,
        "unit": "s"
      },
      {
        "path": "burn1.tilt.amplitude",
        "value": -0.0075,
        "min": -0.01,
        "max": 0,
        "at_bound": false,
        "multiplier": null,
        "unit": "rad/s"
      }
    ],
    "constraints": [
      {
        "at": "coast1",
        "goal": "semi_major_axis",
        "value": 6700250,
        "violation": 250,
        "tolerance": 1000,
        "met": true,
        "multiplier": -0.0005,
        "unit": "m"
      },
      {
        "at": "coast1",
        "goal": "perigee_altitude",
        "value": 185000,
        "violation": 0,
        "tolerance": 1,
        "met": true,
        "multiplier": -0.002,
        "unit": "m"
      },
      {
        "at": null,
        "goal": "max_dynamic_pressure",
        "value": 59000,
        "violation": 0,
        "tolerance": 0.06,
        "met": true,
        "multiplier": 0,
        "unit": "Pa"
      },
      {
        "at": null,
        "goal": "max_acceleration",
        "value": 39.2266,
        "violation": 0,
        "tolerance": 0.009576806640625,
        "met": true,
        "multiplier": 0,
        "unit": "m/s^2"
      }
    ]
  },
)";
  EXPECT_EQ(optimization_part(summary_json(optimal_summary(), optimise_mission())), expected);
}

TEST(OptimizationJson, HasNoTimingAndIsLeftOutWithoutAnOptimisation) {
  const std::string json = summary_json(optimal_summary(), optimise_mission());
  EXPECT_EQ(json.find("seconds"), std::string::npos) << "a timing would make summary.json differ run to run";
  Summary plain = optimal_summary();
  plain.optimization.reset();
  EXPECT_EQ(summary_json(plain, optimise_mission()).find("\"optimization\""), std::string::npos);
}

TEST(OptimizationJson, NonFiniteNumbersAreNullAndAGoalObjectiveNamesItsStage) {
  Summary summary = optimal_summary();
  summary.optimization->objective = "apogee_altitude";
  summary.optimization->objective_value = std::nan("");
  summary.optimization->constraints[0].value = INFINITY;
  MissionSettings mission = optimise_mission();
  mission.optimize->objective.kind = ObjectiveKind::goal;
  mission.optimize->objective.goal = GoalKind::apogee_altitude;
  mission.optimize->objective.at_stage_index = 0;
  const std::string part = optimization_part(summary_json(summary, mission));
  EXPECT_NE(part.find(R"("name": "apogee_altitude",
      "maximize": true,
      "at": "burn1",
      "value": null,
      "unit": "m")"),
            std::string::npos)
      << part;
  EXPECT_NE(part.find(R"("goal": "semi_major_axis",
        "value": null,)"),
            std::string::npos)
      << part;
}

TEST(OptimizationJson, AFailedOptimisationKeepsItsPointAndSaysWhy) {
  const std::string json = summary_json(infeasible_summary(), optimise_mission());
  EXPECT_NE(json.find("\"status\": \"failed\",\n  \"termination\": \"infeasible\",\n  \"reason\": "), std::string::npos)
      << json;
  const std::string part = optimization_part(json);
  EXPECT_NE(part.find("\"status\": \"infeasible\""), std::string::npos) << part;
  EXPECT_NE(part.find(R"("value": 178000,
        "violation": 2000,
        "tolerance": 1,
        "met": false,)"),
            std::string::npos)
      << part;
}

// The section between the status line and the burnout table.
std::string section_of(const std::string& report) {
  const std::size_t from = report.find("optimisation: ");
  const std::size_t to = report.find("burnout, at the end");
  EXPECT_NE(from, std::string::npos) << report;
  EXPECT_NE(to, std::string::npos) << report;
  return report.substr(from, to - from);
}

TEST(OptimizationText, SectionReadsLikeTheTargets) {
  // Variables in SI as a target's values; constraints in the burnout table's units (km), an
  // acceleration in g as `events` has it; at bound names the bound. The multipliers per the
  // report's unit: -0.0005 kg/m is -0.5 kg/km, -0.002 kg/m is -2 kg/km, per kPa and per g for the
  // limits (inactive: 0); the duration at its max, 1.5 kg/s.
  const std::string expected =
      "optimisation: maximize final_mass: optimal, 12 iterations, 340 flights\n"
      "  kkt_residual = 2.5e-06\n"
      "  final_mass = 7480.25 kg\n"
      "  variable                      value          min      max  at bound  multiplier\n"
      "  burn1.duration                130 s        100 s    130 s  max         1.5 kg/s\n"
      "  burn1.tilt.amplitude  -0.0075 rad/s  -0.01 rad/s  0 rad/s  no\n"
      "  constraint                                 value  violation       tolerance  met  multiplier\n"
      "  semi_major_axis = 6700 km at coast1   6700.25 km    0.25 km            1 km  yes  -0.5 kg/km\n"
      "  perigee_altitude >= 180 km at coast1      185 km       0 km        0.001 km  yes    -2 kg/km\n"
      "  max_dynamic_pressure <= 60000 Pa        59000 Pa       0 Pa         0.06 Pa  yes    0 kg/kPa\n"
      "  max_acceleration <= 8 g                      4 g        0 g  0.0009765625 g  yes      0 kg/g\n"
      "\n";
  const std::string report = text_report(optimal_summary(), optimise_mission());
  EXPECT_EQ(report.substr(0, report.find('\n')), "unit-optimise: ok");
  EXPECT_EQ(section_of(report), expected);
  EXPECT_EQ(report.find("ms per flight"), std::string::npos) << "stdout is a result, not a timing";
}

TEST(OptimizationText, AnInfeasibleResultIsTheLeastInfeasiblePoint) {
  Summary summary = infeasible_summary();
  summary.stages = optimal_summary().stages;
  const std::string report = text_report(summary, optimise_mission());
  const std::string section = section_of(report);
  EXPECT_NE(section.find("optimisation: maximize final_mass: infeasible, 12 iterations, 340 flights\n"
                         "  final_mass = 7480.25 kg; the least infeasible point found\n"),
            std::string::npos)
      << section;
  EXPECT_NE(section.find("  perigee_altitude >= 180 km at coast1      178 km       2 km        0.001 km  no            -\n"),
            std::string::npos)
      << section;
}

TEST(OptimizationText, ABoundOnBothSidesAndAResultWithoutItsSettings) {
  MissionSettings mission = optimise_mission();
  mission.optimize->constraints[1].max = 200000.0;
  EXPECT_NE(text_report(optimal_summary(), mission).find("  180 km <= perigee_altitude <= 200 km at coast1  "),
            std::string::npos);
  // Shown against a mission whose block does not list these constraints: each is its goal and
  // stage, the numbers still in their units.
  mission.optimize->constraints.pop_back();
  const std::string report = text_report(optimal_summary(), mission);
  EXPECT_NE(report.find("  semi_major_axis at coast1   6700.25 km"), std::string::npos) << report;
  EXPECT_NE(report.find("  max_acceleration                   4 g"), std::string::npos) << report;
}

TEST(OptimizationFailure, InfeasibleNamesTheWorstConstraintAndExitsOne) {
  Summary summary = infeasible_summary();
  EXPECT_EQ(failure_message(summary),
            "unit-optimise: optimisation failed: no point meets every constraint; the least infeasible misses "
            "perigee_altitude at coast1 by 2 km (tolerance 0.001 km)");
  EXPECT_EQ(outcome_of(summary).exit_status, exit_failed);
  // The optimiser's own sentence, when it gives one, is the reason.
  summary.reason = "SLSQP: positive directional derivative in the line search";
  summary.termination = Termination::not_optimal;
  summary.optimization->status = "failed";
  const Outcome outcome = outcome_of(summary);
  EXPECT_EQ(outcome.exit_status, exit_failed);
  EXPECT_EQ(outcome.message, "unit-optimise: optimisation failed: SLSQP: positive directional derivative in the line search");
  summary.reason.clear();
  EXPECT_EQ(failure_description(summary), "optimisation failed: not_optimal (optimiser status failed)");
}

TEST(OptimizationFailure, AFlightThatFailedIsStillAFlightFailure) {
  Summary summary = infeasible_summary();
  summary.termination = Termination::ground_impact;
  summary.reason = "ground impact";
  summary.failed_stage = "coast1";
  EXPECT_EQ(failure_description(summary), "flight failed in stage coast1: ground impact");
}

}  // namespace
}  // namespace ascent
