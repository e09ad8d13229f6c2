// One sweep case (sweep/case_runner.h) against the solve the loader path gives.
// Reference values: `ascent solve --set PATH=VALUE` is load_mission_file with that override, then
// solve_mission; a case writing the same value into the loaded settings must give the same target
// values and final state bit for bit (the contract: a shell loop of `solve --set` and a sweep give
// the same converged values), so the reference is computed that way here and compared with ==.
// Failures: a tilt window that no longer fits its stage, mass exhausted, a secant that runs out of
// updates, a stage that begins heavier than the one before it ends, each a failed outcome with its
// reason (stage_out_of_range's, staging_out_of_range's and the solve's own words).
// The vehicle form: a burn's duration derives the later stages' masses again, as --set does.
// Allocation: the case's heap allocations are counted with the step count multiplied by ten and
// the trial count unchanged; they must be equal (nothing is allocated per step).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "solve/solve_mission.h"
#include "flight/flight_plan.h"
#include "loader/load_mission.h"
#include "physics/rotating_earth.h"
#include "sweep/case_runner.h"
#include "sweep_test_support.h"

namespace {

// Counts operator new calls on this thread while `counting` is set.
thread_local bool counting = false;
thread_local std::size_t allocations = 0;

}  // namespace

void* operator new(std::size_t size) {
  if (counting) ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

using namespace ascent;
using namespace ascent::sweep;
using ascent::testing::report_mission;

struct Reference {
  std::vector<double> targets;
  StateRecord final;
};

Reference solved(const MissionSettings& mission) {
  const Summary summary = solve_mission(mission);
  EXPECT_TRUE(summary.ok()) << summary.reason;
  Reference r;
  for (const TargetResult& t : summary.targets) r.targets.push_back(t.values[0]);
  r.final = summary.final.value_or(StateRecord{});
  return r;
}

void expect_same(const CaseOutcome& got, const Reference& want, const std::string& what) {
  ASSERT_TRUE(got.ok) << what << ": " << got.reason;
  EXPECT_EQ(got.target_values, want.targets) << what;
  EXPECT_EQ(got.final.time_s, want.final.time_s) << what;
  EXPECT_EQ(got.final.speed_m_s, want.final.speed_m_s) << what;
  EXPECT_EQ(got.final.flight_path_angle_rad, want.final.flight_path_angle_rad) << what;
  EXPECT_EQ(got.final.altitude_m, want.final.altitude_m) << what;
  EXPECT_EQ(got.final.range_m, want.final.range_m) << what;
  EXPECT_EQ(got.final.mass_kg, want.final.mass_kg) << what;
}

Reference solved_with(const std::string& mission, const std::vector<Override>& sets) {
  return solved(report_mission(mission, sets));
}

TEST(CaseRunner, GivesWhatSolveWithSetGives) {
  const MissionSettings run1 = report_mission("problem-1");
  const SweepPlan plan = make_sweep_plan(
      run1, {"burn1.duration=119.5s,2min", "environment.earth_radius=6378.145km,6400 km", "targets.1.flight_path_angle=0,0.01"},
      std::nullopt, 0);
  std::atomic<bool> stop{false};
  CaseRunner runner(run1, plan, stop);
  const char* durations[] = {"119.5 s", "2 min"};
  const char* radii[] = {"6378.145 km", "6400 km"};
  const char* goals[] = {"0", "0.01"};
  for (std::uint64_t c = 1; c <= plan.case_count; ++c) {
    const std::uint64_t i = (c - 1) / 4, j = (c - 1) / 2 % 2, k = (c - 1) % 2;
    const std::vector<Override> sets = {
        {"burn1.duration", durations[i]}, {"environment.earth_radius", radii[j]}, {"targets.1.flight_path_angle", goals[k]}};
    expect_same(runner.solve(c), solved_with("problem-1", sets), "case " + std::to_string(c));
  }
}

TEST(CaseRunner, DurationTargetsOfLaterStagesMoveWithAnEarlierDuration) {
  const MissionSettings p4 = report_mission("problem-4");  // two duration targets
  const SweepPlan plan = make_sweep_plan(p4, {"burn2.duration=149.5,152"}, std::nullopt, 0);
  std::atomic<bool> stop{false};
  CaseRunner runner(p4, plan, stop);
  expect_same(runner.solve(1), solved_with("problem-4", {{"burn2.duration", "149.5"}}), "burn2 149.5 s");
  expect_same(runner.solve(2), solved_with("problem-4", {{"burn2.duration", "152"}}), "burn2 152 s");
}

// VehicleDurationLeftTheStagesStale (fixed): in the vehicle form a case's burn duration was written
// into the stage alone, so the later stages kept the masses of a full burn and a burn longer than
// its propellant flew. It now goes into the vehicle's plan and the stages are derived again, as
// the loader does for --set; the values the vehicle sets cannot be varied at all.
TEST(CaseRunner, VehicleDurationsDeriveTheStagesAgain) {
  const MissionSettings t6 = ascent::testing::vehicle_mission("table6-problem-1");
  const SweepPlan plan = make_sweep_plan(t6, {"burn1.duration=100 s,110 s,125 s"}, std::nullopt, 0);
  std::atomic<bool> stop{false};
  CaseRunner runner(t6, plan, stop);
  expect_same(runner.solve(1), solved(ascent::testing::vehicle_mission("table6-problem-1", {{"burn1.duration", "100 s"}})),
              "burn1 100 s");
  expect_same(runner.solve(2), solved(ascent::testing::vehicle_mission("table6-problem-1", {{"burn1.duration", "110 s"}})),
              "burn1 110 s");
  const CaseOutcome& too_long = runner.solve(3);
  EXPECT_FALSE(too_long.ok);
  EXPECT_EQ(too_long.reason.rfind("the vehicle cannot fly: burn1.duration: burning 124727 kg of first's 119748 kg", 0), 0u)
      << too_long.reason;
  EXPECT_EQ(ascent::testing::input_error_of([&] { make_sweep_plan(t6, {"burn1.mass_flow=900 kg/s"}, std::nullopt, 0); }),
            "--vary: burn1.mass_flow: found a value derived from the vehicle, expected vehicle.payload, a stage's "
            "duration or tilt, or another value of the mission: in the vehicle form the stages' masses, flows, "
            "thrusts and diameters come from the vehicle");
}

TEST(CaseRunner, FailuresAreOutcomesWithTheirReasons) {
  const MissionSettings run1 = report_mission("problem-1");
  const SweepPlan plan = make_sweep_plan(
      run1, {"burn1.duration=30,120", "burn1.mass_flow=2200lb/s,4000 lb/s", "targets.1.max_iterations=1,50"},
      std::nullopt, 0);
  std::atomic<bool> stop{false};
  CaseRunner runner(run1, plan, stop);
  // Case 1: a 30 s burn1 no longer holds its tilt window (10 s + 25 s).
  EXPECT_FALSE(runner.solve(1).ok);
  EXPECT_EQ(runner.outcome().reason, "burn1: tilt window ending at 35 s no longer fits the stage's 30 s");
  // Case 7: 4000 lb/s for 120 s burns more than the vehicle holds.
  EXPECT_FALSE(runner.solve(7).ok);
  EXPECT_NE(runner.outcome().reason.find("burn1: mass at the end of the stage would be"), std::string::npos);
  // Case 5: Run 1 with one secant update allowed does not converge.
  EXPECT_FALSE(runner.solve(5).ok);
  EXPECT_NE(runner.outcome().reason.find("target 1 (burn1.tilt.amplitude) failed: no convergence in 1 secant updates"),
            std::string::npos);
  // Case 6 is Run 1 itself and converges; the failures before it left nothing behind.
  EXPECT_TRUE(runner.solve(6).ok) << runner.outcome().reason;
}

// Problem 1's burn1 ends with exactly coast1's initial mass (136000 lb), so each second more of
// burn1 at 2200 lb/s has coast1 begin 2200 lb = 997.903 kg heavier than burn1 ends: a failed row
// saying by how much, not a flight of a vehicle that gained mass. A shorter burn is a drop, fine.
TEST(Regression, SweepCaseWhoseMassGrowsAtStagingIsAFailedRow) {
  const MissionSettings run1 = report_mission("problem-1");
  const SweepPlan plan = make_sweep_plan(run1, {"burn1.duration=121 s,119 s"}, std::nullopt, 0);
  std::atomic<bool> stop{false};
  CaseRunner runner(run1, plan, stop);
  EXPECT_FALSE(runner.solve(1).ok);
  EXPECT_EQ(runner.outcome().reason, "coast1 begins with 61688.6 kg, 997.903 kg more than burn1 ends with");
  EXPECT_TRUE(runner.solve(2).ok) << runner.outcome().reason;
}

TEST(CaseRunner, AbandonsACaseWhenTheSweepStops) {
  const MissionSettings run1 = report_mission("problem-1");
  const SweepPlan plan = make_sweep_plan(run1, {"burn1.duration=120"}, std::nullopt, 0);
  std::atomic<bool> stop{true};
  CaseRunner runner(run1, plan, stop);
  std::string row;
  EXPECT_THROW(runner.append_row(1, row), CaseAbandoned);
}

TEST(CaseRunner, AllocatesNothingPerStep) {
  auto allocations_of_one_case = [](int interval_factor, std::size_t& trials) {
    std::vector<Override> sets;
    const MissionSettings base = report_mission("problem-1");
    for (const StageSettings& s : base.stages) sets.push_back({s.id + ".intervals", std::to_string(s.intervals * interval_factor)});
    const MissionSettings mission = report_mission("problem-1", sets);
    const SweepPlan plan = make_sweep_plan(mission, {"burn1.duration=120"}, std::nullopt, 0);
    std::atomic<bool> stop{false};
    CaseRunner runner(mission, plan, stop);
    std::string row;
    runner.append_row(1, row);  // the first case sizes the runner's buffers
    row.clear();
    allocations = 0;
    counting = true;
    runner.append_row(1, row);
    counting = false;
    trials = solve_mission(mission).targets.front().iterations.size();
    return allocations;
  };
  std::size_t trials_1 = 0, trials_10 = 0;
  const std::size_t coarse = allocations_of_one_case(1, trials_1);
  const std::size_t fine = allocations_of_one_case(10, trials_10);
  ASSERT_EQ(trials_1, trials_10) << "the comparison needs the same number of trials";
  EXPECT_GT(coarse, 0u);  // the counter counts (the solve allocates per trial)
  EXPECT_EQ(fine, coarse) << "70 and 700 steps per flight";
}

}  // namespace

