// The Dormand-Prince 5(4) embedded Runge-Kutta pair with error control, FSAL, the 4th-order dense
// output, and event location, for any system f(t, x) -> dx/dt like rk4_step takes.
//
// Method (Dormand & Prince 1980; Hairer, Norsett & Wanner, "Solving ODEs I", II.4-II.6 and their
// DOPRI5 code): 7 stages, the 5th-order solution propagated (local extrapolation), the 4th-order
// embedded one only for the error estimate, the last stage evaluated at the new point and reused
// as the next step's first (FSAL: 6 RHS evaluations per accepted step).
//
// Error control: err = sqrt(mean_i (e_i / (atol + rtol max(|x0_i|, |x1_i|)))^2) over the state's
// components (StateComponents<X>); a step is accepted when err <= 1. Step-size controller: the PI
// controller of Hairer's DOPRI5, h_new = h / clamp(err^(0.2 - 0.75 beta) err_prev^(-beta) / safety,
// 1/max_factor, 1/min_factor), beta = 0.04, safety 0.9, growth at most x10, shrink at most x5, no
// growth right after a rejection. A trial whose state is not finite is a rejection (x min_factor).
// The starting step is Hairer's estimate (one extra RHS evaluation) unless one is given.
//
// integrate() goes from t0 to t_end and never steps across t_end: the last step is shortened
// (stretched by up to 1 %) to end exactly on it, and f is never evaluated outside [t0, t_end].
// The caller integrates from one known discontinuity time to the next (stage boundaries, tilt
// window edges, burnout).
//
// Events (state-dependent discontinuities). After every trial step the event functions are
// evaluated at its end; a sign change (in the event's direction) means the step straddles a
// crossing, so its stages saw both sides of a discontinuous right-hand side and it cannot be
// used. The step is then landed on the crossing (integrate/event_landing.h): redone from the same
// start to event_margin (1 %) short of the estimate until all seven stages are on the starting
// side and its error is accepted (else it is rejected as usual), and ended at the crossing
// located to event_time_tolerance on that clean step's dense output, extrapolated over the margin
// (theta up to ~1.04, where the 4th-order interpolant is as accurate as inside): the accepted
// step is [t0, t_event] with x(t_event) from that interpolant, just on the far side. The next
// step restarts there with a fresh f evaluation (no FSAL), so its stages all lie on the far side.
// So no accepted step straddles a crossing, no right-hand-side value from the far side enters a
// step on the near side and vice versa, and the method keeps its order across discontinuities
// (the dense-output value costs one local error of the size the error estimate controls, once per
// event). Ending the step exactly at the root by re-stepping to t_event itself would not: DOPRI5's
// 6th stage (c = 1, weight 11/84) and the restart point x(t_event) both sit on the boundary, each
// on a side decided by the sign of its own local error, and whichever lands on the wrong side
// costs O(h * jump). (Measured on the jump oscillator of tests/unit/dopri5, fixed steps, even with
// the exact crossing times supplied: errors 1.4e-2 .. 8.3e-4 for N = 100 .. 1600, first order;
// this scheme: 4.0e-7 .. 6e-12, fifth order.) Only sign changes at step ends (and, while landing,
// at stage states) are seen: a function that crosses and re-crosses zero inside
// one step is missed; events that need that must keep max_step small against their time scale.
//
// X needs a default constructor, copies, x + y and double * x (operator/ is not used), and a
// specialisation of StateComponents<X> (integrate/state_components.h).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

#include "integrate/event_landing.h"
#include "integrate/state_components.h"

