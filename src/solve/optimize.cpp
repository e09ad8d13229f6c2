#include "solve/optimize.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlopt.h>

#include "loader/field_table.h"
#include "loader/si_units.h"
#include "solve/optimization_flight.h"
#include "solve/optimization_point.h"
#include "solve/trial.h"

namespace ascent {
namespace {

using Clock = std::chrono::steady_clock;

// The solver's flights ran out (max_evaluations): thrown out of the callbacks, caught around them.
struct FlightBudgetSpent {};

// A constraint as the solver sees it: c(x) = 0 (an equality) or c(x) <= 0, scaled.
struct ScaledConstraint {
  std::size_t index = 0;  // into the mission's constraints
  enum class Side { equal, above_min, below_max } side = Side::equal;
};

// A point flown: where, what it measured, and the scaled functions there.
struct Flown {
  std::vector<double> u;  // in [0, 1] per variable
  OptimizationMeasure measure;
  double objective = 0.0;         // scaled, to be minimised
  std::vector<double> equal;      // scaled equality constraints
  std::vector<double> inequal;    // scaled inequality constraints (<= 0)
  double worst_violation = 0.0;   // the largest violation over its tolerance; <= 1: feasible
};

double kind_scale(units::Kind kind, const MissionSettings& mission) {
  const EnvironmentSettings& env = mission.environment;
  switch (kind) {
    case units::Kind::length: return env.earth_radius_m;
    case units::Kind::speed: return std::sqrt(env.gravitational_parameter_m3_s2 / env.earth_radius_m);
    case units::Kind::mass: return mission.stages.front().initial_mass_kg;
    case units::Kind::time: {
      double total = 0.0;
      for (const StageSettings& s : mission.stages) total += s.duration_s;
      return total > 0.0 ? total : 1.0;
    }
    default: return 1.0;  // angles (rad) and pure numbers
  }
}

double violation_of(const OptimizeConstraint& c, double value) {
  switch (c.form) {
    case OptimizeConstraint::Form::equal: return std::fabs(goal_residual(c.goal, value, c.value));
    case OptimizeConstraint::Form::bounded:
      return std::max({0.0, c.min ? *c.min - value : 0.0, c.max ? value - *c.max : 0.0});
    case OptimizeConstraint::Form::limit: return std::max(0.0, value - c.value);
  }
  return 0.0;
}

class Optimizer {
 public:
  Optimizer(const MissionSettings& mission, const SolveObservers& observers)
      : mission_(mission), settings_(*mission.optimize), point_(mission), observers_(observers) {
    for (std::size_t i = 0; i < settings_.constraints.size(); ++i) {
      const OptimizeConstraint& c = settings_.constraints[i];
      scales_.push_back(constraint_scale(c));
      if (c.form == OptimizeConstraint::Form::equal) {
        equalities_.push_back({i, ScaledConstraint::Side::equal});
      } else if (c.form == OptimizeConstraint::Form::limit) {
        inequalities_.push_back({i, ScaledConstraint::Side::below_max});
      } else {
        if (c.min) inequalities_.push_back({i, ScaledConstraint::Side::above_min});
        if (c.max) inequalities_.push_back({i, ScaledConstraint::Side::below_max});
      }
    }
    const double noise = mission.integrator.method == IntegratorMethod::dopri5 ? mission.integrator.tolerance : 1e-13;
    step_ = std::cbrt(std::max(noise, 1e-15));
  }

  Summary run();

 private:
  double constraint_scale(const OptimizeConstraint& c) const {
    if (c.form == OptimizeConstraint::Form::limit) return c.value > 0.0 ? c.value : 1.0;
    return kind_scale(loader::goal_spec(c.goal).unit, mission_);
  }
  double objective_kind_scale() const {
    const OptimizeObjective& o = settings_.objective;
    switch (o.kind) {
      case ObjectiveKind::final_mass:
      case ObjectiveKind::payload: return kind_scale(units::Kind::mass, mission_);
      case ObjectiveKind::final_time: return kind_scale(units::Kind::time, mission_);
      case ObjectiveKind::goal: return kind_scale(loader::goal_spec(o.goal).unit, mission_);
    }
    return 1.0;
  }

