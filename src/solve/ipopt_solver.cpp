// IPOPT 3.11 (its C interface) on the scaled problem (solve/nlp_solvers.h): the variables bounded
// on [0, 1], the equalities g = 0 and the inequalities g <= 0 as one constraint vector with dense
// finite-difference Jacobians, and a limited-memory quasi-Newton Hessian (no second derivatives).
// A point that does not fly is an evaluation error, which IPOPT answers by cutting its step.
#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include <IpStdCInterface.h>

#include "solve/nlp_solvers.h"

namespace ascent {
namespace {

// One run: the problem, and the contract's stopping test on the objective (see keep_going).
struct Run {
  ScaledProblem& problem;
  double tolerance;
  double previous = std::numeric_limits<double>::quiet_NaN();  // the last iteration's objective
  int calm = 0;          // consecutive feasible iterations whose objective moved by at most tolerance
  bool settled = false;  // stopped by that test
};

ScaledProblem& of(UserDataPtr data) { return static_cast<Run*>(data)->problem; }

// A callback's body: TRUE when it gave values, FALSE when the point did not fly or the solver
// must stop (the intermediate callback then ends the run).
template <class F>
Bool evaluated(ScaledProblem& problem, const Number* u, Index n, bool derivatives, F&& give) {
  bool flew = false;
  const bool going = problem.guarded([&] {
    const ScaledPoint& p = problem.at(std::vector<double>(u, u + n), derivatives);
    flew = p.measure.flew();
    if (flew) give(p);
  });
  return going && flew ? TRUE : FALSE;
}

Bool objective(Index n, Number* u, Bool, Number* value, UserDataPtr data) {
  return evaluated(of(data), u, n, false, [&](const ScaledPoint& p) { *value = p.objective; });
}

Bool objective_gradient(Index n, Number* u, Bool, Number* gradient, UserDataPtr data) {
  ScaledProblem& problem = of(data);
  return evaluated(problem, u, n, true, [&](const ScaledPoint&) {
    std::copy(problem.objective_gradient().begin(), problem.objective_gradient().end(), gradient);
  });
}

Bool constraints(Index n, Number* u, Bool, Index, Number* g, UserDataPtr data) {
  return evaluated(of(data), u, n, false, [&](const ScaledPoint& p) {
    std::copy(p.equal.begin(), p.equal.end(), g);
    std::copy(p.inequal.begin(), p.inequal.end(), g + p.equal.size());
  });
}

Bool constraint_jacobian(Index n, Number* u, Bool, Index m, Index, Index* rows, Index* columns, Number* values,
                         UserDataPtr data) {
  if (values == nullptr) {  // the structure: dense, row by row
    for (Index i = 0; i < m; ++i)
      for (Index j = 0; j < n; ++j) {
        rows[i * n + j] = i;
        columns[i * n + j] = j;
      }
    return TRUE;
  }
  ScaledProblem& problem = of(data);
  return evaluated(problem, u, n, true, [&](const ScaledPoint&) {
    std::copy(problem.equal_jacobian().begin(), problem.equal_jacobian().end(), values);
    std::copy(problem.inequal_jacobian().begin(), problem.inequal_jacobian().end(),
              values + problem.equal_jacobian().size());
  });
}

Bool no_hessian(Index, Number*, Bool, Number, Index, Number*, Bool, Index, Index*, Index*, Number*, UserDataPtr) {
  return FALSE;  // never asked for: hessian_approximation is limited-memory
}

// IPOPT's own tol bounds its scaled optimality error, which finite-difference gradients (noise of
// about step^2) cannot bring to 1e-9: at an optimum it iterated on until the flight budget was
// spent. The contract's tolerance is relative on the objective: the run settles once the iterate
// (the point last flown with derivatives) meets every constraint within its tolerance and the
// objective has moved by at most `tolerance` relative over three iterations.
Bool keep_going(Index, Index, Number objective, Number, Number, Number, Number, Number, Number, Number, Index,
                UserDataPtr data) {
  Run& run = *static_cast<Run*>(data);
  if (run.problem.stopped()) return FALSE;
  const ScaledPoint& at = run.problem.last();
  const bool calm = at.measure.flew() && at.feasible() && std::isfinite(run.previous) &&
                    std::fabs(objective - run.previous) <= run.tolerance * std::fabs(objective);
  run.calm = calm ? run.calm + 1 : 0;
  run.previous = objective;
  if (run.calm < 3) return TRUE;
  run.settled = true;
  return FALSE;
}

std::string status_words(ApplicationReturnStatus status) {
  switch (status) {
    case Solve_Succeeded: return "Solve_Succeeded";
    case Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Diverging_Iterates: return "Diverging_Iterates";
    case User_Requested_Stop: return "User_Requested_Stop";
    case Feasible_Point_Found: return "Feasible_Point_Found";
    case Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Restoration_Failed: return "Restoration_Failed";
    case Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Invalid_Option: return "Invalid_Option";
    case Invalid_Number_Detected: return "Invalid_Number_Detected";
    default: return "IPOPT error " + std::to_string(static_cast<int>(status));
  }
}

// IPOPT 3.11 from Debian solves its linear systems with the sequential MUMPS, whose Fortran state
// (and its dummy MPI) is process-global: two IPOPT solves at once, as a sweep's worker threads
// run them, abort the process (MPI_ABORT, exit 0), crash or corrupt each other. One at a time.
std::mutex& ipopt_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

SolverEnd run_ipopt(ScaledProblem& problem, std::vector<double>& u, double tolerance) {
  const Index n = static_cast<Index>(u.size());
  const Index equal = static_cast<Index>(problem.equalities());
  const Index m = equal + static_cast<Index>(problem.inequalities());
  std::vector<Number> lower(n, 0.0), upper(n, 1.0);
  std::vector<Number> g_lower(m, -std::numeric_limits<double>::infinity()), g_upper(m, 0.0);
  std::fill(g_lower.begin(), g_lower.begin() + equal, 0.0);
  const std::lock_guard<std::mutex> one_at_a_time(ipopt_mutex());
  IpoptProblem nlp = CreateIpoptProblem(n, lower.data(), upper.data(), m, g_lower.data(), g_upper.data(), m * n, 0, 0,
                                        objective, constraints, objective_gradient, constraint_jacobian, no_hessian);
  AddIpoptStrOption(nlp, const_cast<char*>("hessian_approximation"), const_cast<char*>("limited-memory"));
  AddIpoptIntOption(nlp, const_cast<char*>("print_level"), 0);
  AddIpoptStrOption(nlp, const_cast<char*>("sb"), const_cast<char*>("yes"));  // no banner on stdout
  AddIpoptNumOption(nlp, const_cast<char*>("tol"), tolerance);
  AddIpoptIntOption(nlp, const_cast<char*>("max_iter"), 100000);  // the flight budget stops it first
  SetIntermediateCallback(nlp, keep_going);
  Run run{problem, tolerance};
  Number value = 0.0;
  std::vector<Number> g(m, 0.0);
  const ApplicationReturnStatus status =
      IpoptSolve(nlp, u.data(), g.data(), &value, nullptr, nullptr, nullptr, &run);
  FreeIpoptProblem(nlp);
  const bool converged = status == Solve_Succeeded || status == Solved_To_Acceptable_Level || run.settled;
  return {converged && !problem.stopped(),
          run.settled ? "the objective settled within tolerance, every constraint met" : status_words(status)};
}

}  // namespace ascent
