// The maxima of q and of the sensed acceleration located within the integrator's steps
// (solve/located_peaks.h). The reference is the same trajectory sampled densely: flown again with
// output every 1 ms (integrator.output_step, the dense output of dopri5, on the same steps), whose largest row can only fall short of the true maximum, by at most the
// curvature over half a millisecond: q'' ~ 1e3 Pa/s^2 at max q gives 1e-4 Pa. The located
// maximum must lie at or above that sample (within the interpolant's error, 1e-3 Pa here) and
// above every step's own sample, which is what `events` reported before (Delta III's 50 kPa bound
// read 49 999.93 Pa while the trajectory peaked at 50 021.8 Pa).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "loader/load_mission.h"
#include "solve/optimization_point.h"
#include "solve/solve_mission.h"

namespace ascent {
namespace {

struct Flown {
  Summary summary;
  double largest_row_q_pa = 0.0;
  double largest_row_g = 0.0;
};

Flown fly(const std::string& file, std::vector<Override> sets) {
  MissionSettings m = load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/missions/" + file, sets);
  m.targets.clear();
  m.optimize.reset();
  m.expect.reset();
  Flown f;
  SolveObservers observers;
  observers.on_trajectory = [&f](const TrajectoryRow& row) {
    f.largest_row_q_pa = std::max(f.largest_row_q_pa, row.dynamic_pressure_pa);
    f.largest_row_g = std::max(f.largest_row_g, row.acceleration_g);
  };
  f.summary = solve_mission(m, observers);
  EXPECT_TRUE(f.summary.ok()) << f.summary.reason;
  return f;
}

void expect_located(const std::string& file) {
  const Flown steps = fly(file, {});
  const Flown dense = fly(file, {{"integrator.output_step", "0.001 s"}});
  const Peak& q = steps.summary.events->max_dynamic_pressure_pa;
  EXPECT_GE(q.value, steps.largest_row_q_pa) << file;
  EXPECT_GE(q.value, dense.largest_row_q_pa - 1e-3) << file;
  EXPECT_LE(q.value, dense.largest_row_q_pa + 1e-3 + 1e-8 * q.value) << file;
  // The step samples missed the peak by more than the tolerance of this test, or it proves nothing.
  EXPECT_GT(q.value - steps.largest_row_q_pa, 1e-2) << file;
  const Peak& g = steps.summary.events->max_acceleration_g;
  EXPECT_GE(g.value, steps.largest_row_g) << file;
  EXPECT_GE(g.value, dense.largest_row_g - 1e-9) << file;
}

TEST(LocatedPeaks, DeltaIiiMaxQLiesBetweenItsStepsAsTheDenseTrajectoryShows) {
  expect_located("benchmarks/delta-iii.yaml");
}


TEST(Regression, AMaxQBoundHeldAtTheStepsWasBrokenBetweenThem) {
  // Delta III optimised with max q <= 50 kPa (tolerance 1 Pa): sampled at the steps, the bound
  // read 49 999.93 Pa while the optimum re-flown with 0.01 s output peaked at 50 021.8 Pa, 437
  // tolerances over. Located within steps, the re-flown peak holds to the tolerance.
  MissionSettings m = load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/missions/benchmarks/delta-iii.yaml");
  m.expect.reset();
  OptimizeConstraint q;
  q.form = OptimizeConstraint::Form::limit;
  q.limit = FlightLimit::max_dynamic_pressure;
  q.value = 50000.0;
  q.tolerance = 1.0;
  m.optimize->constraints.push_back(q);
  SolveObservers parallel;
  parallel.gradient_jobs = 2;
  const Summary s = solve_mission(m, parallel);
  ASSERT_TRUE(s.ok()) << s.reason;
  ASSERT_EQ(s.optimization->status, "optimal");
  EXPECT_LE(s.optimization->constraints.back().value, 50000.0 + 1.0);
  EXPECT_GT(s.optimization->constraints.back().multiplier, 0.0);  // a looser bound would carry more mass

  std::optional<MissionSettings> at = mission_at_result(m, *s.optimization);
  ASSERT_TRUE(at);
  at->optimize.reset();
  at->integrator.output_step_s = 0.01;
  double largest = 0.0;
  SolveObservers rows;
  rows.on_trajectory = [&largest](const TrajectoryRow& row) { largest = std::max(largest, row.dynamic_pressure_pa); };
  const Summary reflown = solve_mission(*at, rows);
  ASSERT_TRUE(reflown.ok()) << reflown.reason;
  EXPECT_GT(largest, 49990.0);  // the bound is active: the peak sits on it
  EXPECT_LE(largest, 50000.0 + 1.0);
}

}  // namespace
}  // namespace ascent
