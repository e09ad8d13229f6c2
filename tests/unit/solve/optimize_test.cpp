// The optimiser (solve/optimize.h) on problems whose optimum is known in closed form, and on the
// failures the contract documents.
//
// References: missions/rally6/problem-3-vacuum.yaml flown by dopri5 at 1e-12. In vacuum, after
// burn2 nothing but gravity acts, so the highest altitude the final coast can reach is the
// apoapsis of the Kepler orbit through the burnout state: r_a = a (1 + e) with a = -mu / (2 E),
// E = v^2/2 - mu/r and e^2 = 1 + 2 E h^2 / mu^2, h = r v cos(psi) (two-body mechanics; the same
// reference regression/test_problem3_vacuum uses for the coast time). The maximum is flat in the
// coast time (h(t) ~ h_a - g_a (t - t_a)^2 / 2), so the altitude is asserted to 1 mm, what the
// optimiser's relative tolerance of 1e-12 on a 633 km objective allows, and the time to 0.05 s,
// what the parabola's width gives for that. The other problems' optima are at a bound or where a
// single equality holds, which the secant target solves independently.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>
#include <thread>
#include <vector>

#include "loader/load_mission.h"
#include "solve/optimize.h"
#include "solve/scaled_problem.h"
#include "solve/solve_mission.h"

