#include "output/optimization_report.h"

#include <cmath>

#include <fmt/format.h>

#include "output/optimization_units.h"
#include "output/text_table.h"

namespace ascent {
namespace {

// The constraint's settings, when the mission's block lists it at the same place (the result
// keeps the file's order); nullptr for a result that does not match the mission it is shown with.
const OptimizeConstraint* settings_of(const MissionSettings& mission, const OptimizationResult& result, std::size_t i) {
  if (!mission.optimize || mission.optimize->constraints.size() != result.constraints.size()) return nullptr;
  const OptimizeConstraint& c = mission.optimize->constraints[i];
  return constraint_goal_name(c) == result.constraints[i].goal ? &c : nullptr;
}

// The stage the objective is measured at, for a goal objective ("" otherwise).
std::string objective_at(const MissionSettings& mission) {
  if (!mission.optimize || mission.optimize->objective.kind != ObjectiveKind::goal) return {};
  const std::size_t at = mission.optimize->objective.at_stage_index;
  return at < mission.stages.size() ? mission.stages[at].id : std::string();
}

// What the mission asked: "semi_major_axis = 24361.14 km", "perigee_altitude >= 180 km",
// "max_dynamic_pressure <= 60000 Pa", each goal followed by where it holds.
std::string constraint_text(const OptimizationConstraint& c, const OptimizeConstraint* settings) {
  const char* unit = constraint_unit(c.goal);
  const std::string where = c.at.empty() ? std::string() : " at " + c.at;
  if (!settings) return c.goal + where;
  switch (settings->form) {
    case OptimizeConstraint::Form::equal: return fmt::format("{} = {}{}", c.goal, report_text(settings->value, unit), where);
    case OptimizeConstraint::Form::limit: return fmt::format("{} <= {}", c.goal, report_text(settings->value, unit));
    case OptimizeConstraint::Form::bounded: break;
  }
  if (settings->min && settings->max) {
    return fmt::format("{} <= {} <= {}{}", report_text(*settings->min, unit), c.goal, report_text(*settings->max, unit), where);
  }
  if (settings->min) return fmt::format("{} >= {}{}", c.goal, report_text(*settings->min, unit), where);
  if (settings->max) return fmt::format("{} <= {}{}", c.goal, report_text(*settings->max, unit), where);
  return c.goal + where;
}

// "min" or "max" for a variable at a bound (the nearer one), "no" otherwise.
const char* bound_text(const OptimizationVariable& v) {
  if (!v.at_bound) return "no";
  return std::fabs(v.value - v.min) <= std::fabs(v.value - v.max) ? "min" : "max";
}

// What the point reported is, by the optimiser's status.
const char* point_words(const std::string& status) {
  if (status == "optimal") return "";
  if (status == "infeasible") return "; the least infeasible point found";
  // max_evaluations, or the solver's own failure: solve/optimize.cpp reports the best feasible
  // point flown (a start that does not fly is a failed flight, reported as one).
  return "; the best feasible point found";
}

}  // namespace

void write_optimization_json(JsonWriter& out, const OptimizationResult& result, const MissionSettings& mission) {
  out.begin_object();
  out.key("status").value(result.status);
  out.key("objective").begin_object();
  out.key("name").value(result.objective);
  out.key("maximize").value(result.maximize);
  if (const std::string at = objective_at(mission); !at.empty()) out.key("at").value(at);
  out.key("value").value(result.objective_value);
  out.key("unit").value(objective_unit(result.objective));
  out.end_object();
  out.key("iterations").value(result.iterations);
  out.key("evaluations").value(result.evaluations);
  out.key("kkt_residual").value(result.kkt_residual);  // null without a point of derivatives
  out.key("variables").begin_array();
  for (const OptimizationVariable& v : result.variables) {
    out.begin_object();
    out.key("path").value(v.path);
    out.key("value").value(v.value);
    out.key("min").value(v.min);
    out.key("max").value(v.max);
    out.key("at_bound").value(v.at_bound);
    out.key("multiplier");
    if (v.multiplier) {
      out.value(*v.multiplier);
    } else {
      out.null();  // free, or no multipliers computed
    }
    out.key("unit").value(variable_unit(mission, v.path));
    out.end_object();
  }
  out.end_array();
  out.key("constraints").begin_array();
  for (const OptimizationConstraint& c : result.constraints) {
    out.begin_object();
    out.key("at");
    if (c.at.empty()) {
      out.null();  // a flight limit holds over the whole flight
    } else {
      out.value(c.at);
    }
    out.key("goal").value(c.goal);
    out.key("value").value(c.value);
    out.key("violation").value(c.violation);
    out.key("tolerance").value(c.tolerance);
    out.key("met").value(c.met());
    out.key("multiplier").value(c.multiplier);
    out.key("unit").value(constraint_unit(c.goal));
    out.end_object();
  }
  out.end_array();
  out.end_object();
}

std::string optimization_text(const OptimizationResult& result, const MissionSettings& mission) {
  using Align = TextTable::Align;
  const std::string at = objective_at(mission);
  const char* objective_si = objective_unit(result.objective);
  std::string out = fmt::format("optimisation: {} {}{}: {}, {} iteration{}, {} flight{}\n",
                                result.maximize ? "maximize" : "minimize", result.objective,
                                at.empty() ? "" : " at the end of " + at, result.status, result.iterations,
                                result.iterations == 1 ? "" : "s", result.evaluations, result.evaluations == 1 ? "" : "s");
  if (std::isfinite(result.kkt_residual)) out += fmt::format("  kkt_residual = {:.3g}\n", result.kkt_residual);
  // The objective in its SI unit, as a value to paste back (payload in kg, a time in s).
  out += fmt::format("  {} = {}{}\n", result.objective,
                     *objective_si ? fmt::format("{} {}", result.objective_value, objective_si)
                                   : fmt::format("{}", result.objective_value),
                     point_words(result.status));

  // Variables in SI, as a target's values: each is a number of the mission file, in the path's unit.
  TextTable variables(
      {{"variable", Align::left}, {"value"}, {"min"}, {"max"}, {"at bound", Align::left}, {"multiplier"}});
  for (const OptimizationVariable& v : result.variables) {
    const char* unit = variable_unit(mission, v.path);
    const auto cell = [unit](double x) { return *unit ? fmt::format("{} {}", x, unit) : fmt::format("{}", x); };
    variables.add_row({v.path, cell(v.value), cell(v.min), cell(v.max), bound_text(v),
                       v.multiplier ? multiplier_text(*v.multiplier, objective_si, unit) : ""});
  }
  out += variables.render("  ");

  if (!result.constraints.empty()) {
    TextTable constraints({{"constraint", Align::left},
                           {"value"},
                           {"violation"},
                           {"tolerance"},
                           {"met", Align::left},
                           {"multiplier"}});
    for (std::size_t i = 0; i < result.constraints.size(); ++i) {
      const OptimizationConstraint& c = result.constraints[i];
      const char* unit = constraint_unit(c.goal);
      constraints.add_row({constraint_text(c, settings_of(mission, result, i)), report_text(c.value, unit),
                           report_text(c.violation, unit), report_text(c.tolerance, unit), c.met() ? "yes" : "no",
                           multiplier_text(c.multiplier, objective_si, unit)});
    }
    out += constraints.render("  ");
  }
  return out + '\n';
}

}  // namespace ascent