namespace ascent {

// ---- the component view the error norm needs --------------------------------------------------

// Hairer's mixed-tolerance RMS norm: sqrt(mean_i (e_i / (atol + rtol max(|a_i|, |b_i|)))^2).
// NaN if any component of e is not finite.
template <class X>
double scaled_rms_norm(const X& e, const X& a, const X& b, double absolute_tolerance, double relative_tolerance) {
  using C = StateComponents<X>;
  double sum = 0.0;
  for (std::size_t i = 0; i < C::size; ++i) {
    const double scale =
        absolute_tolerance + relative_tolerance * std::max(std::fabs(C::get(a, i)), std::fabs(C::get(b, i)));
    const double r = C::get(e, i) / scale;
    sum += r * r;
  }
  return std::sqrt(sum / static_cast<double>(C::size));
}

template <class X>
bool all_finite(const X& x) {
  using C = StateComponents<X>;
  for (std::size_t i = 0; i < C::size; ++i)
    if (!std::isfinite(C::get(x, i))) return false;
  return true;
}

// ---- settings, statistics, results ----------------------------------------------------------

struct Dopri5Settings {
  double relative_tolerance = 1e-10;
  double absolute_tolerance = 1e-10;  // in the state's own units, every component alike
  double initial_step = 0.0;          // 0: Hairer's starting-step estimate (one RHS evaluation)
  double max_step = std::numeric_limits<double>::infinity();
  double safety = 0.9;
  double min_factor = 0.2;   // a step is at least this fraction of the previous one
  double max_factor = 10.0;  // and at most this multiple
  double pi_beta = 0.04;     // 0: the elementary controller err^(-1/5)
  std::size_t max_steps = 10000000;  // trial steps per integrate() call, landing attempts included
  // false: every step is initial_step (required > 0), no error control: for order studies and for
  // an RK4-like fixed mesh that still ends steps at events.
  bool adaptive = true;
  double event_time_tolerance = 1e-12;  // relative to max(|t|, step)
  double event_margin = 1e-2;           // the clean candidate ends this fraction of the step short
};

struct Dopri5Stats {
  std::size_t rhs_evaluations = 0;    // every call of f
  std::size_t accepted_steps = 0;     // landed event steps included
  std::size_t rejected_steps = 0;     // error too large, or a non-finite trial
  std::size_t trials = 0;             // every attempted step, landing attempts included (max_steps counts these)
  std::size_t straddling_trials = 0;  // trial steps discarded because an event crossed inside them
  std::size_t landing_attempts = 0;   // redone steps while landing on events
  std::size_t event_evaluations = 0;  // every call of an event function
  std::size_t events_located = 0;
};

enum class Dopri5Status {
  reached_end,          // x is x(t_end)
  stopped_at_event,     // an EventAction::stop event: t, x at its crossing
  step_size_underflow,  // the step fell below 16 eps |t|: t, x the last accepted point
  non_finite_state,     // f or the state stopped being finite and no smaller step cured it
  too_many_steps,       // max_steps trials: t, x the last accepted point
};

// The 4th-order continuous extension of one step (Hairer's CONTD5 form), usable slightly beyond
// its step (the event landing extrapolates over the margin).
template <class X>
class Dopri5DenseOutput {
 public:
  Dopri5DenseOutput() = default;
  Dopri5DenseOutput(double t0, double h, const X& r1, const X& r2, const X& r3, const X& r4, const X& r5)
      : t0_(t0), h_(h), r1_(r1), r2_(r2), r3_(r3), r4_(r4), r5_(r5) {}

  X operator()(double t) const {
    const double theta = (t - t0_) / h_;
    const double theta1 = 1.0 - theta;
    return r1_ + theta * (r2_ + theta1 * (r3_ + theta * (r4_ + theta1 * r5_)));
  }
  double polynomial_start() const { return t0_; }
  double polynomial_step() const { return h_; }

 private:
  double t0_ = 0.0, h_ = 1.0;
  X r1_{}, r2_{}, r3_{}, r4_{}, r5_{};
};

// What the observer sees after every accepted step.
template <class X>
struct Dopri5Step {
  double t_begin = 0.0;
  double t_end = 0.0;
  const X& x_begin;
  const X& x_end;
  const Dopri5DenseOutput<X>& dense;  // x(t) for t_begin <= t <= t_end
  const std::vector<EventHit>& hits;  // events this step ended on (usually none)
};

template <class X>
struct Dopri5Result {
  Dopri5Status status = Dopri5Status::reached_end;
  double t = 0.0;
  X x{};
  double next_step = 0.0;        // the controller's proposal: a good initial_step for a follow-on call
  std::vector<EventHit> events;  // every event met during this call, in order
};

// An observer that sees nothing.
struct NoDopri5Observer {
  template <class... A>
  void operator()(A&&...) const {}
};

// Turns a callback cb(t, x) into an observer that reports the points origin + k * spacing
// (k integer) inside each accepted step, t_begin < t <= t_end, from the dense output (the end
// point itself exactly). Points within 1e-9 spacing beyond a step's end count as its end.
template <class Callback>
class Dopri5GridObserver {
 public:
  Dopri5GridObserver(double origin, double spacing, Callback callback)
      : origin_(origin), spacing_(spacing), callback_(std::move(callback)) {
    if (!(spacing > 0.0)) throw std::invalid_argument("Dopri5GridObserver: spacing must be > 0");
  }
  template <class X>
  void operator()(const Dopri5Step<X>& step) {
    const double slack = 1e-9 * spacing_;
    double k = std::floor((step.t_begin - origin_) / spacing_);
    for (;; k += 1.0) {
      const double t = origin_ + k * spacing_;
      if (t <= step.t_begin + slack) continue;
      if (t > step.t_end + slack) break;
      if (t >= step.t_end - slack)
        callback_(t, step.x_end);
      else
        callback_(t, step.dense(t));
    }
  }
  Callback& callback() { return callback_; }

