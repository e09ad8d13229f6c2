// First-order optimality at an optimisation's reported point: the Lagrange multipliers of the
// active constraints and bounds, from the problem's own gradient and Jacobians there (the
// solvers' multipliers are not used: NLopt does not give them, and both solvers are then judged
// by one test). The multipliers solve the least squares of the Lagrangian's gradient over the
// free variables, grad f + sum y_i grad c_i = 0 (Nocedal & Wright, Numerical Optimization, 2nd
// ed., Eq. (12.34), the KKT conditions); what is left is the KKT residual. Each multiplier is
// also a sensitivity (ibid., section 12.8, Eq. (12.80)-(12.81)): d f*/d b = -y for a constraint
// c(x) = b, which, undone through the scales, is what a unit of the constraint costs in the
// objective.
#pragma once

#include <optional>
#include <vector>

#include "solve/scaled_problem.h"

namespace ascent {

struct Optimality {
  // The largest component of the Lagrangian's gradient over the free variables (a variable at a
  // bound counts when the gradient would move it inward), in the scaled variables, relative to
  // the objective's scale.
  double kkt_residual = 0.0;
  // Per mission constraint: d(objective)/d(its target or active bound), SI objective per SI unit;
  // 0 where inactive.
  std::vector<double> constraint_multipliers;
  // Per variable: d(objective)/d(the bound it sits at), SI per SI; none when the variable is free.
  std::vector<std::optional<double>> variable_multipliers;
};

// At `at`, the problem's last iterate, whose derivatives the problem holds.
Optimality optimality_at(const ScaledProblem& problem, const ScaledPoint& at, const OptimizeSettings& settings);

}  // namespace ascent
