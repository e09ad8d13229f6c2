// Case numbering, grids, samples and shards (sweep/sweep_plan.h), and the CSV rows
// (sweep/sweep_csv.h). Reference: the contract ("Sweeps"): the last list/range varies fastest;
// case (g - 1) N + s; shard K of N runs floor((K-1) M/N) + 1 ... floor(K M/N); RFC 4180 quoting;
// the header's column order; a failed row leaves its value columns empty. Expected grids and
// shard bounds are worked out by hand from those rules. Tolerances: none (exact).
#include <gtest/gtest.h>

#include "sweep/draws.h"
#include "sweep/sweep_csv.h"
#include "sweep/sweep_plan.h"
#include "sweep_test_support.h"

namespace {

using namespace ascent;
using namespace ascent::sweep;
using ascent::testing::input_error_of;
using ascent::testing::report_mission;

TEST(SweepPlan, GridVariesTheLastListFastest) {
  const MissionSettings m = report_mission("problem-1");
  const SweepPlan plan = make_sweep_plan(m, {"burn1.duration=118,119", "burn1.tilt.start=5:15:5"}, std::nullopt, 0);
  EXPECT_EQ(plan.case_count, 6u);
  const double expected[6][2] = {{118, 5}, {118, 10}, {118, 15}, {119, 5}, {119, 10}, {119, 15}};
  std::vector<double> values;
  for (std::uint64_t c = 1; c <= 6; ++c) {
    plan.case_values(c, values);
    EXPECT_EQ(values, (std::vector<double>{expected[c - 1][0], expected[c - 1][1]})) << "case " << c;
  }
}

TEST(SweepPlan, SamplesNumberCasesWithinEachGridPoint) {
  const MissionSettings m = report_mission("problem-1");
  const SweepPlan plan = make_sweep_plan(m, {"burn1.duration=118,119", "burn2.duration=normal(150,2)"}, 3, 77);
  EXPECT_EQ(plan.case_count, 6u);
  std::vector<double> values;
  for (std::uint64_t c = 1; c <= 6; ++c) {
    plan.case_values(c, values);
    EXPECT_EQ(values[0], c <= 3 ? 118.0 : 119.0) << "case " << c;  // grid point g = (c - 1)/3 + 1
    EXPECT_EQ(values[1], 150.0 + 2.0 * normal_draw(77, c, 2)) << "case " << c;  // column 2, drawn per case
  }
}

TEST(SweepPlan, RejectsWhatTheContractForbids) {
  const MissionSettings m = report_mission("problem-1");
  EXPECT_NE(input_error_of([&] { make_sweep_plan(m, {}, std::nullopt, 0); }), "no error");
  EXPECT_NE(input_error_of([&] { make_sweep_plan(m, {"burn1.duration=1,2", "burn1.duration=3"}, std::nullopt, 0); })
                .find("a second --vary of this path"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] { make_sweep_plan(m, {"burn1.duration=normal(120,1)"}, std::nullopt, 0); })
                .find("without --samples"),
            std::string::npos);
  // 40000 x 40000 points: more than 10^9 cases.
  EXPECT_NE(input_error_of([&] {
              make_sweep_plan(m, {"burn1.duration=1:40000:1", "burn2.duration=1:40000:1"}, std::nullopt, 0);
            }).find("at most 1000000000 cases"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] { make_sweep_plan(m, {"burn1.duration=1:1000:1"}, 1000001, 0); }), "no error");
}

TEST(SweepPlan, ShardsPartitionTheCasesInOrder) {
  EXPECT_EQ(shard_cases(10, 1, 3).first, 1u);
  EXPECT_EQ(shard_cases(10, 1, 3).last, 3u);   // floor(10/3)
  EXPECT_EQ(shard_cases(10, 2, 3).first, 4u);
  EXPECT_EQ(shard_cases(10, 2, 3).last, 6u);   // floor(20/3)
  EXPECT_EQ(shard_cases(10, 3, 3).last, 10u);
  EXPECT_EQ(shard_cases(2, 1, 5).size(), 0u);  // more shards than cases: some are empty
  for (std::uint64_t m = 0; m <= 25; ++m) {
    for (std::uint64_t n = 1; n <= 8; ++n) {
      std::uint64_t next = 1;
      for (std::uint64_t k = 1; k <= n; ++k) {
        const CaseRange r = shard_cases(m, k, n);
        EXPECT_EQ(r.first, next) << m << " cases, shard " << k << "/" << n;
        next = r.first + r.size();
      }
      EXPECT_EQ(next, m + 1) << m << " cases in " << n << " shards";
    }
  }
  EXPECT_EQ(shard_cases(1000000000, 1000000000, 1000000000).first, 1000000000u);  // no overflow
}

TEST(SweepCsv, QuotesByRfc4180AndLeavesFailedValuesEmpty) {
  std::string field;
  append_csv_field(field, "plain");
  append_csv_field(field, "|a, \"b\"|");
  EXPECT_EQ(field, "plain\"|a, \"\"b\"\"|\"");

  const MissionSettings m = report_mission("problem-4");  // two targets
  const SweepPlan plan = make_sweep_plan(m, {"burn1.duration=120"}, std::nullopt, 0);
  EXPECT_EQ(sweep_csv_header(m, plan),
            "case,burn1.duration,status,reason,target1_value,target2_value,final_time_s,final_speed_km_s,"
            "final_flight_path_angle_rad,final_altitude_km,final_range_km,final_mass_kg\n");
  CaseOutcome failed;
  failed.reason = "flight failed: ground impact (altitude -1 km, speed 2 km/s)";
  std::string row;
  append_sweep_row(row, 7, {120.5}, 2, failed);
  EXPECT_EQ(row, "7,120.5,failed,\"flight failed: ground impact (altitude -1 km, speed 2 km/s)\",,,,,,,,\n");

  CaseOutcome ok;
  ok.ok = true;
  ok.target_values = {15.5, 1e-7};
  ok.final = {290.0, 8424.0, 1.5e-7, 89520.0, 794000.0, 4535.9237};
  row.clear();
  append_sweep_row(row, 8, {120.0}, 2, ok);
  EXPECT_EQ(row, "8,120,ok,,15.5,1e-07,290,8.424,1.5e-07,89.52,794,4535.9237\n");
}

}  // namespace