 private:
  double origin_, spacing_;
  Callback callback_;
};

template <class Callback>
Dopri5GridObserver<Callback> on_grid(double origin, double spacing, Callback callback) {
  return Dopri5GridObserver<Callback>(origin, spacing, std::move(callback));
}

// ---- the stepper -------------------------------------------------------------------------------

class Dopri5 {
 public:
  explicit Dopri5(double tolerance) {
    settings_.relative_tolerance = tolerance;
    settings_.absolute_tolerance = tolerance;
  }
  explicit Dopri5(const Dopri5Settings& settings) : settings_(settings) {}

  const Dopri5Settings& settings() const { return settings_; }
  Dopri5Settings& settings() { return settings_; }
  const Dopri5Stats& stats() const { return stats_; }  // summed over every integrate() call
  void reset_stats() { stats_ = {}; }

  // Integrates x' = f(t, x) from (t0, x0) to t_end >= t0. The observer is called after every
  // accepted step, as observe(const Dopri5Step<X>&) if it takes that, else as observe(t_end, x_end);
  // it is not called for the starting point (the caller has it).
  template <class X, class System, class Observer>
  Dopri5Result<X> integrate(const System& f, double t0, const X& x0, double t_end, Observer&& observe,
                            const std::vector<Event<X>>& events);

  template <class X, class System, class Observer>
  Dopri5Result<X> integrate(const System& f, double t0, const X& x0, double t_end, Observer&& observe) {
    return integrate(f, t0, x0, t_end, std::forward<Observer>(observe), std::vector<Event<X>>{});
  }

  template <class X, class System>
  Dopri5Result<X> integrate(const System& f, double t0, const X& x0, double t_end) {
    return integrate(f, t0, x0, t_end, NoDopri5Observer{}, std::vector<Event<X>>{});
  }

 private:
  template <class X>
  struct Trial {
    double t0 = 0.0, t1 = 0.0, h = 0.0;
    std::array<X, 7> k{};      // derivatives at the stages
    std::array<X, 7> y{};      // stage states: y[0] = x0, y[6] = x1 (FSAL)
    std::array<double, 7> ts{};  // stage times
    double err = 0.0;
    bool finite = false;
    Dopri5DenseOutput<X> dense;
    const X& x1() const { return y[6]; }
  };

  template <class X, class System>
  X rhs(const System& f, double t, const X& x) {
    ++stats_.rhs_evaluations;
    return f(t, x);
  }

  double min_step(double t, double t_end) const {
    return 16.0 * std::numeric_limits<double>::epsilon() * std::max({std::fabs(t), std::fabs(t_end), 1e-300});
  }

  // One Dormand-Prince step from (t0, x0) with k1 = f(t0, x0) to t1 (h = t1 - t0).
  template <class X, class System>
  Trial<X> attempt(const System& f, double t0, const X& x0, const X& k1, double t1);

  double accepted_step_factor(double err, double err_prev) const {
    const double expo = 0.2 - 0.75 * settings_.pi_beta;
    double q = std::pow(err, expo) / std::pow(err_prev, settings_.pi_beta) / settings_.safety;
    q = std::clamp(q, 1.0 / settings_.max_factor, 1.0 / settings_.min_factor);
    return 1.0 / q;
  }
  double rejected_step_factor(double err) const {
    if (!std::isfinite(err)) return settings_.min_factor;
    const double expo = 0.2 - 0.75 * settings_.pi_beta;
    return 1.0 / std::min(1.0 / settings_.min_factor, std::pow(err, expo) / settings_.safety);
  }