// VaryMissedVehicleAndLaunchSitePaths (fixed): --vary resolved its paths by a list of its own, so
// vehicle.STAGE_ID.FIELD and launch_site.FIELD, which --set takes, were "no number at" for a
// sweep. Both now resolve through the field table (loader/number_paths.h); a case gives what
// `solve --set` gives, bit for bit.
TEST(Regression, VaryMissedVehicleAndLaunchSitePaths) {
  const MissionSettings t6 = ascent::testing::vehicle_mission("table6-problem-1");
  const SweepPlan plan = make_sweep_plan(t6, {"vehicle.first.isp=300 s,305 s"}, std::nullopt, 0);
  std::atomic<bool> stop{false};
  CaseRunner runner(t6, plan, stop);
  expect_same(runner.solve(1), solved(ascent::testing::vehicle_mission("table6-problem-1", {{"vehicle.first.isp", "300 s"}})),
              "isp 300 s");
  expect_same(runner.solve(2), solved(ascent::testing::vehicle_mission("table6-problem-1", {{"vehicle.first.isp", "305 s"}})),
              "isp 305 s");

  const MissionSettings fig7 = report_mission("fig7-two-goals");
  const SettingsPath latitude = resolve_settings_path(fig7, "launch_site.latitude");
  EXPECT_EQ(latitude.kind, units::Kind::angle);
  MissionSettings moved = fig7;
  write_value(moved, latitude, 0.5);
  EXPECT_EQ(moved.launch_site->latitude_rad, 0.5);
  EXPECT_EQ(read_value(moved, latitude), 0.5);
}

