// The scaled problem the solvers see (solve/scaled_problem.h), the feasibility phase
// (solve/feasibility_phase.h) and both solver adapters (solve/nlp_solvers.h), each on its own,
// and one test per review fix of eba3a2d. The missions are the Table 6 payload optimisation
// (missions/vehicle/table6-optimal-payload.yaml, a planar flight of about 0.1 ms) and RALLY 6
// problem 3 in vacuum (missions/rally6/problem-3-vacuum.yaml). Exact equalities where the code
// promises exact values (a start flown as written, a scale's floor, a tolerance over its scale);
// the solvers' tests assert what they promise: feasible to 1e-3 of each tolerance at the end.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "loader/load_mission.h"
#include "solve/feasibility_phase.h"
#include "solve/nlp_solvers.h"
#include "solve/scaled_problem.h"
#include "solve/solve_mission.h"

namespace ascent {
namespace {

const std::string kTable6 = std::string(ASCENT_SOURCE_DIR) + "/missions/vehicle/table6-optimal-payload.yaml";
const std::string kVacuum = std::string(ASCENT_SOURCE_DIR) + "/missions/rally6/problem-3-vacuum.yaml";

TEST(ScaledProblem, TheStartIsFlownAtExactlyTheValuesWritten) {
  // 10000 lb is 4535.9237 kg; through [0, 1] and back it was 4535.923700000001 kg (eba3a2d).
  const MissionSettings m = load_mission_file(kTable6);
  const SolveObservers observers;
  ScaledProblem problem(m, observers);
  const std::vector<double> u = problem.start();
  const std::vector<double> x = problem.values_at(u);
  for (std::size_t j = 0; j < x.size(); ++j) EXPECT_EQ(x[j], m.optimize->vary[j].start) << m.optimize->vary[j].path;
  EXPECT_EQ(x[0], 4535.9237);
}

TEST(ScaledProblem, EachToleranceIsTheMissionsOverItsConstraintsScale) {
  // eba3a2d handed NLopt the tolerances scaled as the constraints are: altitude over the Earth's
  // radius, an angle over 1 rad, a speed over the circular speed at the surface sqrt(mu / R).
  const MissionSettings m = load_mission_file(kTable6);
  const SolveObservers observers;
  ScaledProblem problem(m, observers);
  const std::vector<double> t = problem.equality_tolerances();
  ASSERT_EQ(t.size(), 3u);
  const double R = m.environment.earth_radius_m, mu = m.environment.gravitational_parameter_m3_s2;
  EXPECT_EQ(t[0], m.optimize->constraints[0].tolerance / R);
  EXPECT_EQ(t[1], m.optimize->constraints[1].tolerance / 1.0);
  EXPECT_EQ(t[2], m.optimize->constraints[2].tolerance / std::sqrt(mu / R));
}

TEST(ScaledProblem, AnObjectiveNearZeroAtTheStartIsScaledByAThousandthOfItsKind) {
  // A vertical burn flies no range: maximising burn1's range from there would divide by 0 (the
  // scale was the start's value); the floor is 1e-3 of a length's scale, the Earth's radius.
  MissionSettings m = load_mission_file(kVacuum);
  m.targets.clear();
  m.expect.reset();
  m.stages[0].tilt.reset();
  OptimizeSettings o;
  o.objective = {true, ObjectiveKind::goal, GoalKind::range, 0};
  o.vary = {{"burn1.duration", 120.0, 100.0, 130.0}};
  m.optimize = o;
  const SolveObservers observers;
  ScaledProblem problem(m, observers);
  problem.start();
  ASSERT_TRUE(problem.last().measure.flew());
  ASSERT_LT(std::fabs(problem.last().measure.objective), 1e-6);  // cos(pi/2) of a vertical rise
  EXPECT_EQ(problem.objective_scale(), 1e-3 * m.environment.earth_radius_m);
  EXPECT_TRUE(std::isfinite(problem.last().objective));
}

TEST(ScaledProblem, AnExceptionInACallbackIsHeldAndRethrownAfterTheSolver) {
  // An interrupt may not cross a solver's C frames: guarded() holds it and says stop, and the
  // optimisation rethrows it once the solver has returned (eba3a2d: a held exception after the
  // last point was dropped). Here the progress observer throws at the third iteration.
  struct Interrupted : std::runtime_error {
    Interrupted() : std::runtime_error("interrupted") {}
  };
  const MissionSettings m = load_mission_file(kTable6);
  SolveObservers observers;
  observers.on_optimization_progress = [](const OptimizationProgress& p) {
    if (p.iteration == 3) throw Interrupted();
  };
  {
    ScaledProblem problem(m, observers);
    problem.start();
    EXPECT_TRUE(problem.guarded([] {}));
    EXPECT_FALSE(problem.guarded([] { throw Interrupted(); }));
    EXPECT_TRUE(problem.stopped());
    EXPECT_THROW(problem.rethrow_held(), Interrupted);
  }
  for (const char* method : {"slsqp", "ipopt"}) {
    MissionSettings with = m;
    with.optimize->method = std::string(method) == "ipopt" ? OptimizeMethod::ipopt : OptimizeMethod::slsqp;
    EXPECT_THROW(solve_mission(with, observers), Interrupted) << method;
  }
}

TEST(ScaledProblem, TheBudgetStopsAGradientPartWay) {
  // Four variables: a gradient is 8 flights; with 5 allowed the sixth throws, after the start
  // and four differences were flown and counted.
  MissionSettings m = load_mission_file(kTable6);
  m.optimize->max_evaluations = 5;
  const SolveObservers observers;
  ScaledProblem problem(m, observers);
  const std::vector<double> u = problem.start();
  EXPECT_FALSE(problem.guarded([&] { problem.at(u, true); }));
  EXPECT_TRUE(problem.budget_spent());
  EXPECT_EQ(problem.flights(), 5);
}

TEST(FeasibilityPhase, FromAFarStartTheWeightedGaussNewtonStepsMeetEveryConstraint) {
  // Table 6 from the shortest coast and the weakest steering: far outside the orbit asked. The
  // phase must end inside 1 % of each tolerance, in a few Jacobians (each about 9 flights).
  MissionSettings m = load_mission_file(kTable6);
  m.optimize->vary[1].start = -0.001;
  m.optimize->vary[3].start = 1.0;
  const SolveObservers observers;
  ScaledProblem problem(m, observers);
  std::vector<double> u = problem.start();
  ASSERT_GT(problem.last().worst_violation, 100.0);
  const FeasibilityEnd end = find_feasible_point(problem, u, 0.01);
  EXPECT_TRUE(end.feasible) << end.words;
  EXPECT_LE(problem.at(u, false).worst_violation, 0.01);
  EXPECT_LT(end.jacobians, 20);
}

// A solver adapter from the feasible start the phase finds: converged, and the last iterate is
// inside 1e-3 of each tolerance (the solvers' own tolerances, kSolverTolerance), to rounding.
void expect_converged_inside(OptimizeMethod method) {
  MissionSettings m = load_mission_file(kTable6);
  m.optimize->method = method;
  const SolveObservers observers;
  ScaledProblem problem(m, observers);
  std::vector<double> u = problem.start();
  find_feasible_point(problem, u, 0.01);
  const SolverEnd end = method == OptimizeMethod::ipopt ? run_ipopt(problem, u, 1e-9) : run_slsqp(problem, u, 1e-9);
  EXPECT_TRUE(end.converged) << end.words;
  ASSERT_TRUE(problem.last_iterate());
  EXPECT_LE(problem.last_iterate()->worst_violation, 0.01) << end.words;
  // The known optimum (the mission's expect: 5770.105 kg to 0.5 kg).
  EXPECT_NEAR(problem.last_iterate()->measure.objective, 5770.105, 0.5);
}

TEST(SlsqpSolver, ASecondRoundoffLimitedIsAnOptimumOnlyWhereTheRestartKeptTheObjective) {
  // eba3a2d: ROUNDOFF_LIMITED was taken as convergence wherever it came. Now only after a restart
  // from the last iterate that moves the scaled objective by at most the relative tolerance.
  EXPECT_TRUE(roundoff_at_optimum(-1.0, -1.0, 1e-9));
  EXPECT_TRUE(roundoff_at_optimum(-1.0, -1.0 - 0.9e-9, 1e-9));
  EXPECT_FALSE(roundoff_at_optimum(-1.0, -1.0 - 1.1e-9, 1e-9));  // still improving: not an optimum
  EXPECT_FALSE(roundoff_at_optimum(-1.0, -0.99, 1e-9));          // or worse
}

TEST(SlsqpSolver, FromTheFeasibleStartItConvergesInsideTheTolerances) { expect_converged_inside(OptimizeMethod::slsqp); }

TEST(IpoptSolver, FromTheFeasibleStartItConvergesInsideTheScaledTolerances) {
  // IPOPT was handed no tolerance of the user's (its constr_viol_tol of 1e-4 in the problem's
  // scales was 638 km of semi-major axis): now each constraint in units of its own.
  expect_converged_inside(OptimizeMethod::ipopt);
}

}  // namespace
}  // namespace ascent