namespace ascent {
namespace {

const std::string kVacuum = std::string(ASCENT_SOURCE_DIR) + "/missions/rally6/problem-3-vacuum.yaml";

MissionSettings vacuum_mission() {
  MissionSettings m = load_mission_file(kVacuum, {{"integrator.method", "dopri5"}, {"integrator.tolerance", "1e-12"}});
  m.targets.clear();
  m.expect.reset();
  return m;
}

std::size_t stage_named(const MissionSettings& m, const std::string& id) {
  for (std::size_t i = 0; i < m.stages.size(); ++i)
    if (m.stages[i].id == id) return i;
  throw std::logic_error("no stage " + id);
}

// The apoapsis altitude of the Kepler orbit through a state of the planar model.
double apoapsis_altitude_m(const MissionSettings& m, const StateRecord& x) {
  const double mu = m.environment.gravitational_parameter_m3_s2, R = m.environment.earth_radius_m;
  const double r = R + x.altitude_m, v = x.speed_m_s;
  const double energy = v * v / 2.0 - mu / r, h = r * v * std::cos(x.flight_path_angle_rad);
  const double a = -mu / (2.0 * energy), e = std::sqrt(1.0 + 2.0 * energy * h * h / (mu * mu));
  return a * (1.0 + e) - R;
}

OptimizeConstraint goal_constraint(GoalKind goal, std::size_t at, double value, double tolerance) {
  OptimizeConstraint c;
  c.form = OptimizeConstraint::Form::equal;
  c.goal = goal;
  c.at_stage_index = at;
  c.value = value;
  c.tolerance = tolerance;
  return c;
}

TEST(Optimize, ACoastTimeMaximisesAltitudeAtTheKeplerApoapsis) {
  MissionSettings m = vacuum_mission();
  OptimizeSettings o;
  o.objective = {true, ObjectiveKind::goal, GoalKind::altitude, stage_named(m, "coast2")};
  o.vary = {{"coast2.duration", 100.0, 1.0, 2000.0}};
  o.tolerance = 1e-12;
  m.optimize = o;
  const Summary s = solve_mission(m);
  ASSERT_TRUE(s.ok()) << s.reason;
  ASSERT_TRUE(s.optimization);
  EXPECT_EQ(s.optimization->status, "optimal");

  const double apoapsis_m = apoapsis_altitude_m(m, s.stages[stage_named(m, "burn2")].end);
  EXPECT_NEAR(s.optimization->objective_value, apoapsis_m, 1e-3);
  EXPECT_NEAR(s.final->altitude_m, apoapsis_m, 1e-3);
  // At the apsis the flight path is level: psi falls at about g / v = 1.2e-3 rad/s there.
  EXPECT_NEAR(s.final->flight_path_angle_rad, 0.0, 1e-4);
  EXPECT_FALSE(s.optimization->variables[0].at_bound);
}

TEST(Optimize, AnEqualityConstraintMeetsWhatTheSecantTargetSolves) {
  // The least coast time for a flight-path angle of 0.1 rad on the way up: minimise the time to
  // the constraint, which the secant target solves as a goal.
  MissionSettings m = vacuum_mission();
  const std::size_t coast2 = stage_named(m, "coast2");
  OptimizeSettings o;
  o.objective = {false, ObjectiveKind::final_time, GoalKind::mass, 0};
  o.vary = {{"coast2.duration", 50.0, 1.0, 579.0}};
  o.constraints = {goal_constraint(GoalKind::flight_path_angle, coast2, 0.1, 1e-9)};
  m.optimize = o;
  const Summary s = solve_mission(m);
  ASSERT_TRUE(s.ok()) << s.reason;
  EXPECT_NEAR(s.final->flight_path_angle_rad, 0.1, 1e-9);
  ASSERT_EQ(s.optimization->constraints.size(), 1u);
  EXPECT_LE(s.optimization->constraints[0].violation, 1e-9);
  EXPECT_EQ(s.optimization->constraints[0].at, "coast2");
  EXPECT_EQ(s.optimization->constraints[0].goal, "flight_path_angle");

  MissionSettings t = load_mission_file(kVacuum, {{"integrator.method", "dopri5"}, {"integrator.tolerance", "1e-12"},
                                                  {"targets.1.flight_path_angle", "0.1 rad"}});
  t.expect.reset();
  const Summary secant = solve_mission(t);
  ASSERT_TRUE(secant.ok()) << secant.reason;
  EXPECT_NEAR(s.optimization->variables[0].value, secant.targets[0].values[0], 1e-5);
}

TEST(Optimize, AnOptimumAtABoundIsFlaggedThere) {
  // The mass at burn2's end falls as the burn lasts longer: the largest is at the shortest burn allowed.
  MissionSettings m = vacuum_mission();
  const std::size_t burn2 = stage_named(m, "burn2");
  OptimizeSettings o;
  o.objective = {true, ObjectiveKind::goal, GoalKind::mass, burn2};
  o.vary = {{"burn2.duration", 148.0, 145.0, 150.0}};
  m.optimize = o;
  const Summary s = solve_mission(m);
  ASSERT_TRUE(s.ok()) << s.reason;
  const OptimizationVariable& v = s.optimization->variables[0];
  EXPECT_DOUBLE_EQ(v.value, 145.0);
  EXPECT_TRUE(v.at_bound);
  const StageSettings& stage = m.stages[burn2];
  EXPECT_NEAR(s.optimization->objective_value, stage.initial_mass_kg - stage.mass_flow_kg_s * 145.0, 1e-9);
}

TEST(Optimize, AnUnreachableConstraintEndsInfeasibleAtTheLeastInfeasiblePoint) {
  // No coast reaches 2000 km: the closest is the apoapsis, about 636 km.
  MissionSettings m = vacuum_mission();
  OptimizeSettings o;
  o.objective = {false, ObjectiveKind::final_time, GoalKind::mass, 0};
  o.vary = {{"coast2.duration", 100.0, 1.0, 2000.0}};
  OptimizeConstraint c = goal_constraint(GoalKind::altitude, stage_named(m, "coast2"), 0.0, 1.0);
  c.form = OptimizeConstraint::Form::bounded;
  c.min = 2.0e6;
  o.constraints = {c};
  m.optimize = o;
  const Summary s = solve_mission(m);
  EXPECT_EQ(s.termination, Termination::infeasible);
  ASSERT_TRUE(s.optimization);
  EXPECT_EQ(s.optimization->status, "infeasible");
  EXPECT_NE(s.reason.find("coast2 altitude"), std::string::npos) << s.reason;
  EXPECT_NEAR(s.optimization->constraints[0].violation,
              2.0e6 - apoapsis_altitude_m(m, s.stages[stage_named(m, "burn2")].end), 1.0);
  ASSERT_TRUE(s.final);  // the least infeasible point is flown and reported
}

TEST(Optimize, TheEvaluationBudgetStopsTheSolver) {
  MissionSettings m = vacuum_mission();
  OptimizeSettings o;
  o.objective = {true, ObjectiveKind::goal, GoalKind::altitude, stage_named(m, "coast2")};
  o.vary = {{"coast2.duration", 100.0, 1.0, 2000.0}};
  o.tolerance = 1e-14;
  o.max_evaluations = 7;
  m.optimize = o;
  const Summary s = solve_mission(m);
  EXPECT_EQ(s.termination, Termination::not_optimal);
  EXPECT_EQ(s.optimization->status, "max_evaluations");
  EXPECT_LE(s.optimization->evaluations, 7);
}

TEST(Optimize, TheScalingDoesNotDependOnTheVariablesRange) {
  // The same problem with bounds ten times wider: the same optimum, to the tolerance.
  MissionSettings narrow = vacuum_mission(), wide = vacuum_mission();
  OptimizeSettings o;
  o.objective = {true, ObjectiveKind::goal, GoalKind::altitude, stage_named(narrow, "coast2")};
  o.tolerance = 1e-12;
  o.vary = {{"coast2.duration", 300.0, 200.0, 800.0}};
  narrow.optimize = o;
  o.vary = {{"coast2.duration", 300.0, 1.0, 6000.0}};
  wide.optimize = o;
  const Summary a = solve_mission(narrow), b = solve_mission(wide);
  ASSERT_TRUE(a.ok()) << a.reason;
  ASSERT_TRUE(b.ok()) << b.reason;
  EXPECT_NEAR(a.optimization->objective_value, b.optimization->objective_value, 1e-3);
  EXPECT_NEAR(a.optimization->variables[0].value, b.optimization->variables[0].value, 0.05);
}

TEST(Optimize, IpoptFindsTheSameOptima) {
  // method: ipopt on two of the problems above: the unconstrained apoapsis and the equality that
  // the secant target solves. IPOPT's tol of 1e-9 bounds its scaled optimality error, not the
  // objective's relative change, so the altitude is asserted to 1 cm (a flat maximum: about 0.3 s).
  MissionSettings m = vacuum_mission();
  const std::size_t coast2 = stage_named(m, "coast2");
  OptimizeSettings o;
  o.method = OptimizeMethod::ipopt;
  o.objective = {true, ObjectiveKind::goal, GoalKind::altitude, coast2};
  o.vary = {{"coast2.duration", 100.0, 1.0, 2000.0}};
  m.optimize = o;
  const Summary apsis = solve_mission(m);
  ASSERT_TRUE(apsis.ok()) << apsis.reason;
  EXPECT_NEAR(apsis.optimization->objective_value, apoapsis_altitude_m(m, apsis.stages[stage_named(m, "burn2")].end),
              1e-2);

  o.objective = {false, ObjectiveKind::final_time, GoalKind::mass, 0};
  o.vary = {{"coast2.duration", 50.0, 1.0, 579.0}};
  o.constraints = {goal_constraint(GoalKind::flight_path_angle, coast2, 0.1, 1e-9)};
  m.optimize = o;
  const Summary equal = solve_mission(m);
  ASSERT_TRUE(equal.ok()) << equal.reason;
  EXPECT_NEAR(equal.final->flight_path_angle_rad, 0.1, 1e-9);
}

TEST(Optimize, AStartThatDoesNotFlyFailsWithItsReason) {
  // A coast of 2000 s after burn2's apoapsis comes back down: the flight, not the solver, fails.
  MissionSettings m = vacuum_mission();
  OptimizeSettings o;
  o.objective = {true, ObjectiveKind::goal, GoalKind::altitude, stage_named(m, "coast2")};
  o.vary = {{"coast2.duration", 5000.0, 1.0, 6000.0}};
  m.optimize = o;
  const Summary s = solve_mission(m);
  EXPECT_EQ(s.termination, Termination::ground_impact);
  EXPECT_NE(s.reason.find("the optimisation's start does not fly"), std::string::npos) << s.reason;
  ASSERT_TRUE(s.optimization);
  EXPECT_EQ(s.optimization->status, "failed");
  EXPECT_EQ(s.optimization->evaluations, 1);
}


// Review regressions.

const std::string kTable6 = std::string(ASCENT_SOURCE_DIR) + "/missions/vehicle/table6-optimal-payload.yaml";

TEST(Optimize, IpoptInParallelSweepThreadsDoesNotCrashMumps) {
  // A sweep's workers each solve their case: IPOPT with Debian's sequential MUMPS has process-wide
  // Fortran state, and two solves at once aborted the process (MPI_ABORT with exit 0, "Attempt to
  // DEALLOCATE unallocated", SIGSEGV). Every thread must get the serial answer, bit for bit.
  const MissionSettings m = load_mission_file(kTable6, {{"optimize.method", "ipopt"}});
  const Summary serial = solve_mission(m);
  ASSERT_TRUE(serial.ok()) << serial.reason;
  std::vector<double> got(4 * 8, 0.0);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (std::size_t k = 8 * t; k < 8 * (t + 1); ++k) {
        const Summary s = solve_mission(m);
        got[k] = s.ok() ? s.optimization->objective_value : -1.0;
      }
    });
  }
  for (std::thread& t : threads) t.join();
  for (double g : got) EXPECT_EQ(g, serial.optimization->objective_value);
}

