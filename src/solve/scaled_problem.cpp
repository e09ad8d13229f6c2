#include "solve/scaled_problem.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

#include "loader/field_table.h"
#include "solve/trial.h"

namespace ascent {
namespace {

using Clock = std::chrono::steady_clock;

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

double objective_kind_scale(const OptimizeObjective& o, const MissionSettings& mission) {
  switch (o.kind) {
    case ObjectiveKind::final_mass:
    case ObjectiveKind::payload: return kind_scale(units::Kind::mass, mission);
    case ObjectiveKind::final_time: return kind_scale(units::Kind::time, mission);
    case ObjectiveKind::goal: return kind_scale(loader::goal_spec(o.goal).unit, mission);
  }
  return 1.0;
}

// A bounded goal on a circle (raan, argument of perigee, longitude, heading) between a min and a
// max: the value taken the way round nearer the window's middle, as an equality's residual is
// wrapped, so that 284 deg against [-100 deg, -80 deg] is 4 deg above the max, not 364 deg. A
// single bound on a circle is compared as written.
double bounded_value(const OptimizeConstraint& c, double value) {
  if (c.form != OptimizeConstraint::Form::bounded || !c.min || !c.max || !loader::goal_spec(c.goal).circular) {
    return value;
  }
  const double middle = 0.5 * (*c.min + *c.max);
  return middle + std::remainder(value - middle, 2.0 * M_PI);
}

}  // namespace

double constraint_violation(const OptimizeConstraint& c, double value) {
  // A goal the flight does not define (NaN: the apogee of an escape, the heading of a vertical
  // rise) meets no constraint; std::max would otherwise drop it and call the point feasible.
  if (std::isnan(value)) return std::numeric_limits<double>::infinity();
  switch (c.form) {
    case OptimizeConstraint::Form::equal: return std::fabs(goal_residual(c.goal, value, c.value));
    case OptimizeConstraint::Form::bounded: {
      const double v = bounded_value(c, value);
      return std::max({0.0, c.min ? *c.min - v : 0.0, c.max ? v - *c.max : 0.0});
    }
    case OptimizeConstraint::Form::limit: return std::max(0.0, value - c.value);
  }
  return 0.0;
}

ScaledProblem::ScaledProblem(const MissionSettings& mission, const SolveObservers& observers, unsigned jobs)
    : mission_(mission), settings_(*mission.optimize), observers_(observers), jobs_(std::max(jobs, 1u)), point_(mission) {
  for (std::size_t i = 0; i < settings_.constraints.size(); ++i) {
    const OptimizeConstraint& c = settings_.constraints[i];
    if (c.form == OptimizeConstraint::Form::limit) {
      scales_.push_back(c.value > 0.0 ? c.value : 1.0);
      inequalities_.push_back({i, Constraint::Side::below_max});
      continue;
    }
    scales_.push_back(kind_scale(loader::goal_spec(c.goal).unit, mission_));
    if (c.form == OptimizeConstraint::Form::equal) {
      equalities_.push_back({i, Constraint::Side::equal});
    } else {
      if (c.min) inequalities_.push_back({i, Constraint::Side::above_min});
      if (c.max) inequalities_.push_back({i, Constraint::Side::below_max});
    }
  }
  const double noise = mission.integrator.method == IntegratorMethod::dopri5 ? mission.integrator.tolerance : 1e-13;
  step_ = std::cbrt(std::max(noise, 1e-15));
}

std::vector<double> ScaledProblem::scaled_tolerances(const std::vector<Constraint>& constraints) const {
  std::vector<double> out;
  for (const Constraint& c : constraints) out.push_back(settings_.constraints[c.index].tolerance / scales_[c.index]);
  return out;
}

std::vector<double> ScaledProblem::values_at(const std::vector<double>& u) const {
  std::vector<double> x(u.size());
  for (std::size_t j = 0; j < u.size(); ++j) {
    const OptimizeVariable& v = settings_.vary[j];
    // The start as written, not through [0, 1] and back (10000 lb is not 4535.923700000001 kg).
    if (j < start_u_.size() && u[j] == start_u_[j]) {
      x[j] = v.start;
      continue;
    }
    x[j] = u[j] <= 0.0 ? v.min : u[j] >= 1.0 ? v.max : v.min + u[j] * (v.max - v.min);
  }
  return x;
}

double ScaledProblem::seconds_per_flight() const {
  return flights_ > 0 ? std::chrono::duration<double>(flight_time_).count() / flights_ : 0.0;
}

std::vector<double> ScaledProblem::start() {
  std::vector<double> u(variables());
  for (std::size_t j = 0; j < u.size(); ++j) {
    const OptimizeVariable& v = settings_.vary[j];
    u[j] = (v.start - v.min) / (v.max - v.min);
  }
  start_u_ = u;
  // The objective's scale: its size at the start, so that the solver's relative tolerance means
  // what `tolerance` says; the kind's scale when the start does not fly. The start is then scored
  // with it.
  ScaledPoint first = measured(u);
  // A start near 0 (a goal objective) would blow the scale up: at least 1e-3 of the kind's.
  const double kind = objective_kind_scale(settings_.objective, mission_);
  objective_scale_ = first.measure.flew() && std::isfinite(first.measure.objective)
                         ? std::max(std::fabs(first.measure.objective), 1e-3 * kind)
                         : kind;
  score(first);
  cached_ = std::move(first);
  cached_has_derivatives_ = false;
  return u;
}

ScaledPoint ScaledProblem::fly(const std::vector<double>& u) {
  ScaledPoint f = measured(u);
  score(f);
  return f;
}

ScaledPoint ScaledProblem::flown(const std::vector<double>& u, Clock::duration& took) const {
  ScaledPoint f;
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
  took = Clock::now() - started;
  return f;
}

ScaledPoint ScaledProblem::measured(const std::vector<double>& u) {
  if (flights_ >= settings_.max_evaluations) throw BudgetSpent{};
  ++flights_;
  Clock::duration took{};
  ScaledPoint f = flown(u, took);
  flight_time_ += took;
  return f;
}

std::vector<ScaledPoint> ScaledProblem::fly_all(const std::vector<std::vector<double>>& us) {
  const std::size_t allowed =
      std::min(us.size(), static_cast<std::size_t>(std::max(0, settings_.max_evaluations - flights_)));
  std::vector<ScaledPoint> out(allowed);
  std::vector<Clock::duration> took(allowed);
  std::vector<std::exception_ptr> failed(allowed);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < allowed;) {
      try {
        out[k] = flown(us[k], took[k]);
      } catch (...) {
        failed[k] = std::current_exception();
      }
    }
  };
  const unsigned helpers = static_cast<unsigned>(std::min<std::size_t>(jobs_, allowed)) - (allowed > 0 ? 1 : 0);
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < helpers; ++t) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
  // In order, as one thread would have met them: the same exception, the same scores.
  for (std::size_t k = 0; k < allowed; ++k) {
    if (failed[k]) std::rethrow_exception(failed[k]);
    ++flights_;
    flight_time_ += took[k];
    score(out[k]);
  }
  if (allowed < us.size()) throw BudgetSpent{};
  return out;
}