  template <class X, class System>
  double starting_step(const System& f, double t0, const X& x0, const X& k1, double t_end);

  Dopri5Settings settings_;
  Dopri5Stats stats_;
};

// ---- implementation ---------------------------------------------------------------------------

namespace dopri5_tableau {
// Dormand & Prince (1980), as in Hairer's DOPRI5.
inline constexpr double c2 = 1.0 / 5.0, c3 = 3.0 / 10.0, c4 = 4.0 / 5.0, c5 = 8.0 / 9.0;
inline constexpr double a21 = 1.0 / 5.0;
inline constexpr double a31 = 3.0 / 40.0, a32 = 9.0 / 40.0;
inline constexpr double a41 = 44.0 / 45.0, a42 = -56.0 / 15.0, a43 = 32.0 / 9.0;
inline constexpr double a51 = 19372.0 / 6561.0, a52 = -25360.0 / 2187.0, a53 = 64448.0 / 6561.0,
                        a54 = -212.0 / 729.0;
inline constexpr double a61 = 9017.0 / 3168.0, a62 = -355.0 / 33.0, a63 = 46732.0 / 5247.0, a64 = 49.0 / 176.0,
                        a65 = -5103.0 / 18656.0;
inline constexpr double b1 = 35.0 / 384.0, b3 = 500.0 / 1113.0, b4 = 125.0 / 192.0, b5 = -2187.0 / 6784.0,
                        b6 = 11.0 / 84.0;
// e = b - b_hat (the 4th-order weights), so h * sum e_i k_i estimates the 4th-order error.
inline constexpr double e1 = 71.0 / 57600.0, e3 = -71.0 / 16695.0, e4 = 71.0 / 1920.0, e5 = -17253.0 / 339200.0,
                        e6 = 22.0 / 525.0, e7 = -1.0 / 40.0;
// The dense output's fifth coefficient.
inline constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                        d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                        d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
inline constexpr std::array<double, 7> c = {0.0, c2, c3, c4, c5, 1.0, 1.0};
}  // namespace dopri5_tableau

template <class X, class System>
Dopri5::Trial<X> Dopri5::attempt(const System& f, double t0, const X& x0, const X& k1, double t1) {
  using namespace dopri5_tableau;
  Trial<X> s;
  const double h = t1 - t0;
  s.t0 = t0;
  s.t1 = t1;
  s.h = h;
  s.ts = {t0, t0 + c2 * h, t0 + c3 * h, t0 + c4 * h, t0 + c5 * h, t1, t1};
  auto& k = s.k;
  auto& y = s.y;
  y[0] = x0;
  k[0] = k1;
  y[1] = x0 + (h * a21) * k[0];
  k[1] = rhs(f, s.ts[1], y[1]);
  y[2] = x0 + h * (a31 * k[0] + a32 * k[1]);
  k[2] = rhs(f, s.ts[2], y[2]);
  y[3] = x0 + h * (a41 * k[0] + a42 * k[1] + a43 * k[2]);
  k[3] = rhs(f, s.ts[3], y[3]);
  y[4] = x0 + h * (a51 * k[0] + a52 * k[1] + a53 * k[2] + a54 * k[3]);
  k[4] = rhs(f, s.ts[4], y[4]);
  y[5] = x0 + h * (a61 * k[0] + a62 * k[1] + a63 * k[2] + a64 * k[3] + a65 * k[4]);
  k[5] = rhs(f, s.ts[5], y[5]);
  y[6] = x0 + h * (b1 * k[0] + b3 * k[2] + b4 * k[3] + b5 * k[4] + b6 * k[5]);
  k[6] = rhs(f, s.ts[6], y[6]);
  const X e = h * (e1 * k[0] + e3 * k[2] + e4 * k[3] + e5 * k[4] + e6 * k[5] + e7 * k[6]);
  s.err = scaled_rms_norm(e, x0, y[6], settings_.absolute_tolerance, settings_.relative_tolerance);
  // err is NaN when e is not finite; check the new state and its derivative as well.
  s.finite = std::isfinite(s.err) && all_finite(y[6]) && all_finite(k[6]);
  const X r2 = y[6] + (-1.0) * x0;
  const X r3 = h * k[0] + (-1.0) * r2;
  const X r4 = r2 + (-h) * k[6] + (-1.0) * r3;
  const X r5 = h * (d1 * k[0] + d3 * k[2] + d4 * k[3] + d5 * k[4] + d6 * k[5] + d7 * k[6]);
  s.dense = Dopri5DenseOutput<X>(t0, h, x0, r2, r3, r4, r5);
  return s;
}

template <class X, class System>
double Dopri5::starting_step(const System& f, double t0, const X& x0, const X& k1, double t_end) {
  // Hairer, Norsett & Wanner, II.4: h0 = 0.01 |x0| / |f0|, one explicit Euler step, then
  // h1 = (0.01 / max(|f0|, |f1 - f0| / h0))^(1/5); h = min(100 h0, h1).
  const double span = t_end - t0;
  const double atol = settings_.absolute_tolerance, rtol = settings_.relative_tolerance;
  const double dx = scaled_rms_norm(x0, x0, x0, atol, rtol);
  const double df = scaled_rms_norm(k1, x0, x0, atol, rtol);
  double h0 = (dx < 1e-5 || df < 1e-5) ? 1e-6 : 0.01 * dx / df;
  h0 = std::min({h0, span, settings_.max_step});
  const X x1 = x0 + h0 * k1;
  const X k2 = rhs(f, t0 + h0, x1);
  const double d2 = scaled_rms_norm(k2 + (-1.0) * k1, x0, x0, atol, rtol) / h0;
  const double d = std::max(d2, df);
  const double h1 = d <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / d, 0.2);
  double h = std::min({100.0 * h0, h1, span, settings_.max_step});
  if (!(h > 0.0) || !std::isfinite(h)) h = std::min(span, settings_.max_step) * 1e-6;
  return h;
}

