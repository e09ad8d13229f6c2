// The sweep rows of an optimise mission. Reference: the contract ("Optimal ascent": a row has
// `objective_value`, then one `value_PATH` column per variable, then the final columns; "Sweeps":
// SI values, a failed row leaves its value columns empty). The summary is hand-built
// (optimization_fixture.h), so the row's numbers are its own, with the final state in km as
// every sweep row has it.
#include <cmath>

#include <gtest/gtest.h>

#include "optimization_fixture.h"
#include "sweep/sweep_csv.h"
#include "sweep/sweep_plan.h"

namespace {

using namespace ascent;
using namespace ascent::sweep;

TEST(OptimiseSweepCsv, HeaderHasTheObjectiveThenAValueColumnPerVariable) {
  const MissionSettings m = ascent::testing::optimise_mission();
  const SweepPlan plan = make_sweep_plan(m, {"burn1.tilt.start=10,12"}, std::nullopt, 0);
  EXPECT_EQ(sweep_csv_header(m, plan),
            "case,burn1.tilt.start,status,reason,objective_value,value_burn1.duration,value_burn1.tilt.amplitude,"
            "final_time_s,final_speed_km_s,final_flight_path_angle_rad,final_altitude_km,final_range_km,final_mass_kg\n");
  EXPECT_EQ(result_value_columns(m), 3u);
}

TEST(OptimiseSweepCsv, OkRowTakesItsValuesFromTheOptimisation) {
  const MissionSettings m = ascent::testing::optimise_mission();
  const Summary summary = ascent::testing::optimal_summary();
  CaseOutcome ok;
  ok.ok = true;
  result_values(summary, m, ok.target_values);
  EXPECT_EQ(ok.target_values, (std::vector<double>{7480.25, 130.0, -0.0075}));
  ok.final = *summary.final;
  std::string row;
  append_sweep_row(row, 3, {12.0}, result_value_columns(m), ok);
  EXPECT_EQ(row, "3,12,ok,,7480.25,130,-0.0075,140,2.10025,0.5,64,52,7480.25\n");
}

TEST(OptimiseSweepCsv, FailedRowLeavesEveryValueEmpty) {
  const MissionSettings m = ascent::testing::optimise_mission();
  CaseOutcome failed;
  failed.reason = "optimisation failed: no point meets every constraint";
  std::string row;
  append_sweep_row(row, 4, {12.0}, result_value_columns(m), failed);
  // Three result columns, five final ones and the extra: nine empty fields.
  EXPECT_EQ(row, "4,12,failed,optimisation failed: no point meets every constraint,,,,,,,,,\n");
}

TEST(OptimiseSweepCsv, ASummaryWithoutTheResultLeavesItsColumnsEmpty) {
  // Never expected of a solve that ended ok; the row keeps the header's width regardless.
  const MissionSettings m = ascent::testing::optimise_mission();
  Summary summary = ascent::testing::optimal_summary();
  summary.optimization.reset();
  std::vector<double> values;
  result_values(summary, m, values);
  ASSERT_EQ(values.size(), 3u);
  for (double v : values) EXPECT_TRUE(std::isnan(v));
}

}  // namespace
