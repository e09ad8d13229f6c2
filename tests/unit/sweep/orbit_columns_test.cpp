// A 3-D mission's sweep rows end with the orbit of the final state (interface.md, "Dispersions
// and Monte Carlo statistics"): after final_mass_kg, final_inertial_speed_km_s,
// final_perigee_altitude_km, final_apogee_altitude_km, final_inclination_deg; planar rows are
// unchanged (sweep_plan_test holds their header and rows).
// Reference values: the same case solved as `ascent solve --set` solves it (load with the
// override, solve_mission), whose summary's final state and injection the row must carry in
// km, km, km and degrees (degrees_for_output, as summary.json writes inclination_deg): exact, the
// same doubles through the same arithmetic. The hand-built rows check the text itself.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include <fmt/format.h>

#include "loader/load_mission.h"
#include "output/degrees_output.h"
#include "solve/solve_mission.h"
#include "sweep/case_runner.h"
#include "sweep/sweep_csv.h"

namespace ascent {
namespace {

using namespace ascent::sweep;

const std::string kMission = std::string(ASCENT_SOURCE_DIR) + "/missions/rotating-earth/cape-canaveral-due-east.yaml";

TEST(OrbitColumns, A3DMissionsHeaderEndsWithTheOrbit) {
  const MissionSettings m = load_mission_file(kMission);
  const SweepPlan plan = make_sweep_plan(m, {"environment.density_scale=1.02"}, std::nullopt, 0);
  EXPECT_EQ(sweep_csv_header(m, plan),
            "case,environment.density_scale,status,reason,target1_value,final_time_s,final_speed_km_s,"
            "final_flight_path_angle_rad,final_altitude_km,final_range_km,final_mass_kg,final_inertial_speed_km_s,"
            "final_perigee_altitude_km,final_apogee_altitude_km,final_inclination_deg\n");
}

TEST(OrbitColumns, TheRowCarriesTheSolvesOwnOrbit) {
  const MissionSettings m = load_mission_file(kMission);
  const SweepPlan plan = make_sweep_plan(m, {"environment.density_scale=1.02"}, std::nullopt, 0);
  std::atomic<bool> stop{false};
  CaseRunner runner(m, plan, stop);
  std::string row;
  runner.append_row(1, row);
  const CaseOutcome& got = runner.outcome();
  ASSERT_TRUE(got.ok) << got.reason;

  const Summary want = solve_mission(load_mission_file(kMission, {{"environment.density_scale", "1.02"}}));
  ASSERT_TRUE(want.ok());
  ASSERT_EQ(want.injections.size(), 1u);
  EXPECT_EQ(got.inertial_speed_m_s, want.final->inertial_speed_m_s);
  EXPECT_EQ(got.perigee_altitude_m, want.injections[0].perigee_altitude_m);
  EXPECT_EQ(got.apogee_altitude_m, want.injections[0].apogee_altitude_m);
  EXPECT_EQ(got.inclination_rad, want.injections[0].inclination_rad);
  const std::string tail = fmt::format(",{},{},{},{}\n", want.final->inertial_speed_m_s / 1000.0,
                                       want.injections[0].perigee_altitude_m / 1000.0,
                                       want.injections[0].apogee_altitude_m / 1000.0,
                                       degrees_for_output(want.injections[0].inclination_rad));
  ASSERT_GT(row.size(), tail.size());
  EXPECT_EQ(row.substr(row.size() - tail.size()), tail) << row;
  // The density did act: the amplitude differs from the nominal mission's.
  EXPECT_NE(got.target_values.at(0), solve_mission(m).targets.at(0).values.at(0));
}

TEST(OrbitColumns, AFailedRowLeavesThemEmptyAndAnEscapeHasNoApogee) {
  CaseOutcome failed;
  failed.orbit_columns = true;
  failed.reason = "no lift-off";
  std::string row;
  append_sweep_row(row, 2, {1.5}, 1, failed);
  EXPECT_EQ(row, "2,1.5,failed,no lift-off,,,,,,,,,,,\n");  // 1 target, 6 final, 4 orbit columns

  CaseOutcome ok;
  ok.ok = true;
  ok.orbit_columns = true;
  ok.target_values = {-0.009};
  ok.final = {290.0, 8400.0, 0.0, 200000.0, 800000.0, 4535.9237};
  ok.inertial_speed_m_s = 11500.0;
  ok.perigee_altitude_m = 200000.0;
  ok.apogee_altitude_m = std::nan("");  // an escape
  ok.inclination_rad = M_PI / 6.0;
  row.clear();
  append_sweep_row(row, 3, {1.5}, 1, ok);
  EXPECT_EQ(row, "3,1.5,ok,,-0.009,290,8.4,0,200,800,4535.9237,11.5,200,,30\n");
}

}  // namespace
}  // namespace ascent
