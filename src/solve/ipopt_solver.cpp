// IPOPT 3.11 (its C++ interface) on the scaled problem (solve/nlp_solvers.h): the variables
// bounded on [0, 1], the equalities g = 0 and the inequalities g <= 0 as one constraint vector with
// dense finite-difference Jacobians, and a limited-memory quasi-Newton Hessian (no second
// derivatives). A point that does not fly is an evaluation error, which IPOPT answers by cutting
// its step. The C++ interface rather than the C one: only it can skip IPOPT's options file, an
// ipopt.opt in the user's working directory that would otherwise change the run and print IPOPT's
// log on stdout, where the report or --format json goes.
#include <cmath>
#include <limits>
#include <optional>
#include <mutex>
#include <string>
#include <vector>

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include "solve/nlp_solvers.h"

namespace ascent {
namespace {

using Ipopt::Index;
using Ipopt::Number;

class ScaledTnlp : public Ipopt::TNLP {
 public:
  ScaledTnlp(ScaledProblem& problem, std::vector<double>& u, double tolerance)
      : problem_(problem), u_(u), tolerance_(tolerance) {
    weights_ = problem.equality_tolerances();
    const std::vector<double> inequal = problem.inequality_tolerances();
    weights_.insert(weights_.end(), inequal.begin(), inequal.end());
    for (double& w : weights_) w = 1.0 / w;
  }

  bool settled() const { return settled_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = static_cast<Index>(u_.size());
    m = static_cast<Index>(problem_.equalities() + problem_.inequalities());
    nnz_jac_g = n * m;
    nnz_h_lag = 0;
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    std::fill(x_l, x_l + n, 0.0);
    std::fill(x_u, x_u + n, 1.0);
    const Index equal = static_cast<Index>(problem_.equalities());
    for (Index i = 0; i < m; ++i) {
      g_l[i] = i < equal ? 0.0 : -std::numeric_limits<double>::infinity();
      g_u[i] = 0.0;
    }
    return true;
  }

  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    std::copy(u_.begin(), u_.begin() + n, x);
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& value) override {
    return evaluated(x, n, false, [&](const ScaledPoint& p) { value = p.objective; });
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* gradient) override {
    return evaluated(x, n, true, [&](const ScaledPoint&) {
      std::copy(problem_.objective_gradient().begin(), problem_.objective_gradient().end(), gradient);
    });
  }

  bool eval_g(Index n, const Number* x, bool, Index, Number* g) override {
    return evaluated(x, n, false, [&](const ScaledPoint& p) {
      std::copy(p.equal.begin(), p.equal.end(), g);
      std::copy(p.inequal.begin(), p.inequal.end(), g + p.equal.size());
      for (std::size_t i = 0; i < weights_.size(); ++i) g[i] *= weights_[i];
    });
  }

  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* rows, Index* columns,
                  Number* values) override {
    if (values == nullptr) {  // the structure: dense, row by row
      for (Index i = 0; i < m; ++i)
        for (Index j = 0; j < n; ++j) {
          rows[i * n + j] = i;
          columns[i * n + j] = j;
        }
      return true;
    }
    return evaluated(x, n, true, [&](const ScaledPoint&) {
      std::copy(problem_.equal_jacobian().begin(), problem_.equal_jacobian().end(), values);
      std::copy(problem_.inequal_jacobian().begin(), problem_.inequal_jacobian().end(),
                values + problem_.equal_jacobian().size());
      for (std::size_t i = 0; i < weights_.size(); ++i)
        for (Index j = 0; j < n; ++j) values[i * n + j] *= weights_[i];
    });
  }

  // IPOPT's own tol bounds its scaled optimality error, which finite-difference gradients (noise
  // of about step^2) cannot bring to 1e-9: at an optimum it iterated on until the flight budget
  // was spent. The contract's tolerance is relative on the objective: the run settles once the
  // iterate (the point last flown with derivatives) meets every constraint within its tolerance
  // and the objective has moved by at most `tolerance` relative over three iterations.
  bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number objective, Number, Number, Number, Number, Number,
                             Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    if (problem_.stopped()) return false;
    const std::optional<ScaledPoint>& at = problem_.last_iterate();
    const bool calm = at && at->worst_violation <= 0.01 && std::isfinite(previous_) &&  // 1 % of each tolerance
                      std::fabs(objective - previous_) <= tolerance_ * std::fabs(objective);
    calm_ = calm ? calm_ + 1 : 0;
    previous_ = objective;
    if (calm_ < 3) return true;
    settled_ = true;
    return false;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    u_.assign(x, x + n);
  }

 private:
  // A callback's body: true when it gave values, false when the point did not fly or the solver
  // must stop (the intermediate callback then ends the run).
  template <class F>
  bool evaluated(const Number* x, Index n, bool derivatives, F&& give) {
    bool flew = false;
    const bool going = problem_.guarded([&] {
      const ScaledPoint& p = problem_.at(std::vector<double>(x, x + n), derivatives);
      flew = p.measure.flew();
      if (flew) give(p);
    });
    return going && flew;
  }

  ScaledProblem& problem_;
  std::vector<double>& u_;
  double tolerance_;
  // Each constraint over its tolerance, scaled: IPOPT's one constraint tolerance (constr_viol_tol,
  // an absolute bound on every constraint) then means a fraction of each constraint's own. Left
  // to its default 1e-4 in the problem's scales it allowed 638 km of semi-major axis.
  std::vector<double> weights_;
  double previous_ = std::numeric_limits<double>::quiet_NaN();  // the last iteration's objective
  int calm_ = 0;          // consecutive feasible iterations whose objective moved by at most tolerance
  bool settled_ = false;  // stopped by that test
};

std::string status_words(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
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
  const std::lock_guard<std::mutex> one_at_a_time(ipopt_mutex());
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");  // no banner on stdout
  app->Options()->SetNumericValue("tol", tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", kSolverTolerance);  // of each tolerance (weights_)
  app->Options()->SetNumericValue("acceptable_constr_viol_tol", kSolverTolerance);
  // The start is the feasibility phase's feasible point: a small barrier parameter keeps IPOPT's
  // first steps near it, where the default 0.1 pulls the iterate towards the middle of the bounds
  // and out of the constraints (two of Delta III's perturbed starts never came back).
  app->Options()->SetNumericValue("mu_init", 1e-4);
  // The filter's bound on the constraint violation, theta_max = theta_max_fact * max(1, theta(x0)):
  // at its default 1e4 IPOPT left the feasible start for points a million tolerances out (two of
  // Delta III's perturbed starts), whose restoration never returned within the flight budget.
  app->Options()->SetNumericValue("theta_max_fact", 10.0);
  app->Options()->SetIntegerValue("max_iter", 100000);  // the flight budget stops it first
  if (app->Initialize("") != Ipopt::Solve_Succeeded) return {false, "IPOPT did not initialise"};  // "": no ipopt.opt
  Ipopt::SmartPtr<ScaledTnlp> nlp = new ScaledTnlp(problem, u, tolerance);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  const bool converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level || nlp->settled();
  return {converged && !problem.stopped(),
          nlp->settled() ? "the objective settled within tolerance, every constraint met" : status_words(status)};
}

}  // namespace ascent
