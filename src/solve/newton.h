// Newton's method for several variables and as many goals: a forward-difference Jacobian at the
// start, Broyden's update after each step (rebuilt by finite differences when it stops paying),
// a line search on the scaled residual that also steps back from failed trials, and a clear stop
// when the Jacobian is singular or the goals are out of reach. The secant method (secant.h)
// remains the report's one-variable algorithm.
#pragma once

#include <cstddef>
#include <vector>

namespace ascent {

struct NewtonSettings {
  std::vector<double> start;       // one starting value per variable, SI
  std::vector<double> tolerance;   // per variable: a step is small when every |step_j| < tolerance_j
  std::vector<double> goal_scale;  // per goal: residuals are compared in units of this (goal_tolerance)
  int max_iterations = 50;         // Newton updates
};

enum class NewtonStatus { converged, singular_jacobian, max_iterations, trial_failed, goal_missed };

struct NewtonIterate {
  std::vector<double> values;
  std::vector<double> residuals;  // empty when the trial failed
  std::size_t trial = 0;          // the flight (from 1, in the order flown) that gave it
};

struct NewtonResult {
  NewtonStatus status = NewtonStatus::converged;
  // The accepted iterates, the start first, with every failed trial where it was flown.
  std::vector<NewtonIterate> iterations;
  std::size_t trials = 0;                // flights flown, Jacobian columns and line search included
  std::size_t difference_jacobians = 0;  // Jacobians built by finite differences (n flights each)
  std::size_t broyden_updates = 0;       // Jacobians updated from a step instead (no flight)
};

// Solves J dx = -F by Gaussian elimination with partial pivoting; false when J is singular to
// working precision (a pivot below 1e-12 of the largest column entry after scaling).
bool solve_linear_system(std::vector<std::vector<double>> jacobian, std::vector<double> rhs, std::vector<double>& x);

// Broyden's ("good") rank-one update of `jacobian` for the step `dx` that changed the residuals by
// `df`, in variables scaled by `scale` (their tolerances: rad/s and s must weigh alike), so that
// afterwards jacobian * dx = df exactly: J += (df - J dx) (D^-2 dx)^T / (dx^T D^-2 dx).
void broyden_update(std::vector<std::vector<double>>& jacobian, const std::vector<double>& dx,
                    const std::vector<double>& df, const std::vector<double>& scale);

// `trial(values, residuals)` fills one residual per goal and returns false when the flight failed.
// Converged when a step is small and every |residual_i| <= goal_scale_i; a small step with a goal
// still missed goes on (with a Jacobian rebuilt by differences) and stops with goal_missed only
// when such a step, from a Jacobian of the finest differences, did not halve the scaled residual.
// A failed trial in the line search is stepped back from (the step halved); the solve stops with
// trial_failed, the failing values last in `iterations`, when the start or a Jacobian column
// fails, or after kFailedHalvings.
template <class Trial>
NewtonResult newton_solve(const NewtonSettings& settings, Trial&& trial);

}  // namespace ascent

#include "solve/newton_impl.h"