  std::vector<double> values_at(const std::vector<double>& u) const {
    std::vector<double> x(u.size());
    for (std::size_t j = 0; j < u.size(); ++j) {
      const OptimizeVariable& v = settings_.vary[j];
      x[j] = u[j] <= 0.0 ? v.min : u[j] >= 1.0 ? v.max : v.min + u[j] * (v.max - v.min);
    }
    return x;
  }

  Flown fly(const std::vector<double>& u);
  const Flown& centre(const std::vector<double>& u, bool with_gradient);
  void finite_differences(const Flown& at);
  void progress();

  static double objective_callback(unsigned n, const double* u, double* gradient, void* self);
  static double restoration_callback(unsigned n, const double* u, double* gradient, void* self);
  nlopt_result restore_feasibility(std::vector<double>& u);
  nlopt_result optimize_from(std::vector<double>& u);
  static void equality_callback(unsigned m, double* result, unsigned n, const double* u, double* gradient, void* self);
  static void inequality_callback(unsigned m, double* result, unsigned n, const double* u, double* gradient,
                                  void* self);
  template <class F>
  void guarded(F&& f);

  OptimizationResult result_at(const Flown& point, const std::string& status) const;

  const MissionSettings& mission_;
  const OptimizeSettings& settings_;
  OptimizationPoint point_;
  const SolveObservers& observers_;
  std::vector<double> scales_;  // per mission constraint
  std::vector<ScaledConstraint> equalities_, inequalities_;
  double step_ = 1e-4;
  double objective_scale_ = 1.0;
  // What a point that does not fly returns (scaled): worse than any seen, so that the solver's line
  // search steps back from it.
  double failed_objective_ = 1.0;
  double failed_constraint_ = 10.0;
  double failed_squares_ = 1.0;

  nlopt_opt opt_ = nullptr;
  std::exception_ptr exception_;
  bool budget_spent_ = false;

  Flown cached_;
  bool cached_has_gradient_ = false;
  std::vector<double> objective_gradient_;  // at cached_
  std::vector<double> equal_jacobian_;      // row-major: equality i, variable j
  std::vector<double> inequal_jacobian_;
  bool have_good_gradient_ = false;

