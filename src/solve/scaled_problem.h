// The optimisation problem as a nonlinear-programming solver sees it: each variable mapped onto
// [0, 1] by its bounds, the objective to be minimised divided by its size at the start, each
// constraint by a scale of its kind (the Earth's radius for a length, the circular speed at the
// surface for a speed, 1 rad for an angle, the launch mass for a mass, the mission's duration for
// a time, the limit itself for a flight limit): nothing depends on the units a mission is written
// in. Every point is a flight (solve/optimization_flight.h); the derivatives are finite
// differences, central, or one-sided of second order at a bound, with a step per variable of the
// cube root of the flight's noise (the integrator's tolerance) times its range. The solvers
// (solve/slsqp_solver.h, solve/ipopt_solver.h) only ask for points and derivatives.
#pragma once

#include <chrono>
#include <cstddef>
#include <exception>
#include <optional>
#include <vector>

#include "settings/mission_settings.h"
#include "solve/optimization_flight.h"
#include "solve/optimization_point.h"
#include "solve/solve_mission.h"

namespace ascent {

// A point flown: where, what it measured, and the scaled functions there.
struct ScaledPoint {
  std::vector<double> u;  // in [0, 1] per variable
  OptimizationMeasure measure;
  double objective = 0.0;        // scaled, to be minimised
  std::vector<double> equal;     // scaled equality constraints (= 0)
  std::vector<double> inequal;   // scaled inequality constraints (<= 0)
  double worst_violation = 0.0;  // the largest violation over its tolerance; <= 1: feasible

  bool feasible() const { return worst_violation <= 1.0; }
};

// How far outside `c` the value lies, SI; 0 inside.
double constraint_violation(const OptimizeConstraint& c, double value);

class ScaledProblem {
 public:
  // Thrown out of fly() when max_evaluations flights are spent.
  struct BudgetSpent {};

  // A scaled constraint: which of the mission's, and which side of it.
  struct Constraint {
    std::size_t index = 0;  // into the mission's constraints
    enum class Side { equal, above_min, below_max } side = Side::equal;
  };

  // `mission` has an optimize block; it and `observers` must outlive this. `jobs` threads fly the
  // finite differences of a gradient (1: in this thread); the result is the same for any number,
  // since the flights are pure and scored in one order.
  ScaledProblem(const MissionSettings& mission, const SolveObservers& observers, unsigned jobs = 1);

  std::size_t variables() const { return settings_.vary.size(); }
  std::size_t equalities() const { return equalities_.size(); }
  std::size_t inequalities() const { return inequalities_.size(); }
  // Each scaled constraint's tolerance (the mission's, over the constraint's scale), in order.
  std::vector<double> equality_tolerances() const { return scaled_tolerances(equalities_); }
  std::vector<double> inequality_tolerances() const { return scaled_tolerances(inequalities_); }
  const std::vector<Constraint>& equality_constraints() const { return equalities_; }
  const std::vector<Constraint>& inequality_constraints() const { return inequalities_; }
  double constraint_scale(std::size_t mission_index) const { return scales_[mission_index]; }
  double objective_scale() const { return objective_scale_; }
  // +1 when the objective is minimised, -1 when maximised: objective = sign * value / scale.
  double objective_sign() const { return settings_.objective.maximize ? -1.0 : 1.0; }

  // The start in [0, 1]^n, flown: the objective's scale is taken there.
  std::vector<double> start();

  // The point at `u`, and with `with_derivatives` the gradient and Jacobians there (each the
  // solver's iteration: counted, and shown to the progress observer). A point that does not fly
  // scores worse than any flown, so a solver's line search steps back from it.
  const ScaledPoint& at(const std::vector<double>& u, bool with_derivatives);
  const std::vector<double>& objective_gradient() const { return objective_gradient_; }
  const std::vector<double>& equal_jacobian() const { return equal_jacobian_; }      // row-major, equalities x n
  const std::vector<double>& inequal_jacobian() const { return inequal_jacobian_; }  // row-major

  // Runs `f`, a solver callback's body; false when it must stop the solver: the budget is spent
  // (budget_spent()) or an exception (an interrupt) is held for rethrow_held() once the solver
  // has returned, since it may not cross the solver's C frames.
  template <class F>
  bool guarded(F&& f) {
    try {
      f();
      return true;
    } catch (const BudgetSpent&) {
      budget_spent_ = true;
    } catch (...) {
      held_ = std::current_exception();
    }
    return false;
  }
  void rethrow_held() const {
    if (held_) std::rethrow_exception(held_);
  }
  bool budget_spent() const { return budget_spent_; }
  bool stopped() const { return budget_spent_ || held_; }

  // What a point that does not fly scores in the least squares of the constraints.
  double failed_squares() const { return failed_squares_; }
  void saw_squares(double value) { failed_squares_ = std::max(failed_squares_, 10.0 * value + 1.0); }

  const std::optional<ScaledPoint>& best_feasible() const { return best_feasible_; }
  const std::optional<ScaledPoint>& least_infeasible() const { return least_infeasible_; }
  const ScaledPoint& last() const { return cached_; }
  // The solver's last iterate: the last point flown with its derivatives (which are those above
  // until the next such point). It is the point an optimum is reported at: a solver's own "best
  // point" is the best within the tolerances it was handed, which spends their slack.
  const std::optional<ScaledPoint>& last_iterate() const { return iterate_; }

  std::vector<double> values_at(const std::vector<double>& u) const;  // SI, each within its bounds
  int flights() const { return flights_; }
  int iterations() const { return iterations_; }
  double seconds_per_flight() const;

 private:
  std::vector<double> scaled_tolerances(const std::vector<Constraint>& constraints) const;
  ScaledPoint fly(const std::vector<double>& u);       // measured, then scored
  ScaledPoint measured(const std::vector<double>& u);  // the flight, counted against the budget
  // The flight alone, and how long it took: pure, so any thread may fly it.
  ScaledPoint flown(const std::vector<double>& u, std::chrono::steady_clock::duration& took) const;
  // Each point flown (on `jobs_` threads), then counted and scored in order; throws BudgetSpent
  // after scoring those the budget allowed.
  std::vector<ScaledPoint> fly_all(const std::vector<std::vector<double>>& us);
  void score(ScaledPoint& f);                          // its scaled functions, and the best so far
  void finite_differences(const ScaledPoint& at);
  void progress() const;

  const MissionSettings& mission_;
  const OptimizeSettings& settings_;
  const SolveObservers& observers_;
  unsigned jobs_ = 1;
  OptimizationPoint point_;
  std::vector<double> scales_;  // per mission constraint
  std::vector<double> start_u_;  // the start in [0, 1]: flown at exactly the values written
  std::vector<Constraint> equalities_, inequalities_;
  double step_ = 1e-4;
  double objective_scale_ = 1.0;
  double failed_objective_ = 1.0;
  double failed_constraint_ = 10.0;
  double failed_squares_ = 1.0;

  ScaledPoint cached_;
  bool cached_has_derivatives_ = false;
  bool have_good_derivatives_ = false;
  std::vector<double> objective_gradient_, equal_jacobian_, inequal_jacobian_;

  bool budget_spent_ = false;
  std::exception_ptr held_;
  int flights_ = 0;
  int iterations_ = 0;
  std::chrono::steady_clock::duration flight_time_{};
  std::optional<ScaledPoint> best_feasible_;
  std::optional<ScaledPoint> iterate_;
  std::optional<ScaledPoint> least_infeasible_;
};

}  // namespace ascent