TEST(Optimize, IpoptAtAnOptimumStopsOnTheObjectiveNotTheFlightBudget) {
  // The Table 6 payload launched at 1.5 rad: IPOPT's tol (1e-9 on its scaled optimality error,
  // out of reach of finite-difference gradients) kept it iterating at the optimum for 1764
  // iterations until all 20000 flights were spent, and the solve failed (not_optimal) where SLSQP
  // finds the optimum in about 200 flights. The contract's tolerance is relative on the objective.
  const MissionSettings ipopt =
      load_mission_file(kTable6, {{"optimize.method", "ipopt"}, {"launch_site.azimuth", "1.5"}});
  const Summary s = solve_mission(ipopt);
  ASSERT_TRUE(s.ok()) << s.reason;
  EXPECT_EQ(s.optimization->status, "optimal");
  EXPECT_LT(s.optimization->evaluations, 1000);
  const Summary slsqp = solve_mission(load_mission_file(kTable6, {{"launch_site.azimuth", "1.5"}}));
  ASSERT_TRUE(slsqp.ok()) << slsqp.reason;
  EXPECT_NEAR(s.optimization->objective_value, slsqp.optimization->objective_value, 1e-6 * slsqp.optimization->objective_value);
}

TEST(Optimize, ANanGoalMeetsNoConstraint) {
  // The apogee of an escape is NaN: std::max dropped it and the constraint read as met (violation
  // 0, "met: yes"), so a diverged flight was reported as the best feasible point.
  const double nan = std::nan("");
  OptimizeConstraint c;
  c.goal = GoalKind::apogee_altitude;
  c.tolerance = 1.0;
  c.form = OptimizeConstraint::Form::bounded;
  c.max = 1.0e6;
  EXPECT_FALSE(constraint_violation(c, nan) <= c.tolerance);
  c.form = OptimizeConstraint::Form::equal;
  c.value = 1.0e6;
  EXPECT_FALSE(constraint_violation(c, nan) <= c.tolerance);
  c.form = OptimizeConstraint::Form::limit;
  EXPECT_FALSE(constraint_violation(c, nan) <= c.tolerance);

  // The Table 6 vehicle asked for an apogee of at most 1000 km at 11.3 km/s or more: no orbit does
  // both, and only escapes (NaN apogee) reach the speed. Infeasible, not a "feasible" escape.
  MissionSettings m = load_mission_file(kTable6);
  OptimizeConstraint apogee;
  apogee.form = OptimizeConstraint::Form::bounded;
  apogee.goal = GoalKind::apogee_altitude;
  apogee.at_stage_index = m.stages.size() - 1;
  apogee.max = 1.0e6;
  apogee.tolerance = 1.0;
  OptimizeConstraint speed = apogee;
  speed.goal = GoalKind::inertial_speed;
  speed.max.reset();
  speed.min = 11300.0;
  speed.tolerance = 1e-3;
  m.optimize->constraints = {apogee, speed};
  m.optimize->vary[0].start = m.optimize->vary[0].min;  // the lightest payload
  m.optimize->vary[1].start = -0.01;                    // burn1 steered hard over (rad/s)
  m.optimize->vary[2].start = 0.0;                      // burn2 not at all: 11.56 km/s at 127 km,
                                                        // above escape (11.07 km/s there)
  m.optimize->vary[3].start = m.optimize->vary[3].min;  // the shortest coast
  m.optimize->max_evaluations = 2000;
  // The start itself is an escape (the premise: its apogee is NaN), and the problem scores it
  // violated, with finite values for the solver (issue 25: the loop over the reported point's
  // constraints checked nothing when none of its values was NaN).
  {
    const SolveObservers observers;
    ScaledProblem problem(m, observers);
    problem.start();
    ASSERT_TRUE(problem.last().measure.flew());
    ASSERT_TRUE(std::isnan(problem.last().measure.constraint_values[0]));
    EXPECT_FALSE(problem.last().feasible());
    EXPECT_GT(problem.last().inequal[0], 0.0);
    EXPECT_TRUE(std::isfinite(problem.last().inequal[0]));
  }
  const Summary s = solve_mission(m);
  ASSERT_TRUE(s.optimization);
  EXPECT_EQ(s.termination, Termination::infeasible) << s.reason;
}