void ScaledProblem::score(ScaledPoint& f) {
  if (!f.measure.flew()) {
    f.objective = failed_objective_;
    f.equal.assign(equalities_.size(), failed_constraint_);
    f.inequal.assign(inequalities_.size(), failed_constraint_);
    f.worst_violation = std::numeric_limits<double>::infinity();
    return;
  }
  const double sign = settings_.objective.maximize ? -1.0 : 1.0;
  f.objective = sign * f.measure.objective / objective_scale_;
  if (!std::isfinite(f.objective)) {
    f.objective = failed_objective_;  // as a point that does not fly, so that a line search steps back
  } else {
    failed_objective_ = std::max(failed_objective_, f.objective + 1.0);
  }
  const std::vector<double>& values = f.measure.constraint_values;
  // A value that is not finite (NaN: a goal the flight does not define) is scored as a failed
  // flight's, violated and larger than any flown, and does not raise that score itself: the solver
  // never sees a NaN or an infinity.
  auto push = [this](std::vector<double>& to, double scaled, bool equality) {
    if (!std::isfinite(scaled)) {
      to.push_back(!equality && scaled < 0.0 ? -failed_constraint_ : failed_constraint_);  // -inf: met
      return;
    }
    to.push_back(scaled);
    failed_constraint_ = std::max(failed_constraint_, 10.0 * ((equality ? std::fabs(scaled) : scaled) + 1.0));
  };
  for (const Constraint& s : equalities_) {
    const OptimizeConstraint& c = settings_.constraints[s.index];
    push(f.equal, goal_residual(c.goal, values[s.index], c.value) / scales_[s.index], true);
  }
  for (const Constraint& s : inequalities_) {
    const OptimizeConstraint& c = settings_.constraints[s.index];
    const double value = bounded_value(c, values[s.index]);
    const double excess = s.side == Constraint::Side::above_min                 ? *c.min - value
                          : c.form == OptimizeConstraint::Form::limit ? value - c.value
                                                                      : value - *c.max;
    push(f.inequal, excess / scales_[s.index], false);
  }
  for (std::size_t i = 0; i < settings_.constraints.size(); ++i) {
    const OptimizeConstraint& c = settings_.constraints[i];
    f.worst_violation = std::max(f.worst_violation, constraint_violation(c, values[i]) / c.tolerance);
  }
  if (f.feasible()) {
    if (!best_feasible_ || f.objective < best_feasible_->objective) best_feasible_ = f;
  } else if (!least_infeasible_ || f.worst_violation < least_infeasible_->worst_violation) {
    least_infeasible_ = f;
  }
}


