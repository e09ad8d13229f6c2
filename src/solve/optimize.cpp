#include "solve/optimize.h"

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "loader/field_table.h"
#include "loader/si_units.h"
#include "solve/nlp_solvers.h"
#include "solve/optimization_flight.h"
#include "solve/optimization_point.h"
#include "solve/scaled_problem.h"

namespace ascent {
namespace {

OptimizationResult result_at(const MissionSettings& mission, const ScaledProblem& problem, const ScaledPoint& point,
                             const std::string& status) {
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
    r.variables.push_back({v.path, x[j], v.min, v.max, x[j] - v.min <= slack || v.max - x[j] <= slack});
  }
  for (std::size_t i = 0; i < settings.constraints.size(); ++i) {
    const OptimizeConstraint& c = settings.constraints[i];
    OptimizationConstraint out;
    out.goal = constraint_goal_name(c);
    if (c.form != OptimizeConstraint::Form::limit) out.at = mission.stages.at(c.at_stage_index).id;
    out.value = point.measure.flew() ? point.measure.constraint_values[i] : std::nan("");
    out.violation = point.measure.flew() ? constraint_violation(c, out.value) : std::nan("");
    out.tolerance = c.tolerance;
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

const char* method_name(OptimizeMethod method) { return method == OptimizeMethod::ipopt ? "IPOPT" : "NLopt SLSQP"; }

}  // namespace

Summary solve_optimization(const MissionSettings& mission, const SolveObservers& observers) {
  const OptimizeSettings& settings = *mission.optimize;
  ScaledProblem problem(mission, observers);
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
  const SolverEnd end = settings.method == OptimizeMethod::ipopt ? run_ipopt(problem, u, settings.tolerance)
                                                                 : run_slsqp(problem, u, settings.tolerance);
  problem.rethrow_held();

  // The point reported: the solver's last one when it is an optimum; else the best feasible point
  // flown (not an optimum), else the least infeasible one.
  std::optional<ScaledPoint> last;
  if (!problem.budget_spent()) problem.guarded([&] { last = problem.at(u, false); });
  problem.rethrow_held();
  std::string status, reason;
  Termination termination = Termination::ok;
  const ScaledPoint* reported = nullptr;
  if (last && end.converged && last->feasible()) {
    status = "optimal";
    reported = &*last;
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
  OptimizationResult result = result_at(mission, problem, *reported, status);
  if (termination == Termination::infeasible) {
    reason = fmt::format("no feasible point found in {} flight{} ({}: {}); at the least infeasible one, {}",
                         problem.flights(), problem.flights() == 1 ? "" : "s", method_name(settings.method),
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