TEST(Optimize, ABoundedCircularAngleIsMeasuredTheShortWayRound) {
  // raan within [-100 deg, -80 deg], that is [260 deg, 280 deg]: 284 deg is 4 deg past the max
  // (it was 364 deg), and 270 deg is inside (it was 350 deg out), as an equality's residual wraps.
  constexpr double kDeg = M_PI / 180.0;
  OptimizeConstraint c;
  c.form = OptimizeConstraint::Form::bounded;
  c.goal = GoalKind::raan;
  c.min = -100.0 * kDeg;
  c.max = -80.0 * kDeg;
  EXPECT_NEAR(constraint_violation(c, 284.0 * kDeg), 4.0 * kDeg, 1e-12);
  EXPECT_EQ(constraint_violation(c, 270.0 * kDeg), 0.0);
  EXPECT_NEAR(constraint_violation(c, 250.0 * kDeg), 10.0 * kDeg, 1e-12);
  // Not an angle on a circle: as written.
  c.goal = GoalKind::inclination;
  EXPECT_NEAR(constraint_violation(c, 284.0 * kDeg), 364.0 * kDeg, 1e-12);
}

TEST(Regression, IpoptReadAnOptionsFileFromTheWorkingDirectory) {
  // IPOPT's C interface read ./ipopt.opt: a user's file there changed the run (max_iter 2 made
  // this solve infeasible) and its print_level put IPOPT's log on stdout, where --format json goes.
  namespace fs = std::filesystem;
  const fs::path before = fs::current_path();
  const fs::path folder = fs::temp_directory_path() / ("ascent-ipopt-opt-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  std::ofstream(folder / "ipopt.opt") << "max_iter 2\nprint_level 5\n";
  fs::current_path(folder);
  MissionSettings m = vacuum_mission();
  OptimizeSettings o;
  o.method = OptimizeMethod::ipopt;
  o.objective = {true, ObjectiveKind::goal, GoalKind::altitude, stage_named(m, "coast2")};
  o.vary = {{"coast2.duration", 100.0, 1.0, 2000.0}};
  m.optimize = o;
  ::testing::internal::CaptureStdout();
  const Summary s = solve_mission(m);
  const std::string printed = ::testing::internal::GetCapturedStdout();
  fs::current_path(before);
  fs::remove_all(folder);
  EXPECT_TRUE(s.ok()) << s.reason;
  EXPECT_EQ(printed, "");
}

}  // namespace
}  // namespace ascent