// The derivatives of every scaled function at `at` (which flew), by differences in each variable.
// The points depend only on `at`, so they are all planned first and flown together (fly_all).
void ScaledProblem::finite_differences(const ScaledPoint& at) {
  const std::size_t n = at.u.size(), ne = equalities_.size(), ni = inequalities_.size();
  objective_gradient_.assign(n, 0.0);
  equal_jacobian_.assign(ne * n, 0.0);
  inequal_jacobian_.assign(ni * n, 0.0);
  const double h = step_;
  // Per variable: the two shifts, central (+h, -h) inside the range, else one-sided of second
  // order into it (d, 2d) at (or near) a bound.
  std::vector<bool> central(n);
  std::vector<std::vector<double>> points;
  for (std::size_t j = 0; j < n; ++j) {
    central[j] = at.u[j] - h >= 0.0 && at.u[j] + h <= 1.0;
    const double d = at.u[j] - h < 0.0 ? h : -h;
    const double shifts[2] = {central[j] ? h : d, central[j] ? -h : 2.0 * d};
    for (double by : shifts) {
      points.push_back(at.u);
      points.back()[j] += by;
    }
  }
  const std::vector<ScaledPoint> flown_points = fly_all(points);
  auto set_column = [&](std::size_t j, const ScaledPoint& a, const ScaledPoint& b, const ScaledPoint& c, double wa, double wb, double wc,
                        double step) {
    objective_gradient_[j] = (wa * a.objective + wb * b.objective + wc * c.objective) / step;
    for (std::size_t i = 0; i < ne; ++i) equal_jacobian_[i * n + j] = (wa * a.equal[i] + wb * b.equal[i] + wc * c.equal[i]) / step;
    for (std::size_t i = 0; i < ni; ++i)
      inequal_jacobian_[i * n + j] = (wa * a.inequal[i] + wb * b.inequal[i] + wc * c.inequal[i]) / step;
  };
  for (std::size_t j = 0; j < n; ++j) {
    const ScaledPoint& first = flown_points[2 * j];
    const ScaledPoint& second = flown_points[2 * j + 1];
    if (central[j]) {
      if (first.measure.flew() && second.measure.flew()) {
        set_column(j, first, second, at, 0.5, -0.5, 0.0, h);
      } else if (first.measure.flew()) {
        set_column(j, first, at, at, 1.0, -1.0, 0.0, h);
      } else if (second.measure.flew()) {
        set_column(j, at, second, at, 1.0, -1.0, 0.0, h);
      }
      continue;
    }
    const double d = at.u[j] - h < 0.0 ? h : -h;
    if (first.measure.flew() && second.measure.flew()) {
      set_column(j, first, second, at, 2.0, -0.5, -1.5, d);
    } else if (first.measure.flew()) {
      set_column(j, first, at, at, 1.0, -1.0, 0.0, d);
    }
  }
}

const ScaledPoint& ScaledProblem::at(const std::vector<double>& u, bool with_derivatives) {
  const bool same = !cached_.u.empty() && cached_.u == u;
  if (same && (cached_has_derivatives_ || !with_derivatives)) return cached_;
  if (!same) {
    cached_ = fly(u);
    cached_has_derivatives_ = false;
  }
  if (!with_derivatives) return cached_;
  ++iterations_;
  if (cached_.measure.flew()) {
    finite_differences(cached_);
    have_good_derivatives_ = true;
    iterate_ = cached_;
  } else if (!have_good_derivatives_) {
    const std::size_t n = u.size();
    objective_gradient_.assign(n, 0.0);
    equal_jacobian_.assign(equalities_.size() * n, 0.0);
    inequal_jacobian_.assign(inequalities_.size() * n, 0.0);
  }  // else the last good derivatives stand, and the solver's line search steps back
  cached_has_derivatives_ = true;
  progress();
  return cached_;
}

void ScaledProblem::progress() const {
  if (!observers_.on_optimization_progress) return;
  OptimizationProgress p;
  p.iteration = iterations_;
  p.evaluations = flights_;
  p.objective_value = cached_.measure.flew() ? cached_.measure.objective : std::nan("");
  p.max_violation = cached_.worst_violation;
  observers_.on_optimization_progress(p);
}

}  // namespace ascent