  int flights_ = 0;
  int iterations_ = 0;
  Clock::duration flight_time_{};
  std::optional<Flown> best_feasible_;
  std::optional<Flown> least_infeasible_;
};

Flown Optimizer::fly(const std::vector<double>& u) {
  if (flights_ >= settings_.max_evaluations) throw FlightBudgetSpent{};
  ++flights_;
  Flown f;
  f.u = u;
  std::string problem;
  const auto started = Clock::now();
  std::optional<MissionSettings> m = point_.mission_at(mission_, values_at(u), problem);
  if (!m) {
    f.measure.failure = Termination::parameter_out_of_range;
    f.measure.failure_reason = problem;
  } else {
    f.measure = measure_optimization_flight(*m);
  }
  flight_time_ += Clock::now() - started;
  if (!f.measure.flew()) {
    f.objective = failed_objective_;
    f.equal.assign(equalities_.size(), failed_constraint_);
    f.inequal.assign(inequalities_.size(), failed_constraint_);
    f.worst_violation = std::numeric_limits<double>::infinity();
    return f;
  }
  const double sign = settings_.objective.maximize ? -1.0 : 1.0;
  f.objective = sign * f.measure.objective / objective_scale_;
  failed_objective_ = std::max(failed_objective_, f.objective + 1.0);
  for (const ScaledConstraint& s : equalities_) {
    const OptimizeConstraint& c = settings_.constraints[s.index];
    f.equal.push_back(goal_residual(c.goal, f.measure.constraint_values[s.index], c.value) / scales_[s.index]);
  }
  for (const ScaledConstraint& s : inequalities_) {
    const OptimizeConstraint& c = settings_.constraints[s.index];
    const double value = f.measure.constraint_values[s.index];
    const double bound = s.side == ScaledConstraint::Side::above_min ? *c.min : c.form == OptimizeConstraint::Form::limit ? c.value : *c.max;
    f.inequal.push_back((s.side == ScaledConstraint::Side::above_min ? bound - value : value - bound) / scales_[s.index]);
  }
  for (std::size_t i = 0; i < settings_.constraints.size(); ++i) {
    const OptimizeConstraint& c = settings_.constraints[i];
    f.worst_violation = std::max(f.worst_violation, violation_of(c, f.measure.constraint_values[i]) / c.tolerance);
  }
  for (double c : f.equal) failed_constraint_ = std::max(failed_constraint_, 10.0 * (std::fabs(c) + 1.0));
  for (double c : f.inequal) failed_constraint_ = std::max(failed_constraint_, 10.0 * (c + 1.0));
  if (f.worst_violation <= 1.0) {
    if (!best_feasible_ || f.objective < best_feasible_->objective) best_feasible_ = f;
  } else if (!least_infeasible_ || f.worst_violation < least_infeasible_->worst_violation) {
    least_infeasible_ = f;
  }
  return f;
}

// The derivatives of every scaled function at `at` (which flew), by differences in each variable.
void Optimizer::finite_differences(const Flown& at) {
  const std::size_t n = at.u.size(), ne = equalities_.size(), ni = inequalities_.size();
  objective_gradient_.assign(n, 0.0);
  equal_jacobian_.assign(ne * n, 0.0);
  inequal_jacobian_.assign(ni * n, 0.0);
  auto shifted = [&](std::size_t j, double by) {
    std::vector<double> u = at.u;
    u[j] += by;
    return fly(u);
  };
  auto set_column = [&](std::size_t j, const Flown& a, const Flown& b, const Flown& c, double wa, double wb, double wc,
                        double h) {
    objective_gradient_[j] = (wa * a.objective + wb * b.objective + wc * c.objective) / h;
    for (std::size_t i = 0; i < ne; ++i) equal_jacobian_[i * n + j] = (wa * a.equal[i] + wb * b.equal[i] + wc * c.equal[i]) / h;
    for (std::size_t i = 0; i < ni; ++i)
      inequal_jacobian_[i * n + j] = (wa * a.inequal[i] + wb * b.inequal[i] + wc * c.inequal[i]) / h;
  };
  for (std::size_t j = 0; j < n; ++j) {
    const double h = step_;
    if (at.u[j] - h >= 0.0 && at.u[j] + h <= 1.0) {
      const Flown up = shifted(j, h), down = shifted(j, -h);
      if (up.measure.flew() && down.measure.flew()) {
        set_column(j, up, down, at, 0.5, -0.5, 0.0, h);
      } else if (up.measure.flew()) {
        set_column(j, up, at, at, 1.0, -1.0, 0.0, h);
      } else if (down.measure.flew()) {
        set_column(j, at, down, at, 1.0, -1.0, 0.0, h);
      }
      continue;
    }
    // At (or near) a bound: the one-sided difference of second order, into the range.
    const double d = at.u[j] - h < 0.0 ? h : -h;
    const Flown one = shifted(j, d), two = shifted(j, 2.0 * d);
    if (one.measure.flew() && two.measure.flew()) {
      set_column(j, one, two, at, 2.0, -0.5, -1.5, d);
    } else if (one.measure.flew()) {
      set_column(j, one, at, at, 1.0, -1.0, 0.0, d);
    }
  }
}

const Flown& Optimizer::centre(const std::vector<double>& u, bool with_gradient) {
  const bool same = !cached_.u.empty() && cached_.u == u;
  if (same && (cached_has_gradient_ || !with_gradient)) return cached_;
  if (!same) {
    cached_ = fly(u);
    cached_has_gradient_ = false;
  }
  if (with_gradient) {
    ++iterations_;
    if (cached_.measure.flew()) {
      finite_differences(cached_);
      have_good_gradient_ = true;
    } else if (!have_good_gradient_) {
      const std::size_t n = u.size();
      objective_gradient_.assign(n, 0.0);
      equal_jacobian_.assign(equalities_.size() * n, 0.0);
      inequal_jacobian_.assign(inequalities_.size() * n, 0.0);
    }  // else: the last good gradient stands, and the solver's line search steps back
    cached_has_gradient_ = true;
    progress();
  }
  return cached_;
}

void Optimizer::progress() {
  if (!observers_.on_optimization_progress) return;
  OptimizationProgress p;
  p.iteration = iterations_;
  p.evaluations = flights_;
  p.objective_value = cached_.measure.flew() ? cached_.measure.objective : std::nan("");
  p.max_violation = cached_.worst_violation;
  observers_.on_optimization_progress(p);
}

template <class F>
void Optimizer::guarded(F&& f) {
  try {
    f();
  } catch (const FlightBudgetSpent&) {
    budget_spent_ = true;
    nlopt_force_stop(opt_);
  } catch (...) {
    exception_ = std::current_exception();  // an interrupt: rethrown once the solver has returned
    nlopt_force_stop(opt_);
  }
}

double Optimizer::objective_callback(unsigned n, const double* u, double* gradient, void* self) {
  auto* o = static_cast<Optimizer*>(self);
  double value = o->failed_objective_;
  o->guarded([&] {
    const Flown& f = o->centre(std::vector<double>(u, u + n), gradient != nullptr);
    value = f.objective;
    if (gradient) std::copy(o->objective_gradient_.begin(), o->objective_gradient_.end(), gradient);
  });
  return value;
}

// Half the sum of the squared scaled violations: least squares on the constraints, bounds alone.
double Optimizer::restoration_callback(unsigned n, const double* u, double* gradient, void* self) {
  auto* o = static_cast<Optimizer*>(self);
  double value = o->failed_squares_;
  o->guarded([&] {
    const Flown& f = o->centre(std::vector<double>(u, u + n), gradient != nullptr);
    if (gradient) std::fill(gradient, gradient + n, 0.0);
    if (!f.measure.flew()) {
      value = o->failed_squares_;
      return;
    }
    value = 0.0;
    auto add = [&](double c, const double* row) {
      value += 0.5 * c * c;
      if (gradient)
        for (unsigned j = 0; j < n; ++j) gradient[j] += c * row[j];
    };
    for (std::size_t i = 0; i < f.equal.size(); ++i) add(f.equal[i], &o->equal_jacobian_[i * n]);
    for (std::size_t i = 0; i < f.inequal.size(); ++i)
      if (f.inequal[i] > 0.0) add(f.inequal[i], &o->inequal_jacobian_[i * n]);
    o->failed_squares_ = std::max(o->failed_squares_, 10.0 * value + 1.0);
    if (f.worst_violation <= 1.0) nlopt_force_stop(o->opt_);  // feasible: the optimisation proper starts here
  });
  return value;
}

// From an infeasible start, a feasible point first: SLSQP on the constraints' least squares. An
// optimiser that starts far outside its constraints (a user's guess) otherwise meets linearised
// constraints it cannot satisfy and stalls; the squares always have a descent direction.
nlopt_result Optimizer::restore_feasibility(std::vector<double>& u) {
  const unsigned n = static_cast<unsigned>(u.size());
  opt_ = nlopt_create(NLOPT_LD_SLSQP, n);
  const std::vector<double> lower(n, 0.0), upper(n, 1.0);
  nlopt_set_lower_bounds(opt_, lower.data());
  nlopt_set_upper_bounds(opt_, upper.data());
  nlopt_set_min_objective(opt_, restoration_callback, this);
  nlopt_set_ftol_rel(opt_, 1e-14);
  double minimum = 0.0;
  const nlopt_result code = nlopt_optimize(opt_, u.data(), &minimum);
  nlopt_destroy(opt_);
  opt_ = nullptr;
  return code;
}

void Optimizer::equality_callback(unsigned m, double* result, unsigned n, const double* u, double* gradient,
                                  void* self) {
  auto* o = static_cast<Optimizer*>(self);
  std::fill(result, result + m, 1.0);
  o->guarded([&] {
    const Flown& f = o->centre(std::vector<double>(u, u + n), gradient != nullptr);
    std::copy(f.equal.begin(), f.equal.end(), result);
    if (gradient) std::copy(o->equal_jacobian_.begin(), o->equal_jacobian_.end(), gradient);
  });
}

void Optimizer::inequality_callback(unsigned m, double* result, unsigned n, const double* u, double* gradient,
                                    void* self) {
  auto* o = static_cast<Optimizer*>(self);
  std::fill(result, result + m, 1.0);
  o->guarded([&] {
    const Flown& f = o->centre(std::vector<double>(u, u + n), gradient != nullptr);
    std::copy(f.inequal.begin(), f.inequal.end(), result);
    if (gradient) std::copy(o->inequal_jacobian_.begin(), o->inequal_jacobian_.end(), gradient);
  });
}

OptimizationResult Optimizer::result_at(const Flown& point, const std::string& status) const {
  OptimizationResult r;
  r.status = status;
  r.objective = objective_name(settings_.objective);
  r.maximize = settings_.objective.maximize;
  r.objective_value = point.measure.objective;
  r.iterations = iterations_;
  r.evaluations = flights_;
  r.seconds_per_flight = flights_ > 0 ? std::chrono::duration<double>(flight_time_).count() / flights_ : 0.0;
  const std::vector<double> x = values_at(point.u);
  for (std::size_t j = 0; j < x.size(); ++j) {
    const OptimizeVariable& v = settings_.vary[j];
    const double slack = 1e-9 * (v.max - v.min);
    r.variables.push_back({v.path, x[j], v.min, v.max, x[j] - v.min <= slack || v.max - x[j] <= slack});
  }
  for (std::size_t i = 0; i < settings_.constraints.size(); ++i) {
    const OptimizeConstraint& c = settings_.constraints[i];
    OptimizationConstraint out;
    if (c.form == OptimizeConstraint::Form::limit) {
      out.goal = c.limit == FlightLimit::max_dynamic_pressure ? "max_dynamic_pressure" : "max_acceleration";
    } else {
      out.at = mission_.stages.at(c.at_stage_index).id;
      out.goal = std::string(loader::goal_spec(c.goal).key);
    }
    out.value = point.measure.flew() ? point.measure.constraint_values[i] : std::nan("");
    out.violation = point.measure.flew() ? violation_of(c, out.value) : std::nan("");
    out.tolerance = c.tolerance;
    r.constraints.push_back(std::move(out));
  }
  return r;
}

// "burn4 perigee_altitude = 171.2 km misses its minimum 180 km by 8.8 km (tolerance 1 m)": the
// constraint furthest outside its tolerance at `point`.
std::string worst_constraint_text(const MissionSettings& mission, const OptimizationResult& r) {
  const OptimizationConstraint* worst = nullptr;
  for (const OptimizationConstraint& c : r.constraints) {
    if (!worst || c.violation / c.tolerance > worst->violation / worst->tolerance) worst = &c;
  }
  if (worst == nullptr) return "";
  const OptimizeConstraint& spec = mission.optimize->constraints[static_cast<std::size_t>(worst - r.constraints.data())];
  const char* unit = spec.form == OptimizeConstraint::Form::limit
                         ? (spec.limit == FlightLimit::max_dynamic_pressure ? "Pa" : "m/s^2")
                         : si_unit(spec.goal);
  const std::string where = worst->at.empty() ? worst->goal : worst->at + " " + worst->goal;
  return fmt::format("{} = {} {} is {} {} outside its constraint (tolerance {} {})", where, worst->value, unit,
                     worst->violation, unit, worst->tolerance, unit);
}

// SLSQP on the problem itself, from `u` (left at the solver's last point).
nlopt_result Optimizer::optimize_from(std::vector<double>& u) {
  const std::size_t n = u.size();
  opt_ = nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(n));
  const std::vector<double> lower(n, 0.0), upper(n, 1.0);
  nlopt_set_lower_bounds(opt_, lower.data());
  nlopt_set_upper_bounds(opt_, upper.data());
  nlopt_set_min_objective(opt_, objective_callback, this);
  if (!equalities_.empty()) {
    const std::vector<double> tol(equalities_.size(), 0.0);
    nlopt_add_equality_mconstraint(opt_, static_cast<unsigned>(equalities_.size()), equality_callback, this, tol.data());
  }
  if (!inequalities_.empty()) {
    const std::vector<double> tol(inequalities_.size(), 0.0);
    nlopt_add_inequality_mconstraint(opt_, static_cast<unsigned>(inequalities_.size()), inequality_callback, this,
                                     tol.data());
  }
  nlopt_set_ftol_rel(opt_, settings_.tolerance);
  double minimum = 0.0;
  const nlopt_result code = nlopt_optimize(opt_, u.data(), &minimum);
  nlopt_destroy(opt_);
  opt_ = nullptr;
  return code;
}

Summary Optimizer::run() {
  const std::size_t n = settings_.vary.size();
  std::vector<double> u(n);
  for (std::size_t j = 0; j < n; ++j) {
    const OptimizeVariable& v = settings_.vary[j];
    u[j] = (v.start - v.min) / (v.max - v.min);
  }
  // The objective's scale: its size at the start, so the solver's relative tolerance means what
  // `tolerance` says; the kind's scale when the start does not fly or measures 0.
  objective_scale_ = 1.0;
  {
    const Flown start = fly(u);
    objective_scale_ = start.measure.flew() && std::fabs(start.measure.objective) > 0.0
                           ? std::fabs(start.measure.objective)
                           : objective_kind_scale();
    cached_ = fly(u);  // the start again, scaled: flown twice, once to learn the scale
    if (!cached_.measure.flew()) {
      Summary s;
      s.mission = mission_.name;
      s.flight_model = mission_.flight.model;
      s.termination = *cached_.measure.failure;
      s.reason = "the optimisation's start does not fly: " + cached_.measure.failure_reason;
      s.optimization = result_at(cached_, "failed");
      return s;
    }
  }

  if (cached_.worst_violation > 1.0 && !settings_.constraints.empty()) {
    restore_feasibility(u);
    if (exception_) std::rethrow_exception(exception_);
    if (budget_spent_) u = (least_infeasible_ ? *least_infeasible_ : cached_).u;
    if (best_feasible_) u = best_feasible_->u;  // the first feasible point: the restoration stopped there
  }

  const nlopt_result code = budget_spent_ ? NLOPT_MAXEVAL_REACHED : optimize_from(u);
  if (exception_) std::rethrow_exception(exception_);

  // The solver's last point, flown (it is the cached centre unless the budget ran out first).
  std::optional<Flown> last;
  if (!budget_spent_) last = centre(u, false);
  const bool converged = code == NLOPT_SUCCESS || code == NLOPT_FTOL_REACHED || code == NLOPT_XTOL_REACHED ||
                         code == NLOPT_ROUNDOFF_LIMITED;
  std::string status;
  Termination termination = Termination::ok;
  std::string reason;
  const Flown* reported = nullptr;
  if (last && converged && last->worst_violation <= 1.0) {
    status = "optimal";
    reported = &*last;
  } else if (best_feasible_) {
    status = budget_spent_ ? "max_evaluations" : "failed";
    termination = Termination::not_optimal;
    reported = &*best_feasible_;
    reason = budget_spent_ ? fmt::format("no optimum within max_evaluations ({} flights): the best feasible point "
                                         "flown is reported", settings_.max_evaluations)
                           : fmt::format("the solver stopped short of an optimum (NLopt SLSQP: {}): the best "
                                         "feasible point flown is reported", nlopt_result_to_string(code));
  } else {
    status = "infeasible";
    termination = Termination::infeasible;
    reported = least_infeasible_ ? &*least_infeasible_ : &cached_;
  }

  OptimizationResult result = result_at(*reported, status);
  if (termination == Termination::infeasible) {
    reason = fmt::format("no feasible point found in {} flights{}; at the least infeasible one, {}", flights_,
                         budget_spent_ ? " (max_evaluations)" : "", worst_constraint_text(mission_, result));
  }

  // The final flight at the point reported, as any solve flies it: with every output.
  std::string problem;
  MissionSettings at = *point_.mission_at(mission_, values_at(reported->u), problem);
  at.optimize.reset();
  Summary summary = solve_mission(at, observers_);
  summary.mission = mission_.name;
  summary.optimization = std::move(result);
  if (summary.ok() && termination != Termination::ok) {
    summary.termination = termination;
    summary.reason = reason;
  }
  return summary;
}

}  // namespace

Summary solve_optimization(const MissionSettings& mission, const SolveObservers& observers) {
  Optimizer optimizer(mission, observers);
  return optimizer.run();
}

}  // namespace ascent