// The 3-D right-hand side (physics/rotating_earth.h) allocates nothing, whatever steers it: the
// tilt in the launch plane, an attitude table, the vertical rise. It lives here because this
// binary's one counting operator new is in this file.
TEST(RotatingEarthRightHandSide, AllocatesNothing) {
  // The fixture steers burn1 by pitch and heading tables and burn2 by pitch; coast1 gets a tilt.
  // (Loaded, not built here: vectors built in this file's functions make GCC mistake the counting
  // operator new's malloc for a mismatch with its free.)
  MissionSettings m =
      load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/tests/fixtures/good/rotating-earth-attitude.yaml");
  m.stages[1].tilt = TiltSettings{-0.001, 10.0, 30.0};  // open at t = 20 s below
  const FlightPlan plan = make_flight_plan(m, m.stages);
  EciState x = eci_launch_state(m.environment, plan.frame);
  x.velocity_m_s = x.velocity_m_s + Vec3{10.0, 20.0, 30.0};
  allocations = 0;
  counting = true;
  for (std::size_t i = 0; i < plan.stages.size(); ++i) {
    for (double t : {0.0, 20.0, 50.0}) {
      x.vertical_rise = t == 0.0 ? 1.0 : 0.0;
      const EciState d = eci_equations_of_motion(plan.stages[i].model, m.environment, plan.frame, t, x);
      x.position_m = x.position_m + 1e-3 * d.velocity_m_s;
    }
  }
  counting = false;
  EXPECT_EQ(allocations, 0u);
}
