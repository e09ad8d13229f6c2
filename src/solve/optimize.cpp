#include "solve/optimize.h"

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "loader/field_table.h"
#include "loader/si_units.h"
#include "solve/feasibility_phase.h"
#include "solve/nlp_solvers.h"
#include "solve/optimality.h"
#include "solve/optimization_flight.h"
#include "solve/optimization_point.h"
#include "solve/scaled_problem.h"

namespace ascent {
namespace {

OptimizationResult result_at(const MissionSettings& mission, const ScaledProblem& problem, const ScaledPoint& point,
                             const std::string& status, const Optimality* optimality = nullptr) {
  const OptimizeSettings& settings = *mission.optimize;
  OptimizationResult r;
  r.status = status;
  r.objective = objective_name(settings.objective);
  r.maximize = settings.objective.maximize;
  r.objective_value = point.measure.flew() ? point.measure.objective : std::nan("");
  r.iterations = problem.iterations();
  r.evaluations = problem.flights();
  r.seconds_per_flight = problem.seconds_per_flight();
  const std::vector<double> x = problem.values_at(point.u);
  for (std::size_t j = 0; j < x.size(); ++j) {
    const OptimizeVariable& v = settings.vary[j];
    const double slack = 1e-9 * (v.max - v.min);
    r.variables.push_back({v.path, x[j], v.min, v.max, x[j] - v.min <= slack || v.max - x[j] <= slack, std::nullopt});
    if (optimality && r.variables.back().at_bound) r.variables.back().multiplier = optimality->variable_multipliers[j];
  }
  if (optimality) r.kkt_residual = optimality->kkt_residual;
  for (std::size_t i = 0; i < settings.constraints.size(); ++i) {
    const OptimizeConstraint& c = settings.constraints[i];
    OptimizationConstraint out;
    out.goal = constraint_goal_name(c);
    if (c.form != OptimizeConstraint::Form::limit) out.at = mission.stages.at(c.at_stage_index).id;
    out.value = point.measure.flew() ? point.measure.constraint_values[i] : std::nan("");
    out.violation = point.measure.flew() ? constraint_violation(c, out.value) : std::nan("");
    out.tolerance = c.tolerance;
    out.multiplier = optimality ? optimality->constraint_multipliers[i] : std::nan("");
    r.constraints.push_back(std::move(out));
  }
  return r;
}

// "phase4 perigee_altitude = 171200 m is 8800 m outside its constraint (tolerance 1 m)": the
// constraint furthest outside its tolerance.
std::string worst_constraint_text(const MissionSettings& mission, const OptimizationResult& r) {
  std::size_t worst = r.constraints.size();
  for (std::size_t i = 0; i < r.constraints.size(); ++i) {
    const OptimizationConstraint& c = r.constraints[i];
    if (worst == r.constraints.size() ||
        c.violation / c.tolerance > r.constraints[worst].violation / r.constraints[worst].tolerance) {
      worst = i;
    }
  }
  if (worst == r.constraints.size()) return "the flight fails";
  const OptimizationConstraint& c = r.constraints[worst];
  const OptimizeConstraint& spec = mission.optimize->constraints[worst];
  const char* unit = spec.form != OptimizeConstraint::Form::limit             ? si_unit(spec.goal)
                     : spec.limit == FlightLimit::max_dynamic_pressure ? "Pa"
                                                                       : "m/s^2";
  // In the units the text report prints (km, km/s), to 7 digits: a sentence, not data.
  auto shown = [unit](double si) {
    const ReportValue v = in_report_units(unit, si);
    return *v.unit ? fmt::format("{:.7g} {}", v.value, v.unit) : fmt::format("{:.7g}", v.value);
  };
  const std::string where = c.at.empty() ? c.goal : c.at + " " + c.goal;
  return fmt::format("{} = {} is {} outside its constraint (tolerance {})", where, shown(c.value), shown(c.violation),
                     shown(c.tolerance));
}

// The contract's bound on the KKT residual for `status: optimal` (interface.md, "Optimal ascent").
constexpr double kKktTolerance = 1e-4;

const char* method_name(OptimizeMethod method) { return method == OptimizeMethod::ipopt ? "IPOPT" : "NLopt SLSQP"; }

}  // namespace

Summary solve_optimization(const MissionSettings& mission, const SolveObservers& observers) {
  const OptimizeSettings& settings = *mission.optimize;
  ScaledProblem problem(mission, observers, observers.gradient_jobs);
  std::vector<double> u = problem.start();
  if (!problem.last().measure.flew()) {
    Summary s;
    s.mission = mission.name;
    s.flight_model = mission.flight.model;
    s.termination = *problem.last().measure.failure;
    s.reason = "the optimisation's start does not fly: " + problem.last().measure.failure_reason;
    s.optimization = result_at(mission, problem, problem.last(), "failed");
    return s;
  }
  // The feasibility phase first, for both solvers: they start from the point it reaches (or
  // from the least violated one, where it could not).
  std::string feasibility_words;
  if (settings.constraints.size() > 0 && problem.last().worst_violation > 0.01) {
    const FeasibilityEnd found = find_feasible_point(problem, u, 0.01);
    feasibility_words = found.words;
    problem.rethrow_held();
  }
  SolverEnd end{false, "max_evaluations"};
  if (!problem.stopped()) {
    end = settings.method == OptimizeMethod::ipopt ? run_ipopt(problem, u, settings.tolerance)
                                                   : run_slsqp(problem, u, settings.tolerance);
  }
  problem.rethrow_held();

  // The point reported: the solver's last iterate when it is an optimum, with its multipliers;
  // else the best feasible point flown (not an optimum), else the least infeasible one.
  const std::optional<ScaledPoint>& last = problem.last_iterate();
  std::string status, reason;
  Termination termination = Termination::ok;
  const ScaledPoint* reported = nullptr;
  std::optional<Optimality> optimality;
  if (last && end.converged && last->feasible()) {
    reported = &*last;
    optimality = optimality_at(problem, *last, settings);
    // The contract's first-order test: a solver that stopped where the Lagrangian's gradient is
    // not zero stopped short of an optimum.
    if (optimality->kkt_residual <= kKktTolerance) {
      status = "optimal";
    } else {
      status = "not_optimal";
      termination = Termination::not_optimal;
      reason = fmt::format("the solver stopped ({}: {}) where the KKT residual is {:.3g}, above {:g}: not an optimum",
                           method_name(settings.method), end.words, optimality->kkt_residual, kKktTolerance);
    }
  } else if (problem.best_feasible()) {
    status = problem.budget_spent() ? "max_evaluations" : "failed";
    termination = Termination::not_optimal;
    reported = &*problem.best_feasible();
    reason = problem.budget_spent()
                 ? fmt::format("no optimum within max_evaluations ({} flights): the best feasible point flown is "
                               "reported", settings.max_evaluations)
                 : fmt::format("the solver stopped short of an optimum ({}: {}): the best feasible point flown is "
                               "reported", method_name(settings.method), end.words);
  } else {
    status = "infeasible";
    termination = Termination::infeasible;
    reported = problem.least_infeasible() ? &*problem.least_infeasible() : &problem.last();
  }
  OptimizationResult result = result_at(mission, problem, *reported, status, optimality ? &*optimality : nullptr);
  if (termination == Termination::infeasible) {
    reason = fmt::format("no feasible point found in {} flight{} (feasibility phase: {}; {}: {}); at the least "
                         "infeasible one, {}",
                         problem.flights(), problem.flights() == 1 ? "" : "s",
                         feasibility_words.empty() ? "not run" : feasibility_words, method_name(settings.method),
                         problem.budget_spent() ? "max_evaluations" : end.words, worst_constraint_text(mission, result));
  }

  // The final flight at the point reported, as any solve flies it: with every output.
  std::optional<MissionSettings> at = mission_at_result(mission, result);
  Summary summary;
  if (at) {
    at->optimize.reset();
    summary = solve_mission(*at, observers);
  } else {
    summary.flight_model = mission.flight.model;
    summary.termination = reported->measure.failure.value_or(Termination::parameter_out_of_range);
    summary.reason = reported->measure.failure_reason;
  }
  summary.mission = mission.name;
  summary.optimization = std::move(result);
  if (summary.ok() && termination != Termination::ok) {
    summary.termination = termination;
    summary.reason = reason;
  }
  return summary;
}

}  // namespace ascent