template <class X, class System, class Observer>
Dopri5Result<X> Dopri5::integrate(const System& f, double t0, const X& x0, double t_end, Observer&& observe,
                                  const std::vector<Event<X>>& events) {
  if (!(t_end >= t0)) throw std::invalid_argument("Dopri5::integrate: t_end must not be before t0");
  const bool adaptive = settings_.adaptive;
  if (!adaptive && !(settings_.initial_step > 0.0))
    throw std::invalid_argument("Dopri5: a fixed-step run (adaptive = false) needs initial_step > 0");

  Dopri5Result<X> result;
  result.t = t0;
  result.x = x0;
  if (t_end == t0) return result;

  double t = t0;
  X x = x0;
  X k1 = rhs(f, t, x);
  const CountedEvents<X> event_fns{events, stats_.event_evaluations};
  std::vector<double> g, g1;  // g: the event values at (t, x), g1 at a trial's end
  LandingScratch scratch;
  event_fns.values(t, x, g);

  double h = settings_.initial_step > 0.0 ? settings_.initial_step : starting_step(f, t, x, k1, t_end);
  double err_prev = 1e-4;
  bool after_rejection = false;
  bool last_failure_non_finite = false;
  std::size_t trials = 0;
  std::vector<EventHit> hits;  // the events the step being committed ends on

  // Records an accepted step ending at (t_new, x_new), tells the observer, and sets the next step
  // size from (h_used, err_used), the step the error estimate belongs to.
  auto commit = [&](const Dopri5DenseOutput<X>& dense, double t_new, const X& x_new, const X* fsal,
                    const std::vector<double>& g_new, double h_used, double err_used) {
    const Dopri5Step<X> step{t, t_new, x, x_new, dense, hits};
    if constexpr (std::is_invocable_v<Observer&, const Dopri5Step<X>&>)
      observe(step);
    else
      observe(t_new, x_new);
    ++stats_.accepted_steps;
    t = t_new;
    x = x_new;
    k1 = fsal ? *fsal : rhs(f, t, x);  // after an event: a fresh derivative on the far side
    take_sides(g, g_new);
    for (const EventHit& hit : hits) result.events.push_back(hit);
    if (adaptive && err_used >= 0.0) {  // err_used < 0: keep the step size (the event sliver)
      double h_new = h_used * accepted_step_factor(err_used, err_prev);
      if (after_rejection) h_new = std::min(h_new, h_used);
      err_prev = std::max(err_used, 1e-4);
      h = h_new;
    } else if (!adaptive) {
      h = settings_.initial_step;
    }
    after_rejection = false;
    last_failure_non_finite = false;
  };
  auto reject = [&](double h_next, bool non_finite) {
    ++stats_.rejected_steps;
    after_rejection = true;
    last_failure_non_finite = non_finite;
    h = h_next;
  };
  auto finish = [&](Dopri5Status status) {
    result.status = status;
    result.t = t;
    result.x = x;
    result.next_step = h;
    return result;
  };

  while (true) {
    if (trials >= settings_.max_steps) return finish(Dopri5Status::too_many_steps);
    const double remaining = t_end - t;
    const double h_want = std::min(h, settings_.max_step);
    const bool to_end = adaptive ? 1.01 * h_want >= remaining : h_want * (1.0 + 1e-9) >= remaining;
    const double t1 = to_end ? t_end : t + h_want;
    if (!(t1 - t >= min_step(t, t_end)))
      return finish(last_failure_non_finite ? Dopri5Status::non_finite_state : Dopri5Status::step_size_underflow);

    Trial<X> trial = attempt(f, t, x, k1, t1);
    ++trials;
    ++stats_.trials;
    hits.clear();

    if (!trial.finite) {
      if (!adaptive) return finish(Dopri5Status::non_finite_state);
      reject(trial.h * settings_.min_factor, true);
      continue;
    }

    bool straddles = false;
    if (!events.empty()) {
      event_fns.values(t1, trial.x1(), g1);
      straddles = any_crossing(events, g, g1);
    }

    if (!straddles) {
      if (adaptive && !(trial.err <= 1.0)) {
        reject(trial.h * rejected_step_factor(trial.err), false);
        continue;
      }
      commit(trial.dense, t1, trial.x1(), &trial.k[6], events.empty() ? g : g1, trial.h, trial.err);
      if (t == t_end) return finish(Dopri5Status::reached_end);
      continue;
    }

    // ---- the trial straddles a crossing: land on it (integrate/event_landing.h) ----
    ++stats_.straddling_trials;
    Trial<X> cand;  // the last redone step
    const auto redo = [&](double t_c) -> std::optional<RedoneStep<X, Dopri5DenseOutput<X>>> {
      cand = attempt(f, t, x, k1, t_c);
      ++trials;
      ++stats_.trials;
      ++stats_.landing_attempts;
      if (!cand.finite || (adaptive && !(cand.err <= 1.0))) return std::nullopt;
      // Stages 2..6 (y[6] is the end, which the landing checks itself).
      return RedoneStep<X, Dopri5DenseOutput<X>>{cand.t1, cand.x1(), cand.dense, cand.ts.data() + 1,
                                                 cand.y.data() + 1, 5};
    };
    const LandingRules rules{settings_.event_time_tolerance, settings_.event_margin, min_step(t, t_end), false};
    const auto landing = land_on_crossing(event_fns, g, t, t1, g1, trial.dense, rules, redo, scratch);
    switch (landing.end) {
      case LandingEnd::on_estimate:  // a sliver: the step size carries on
      case LandingEnd::on_crossing: {
        append_hits(events, g, landing.t, *landing.values, hits);
        stats_.events_located += hits.size();
        const bool sliver = landing.end == LandingEnd::on_estimate;
        commit(landing.interpolant, landing.t, landing.x, nullptr, *landing.values, sliver ? h : cand.h,
               sliver ? -1.0 : cand.err);
        break;
      }
      case LandingEnd::before_crossing:  // the estimate was early: the clean candidate is an ordinary step
        commit(cand.dense, cand.t1, cand.x1(), &cand.k[6], *landing.values, cand.h, cand.err);
        break;
      case LandingEnd::unusable:
        if (!cand.finite && !adaptive) return finish(Dopri5Status::non_finite_state);
        reject(cand.h * (cand.finite ? rejected_step_factor(cand.err) : settings_.min_factor), !cand.finite);
        break;
      case LandingEnd::out_of_candidates:  // no clean landing: retry shorter
        reject(0.5 * (landing.t - t), false);
        break;
    }

    for (const EventHit& hit : hits)
      if (hit.stop && hit.time == t) return finish(Dopri5Status::stopped_at_event);
    if (t == t_end) return finish(Dopri5Status::reached_end);
  }
}

}  // namespace ascent
