// The report's RK4 step (integrate/rk4.h), one mesh step at a time, ending steps exactly on the
// crossings of event functions (integrate/event_landing.h): what `split_at_events` gives a fixed
// mesh. The caller ends steps on the discontinuities it knows in advance (stage boundaries, tilt
// window edges) by choosing the step targets; this stepper handles the state-dependent ones
// (atmosphere layer edges, Mach branch points) and the stopping events (impact, pitch-over).
//
// Why: RK4 is fourth order only where the right-hand side is smooth over the whole step. A step
// whose stages sample both sides of a jump in f commits an O(h * jump) error, and one across a
// kink O(h^2 * kink): the mesh is then first or second order, whatever its step. Ending the step
// exactly at the root of g(t, x(t)) by root-finding on the step's own result is not enough
// either: the last stage (k4, weight 1/6) and the next step's first one both sit on the boundary,
// each on a side decided by the sign of its own local error, and whichever lands on the wrong
// side costs O(h * jump) again. So, as integrate/dopri5.h does for the adaptive method, a trial
// step whose end is across an event is landed on the crossing (integrate/event_landing.h): redone
// from t to 1 % short of the estimate until its stage states x + k1/2, x + k2/2, x + k3 and its
// end are all on the starting side, and ended at the crossing located on that clean step's cubic
// Hermite interpolant (x, f at both ends: one extra RHS evaluation per step), extrapolated over
// the margin (theta up to ~1.04, where the cubic is as accurate as inside). The next step restarts
// there with a fresh f (on the far side) and goes on to the same mesh target. A fixed mesh cannot
// reject a step: when no candidate comes clean the crossing is taken on the last estimate's
// interpolant.
// The interpolant's error is O(h^4) (h^4/384 max|x''''| for exact nodes), paid once per event, so
// the mesh keeps fourth order across discontinuities. A function that crosses and re-crosses zero
// within one step is missed, as in Dopri5.
//
// Without any crossing a step is exactly rk4_step's arithmetic, so a split mesh on a problem with
// no events and no extra step ends is bit for bit the plain mesh wherever the step it takes,
// t_target - t, is the mesh's h exactly (as for the report's whole-second steps).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "integrate/event_landing.h"

namespace ascent {

// The cubic Hermite interpolant through (t0, x0, x0') and (t1, x1, x1'), usable slightly beyond
// either end.
template <class X>
class HermiteCubic {
 public:
  HermiteCubic() = default;
  HermiteCubic(double t0, const X& x0, const X& f0, double t1, const X& x1, const X& f1)
      : t0_(t0), h_(t1 - t0), x0_(x0), f0_(f0), x1_(x1), f1_(f1) {}
  X operator()(double t) const {
    const double s = (t - t0_) / h_;
    const double s2 = s * s, s3 = s2 * s;
    return (2.0 * s3 - 3.0 * s2 + 1.0) * x0_ + (h_ * (s3 - 2.0 * s2 + s)) * f0_ + (3.0 * s2 - 2.0 * s3) * x1_ +
           (h_ * (s3 - s2)) * f1_;
  }

 private:
  double t0_ = 0.0, h_ = 1.0;
  X x0_{}, f0_{}, x1_{}, f1_{};
};

struct Rk4EventStats {
  std::size_t rhs_evaluations = 0;    // every call of f
  std::size_t accepted_steps = 0;     // landed event steps and shortened remainders included
  std::size_t straddling_trials = 0;  // trial steps discarded because an event crossed inside them
  std::size_t landing_attempts = 0;   // redone steps while landing on events
  std::size_t event_evaluations = 0;  // every call of an event function
  std::size_t events_located = 0;
};

enum class Rk4EventStatus {
  reached_target,    // x is x(t_target)
  stopped_at_event,  // an EventAction::stop event: t, x at its crossing (on its far side)
  non_finite_state,  // a trial's state or derivative is not finite: t, x the last good point
  // More than max_pieces accepted pieces in one step without reaching t_target: t, x the last
  // piece. A real step ends a few pieces early at most (each event crossed, each estimate short of
  // one); thousands mean a state so far out (speeds of 1e34 m/s after a wild trial) that every
  // estimate of the crossing falls short, and the step would creep on for minutes.
  too_many_pieces,
};

template <class X>
struct Rk4EventResult {
  Rk4EventStatus status = Rk4EventStatus::reached_target;
  double t = 0.0;
  X x{};
  std::vector<EventHit> events;  // every event met during this call, in order
};

class Rk4EventStepper {
 public:
  Rk4EventStepper() = default;
  Rk4EventStepper(double event_time_tolerance, double event_margin)
      : event_time_tolerance_(event_time_tolerance), event_margin_(event_margin) {}

  const Rk4EventStats& stats() const { return stats_; }

  // The pieces one step may take before it gives up (Rk4EventStatus::too_many_pieces).
  static constexpr std::size_t max_pieces = 1000;

  // One mesh step from (t0, x0) to t_target > t0, ended early on every event crossing (and
  // carried on from there to t_target unless the event stops). The observer is called as
  // observe(t, x) after every accepted piece, the last one at t_target exactly. `is_finite(x)`
  // decides whether a state can be used.
  template <class X, class System, class Observer, class Finite>
  Rk4EventResult<X> step(const System& f, double t0, const X& x0, double t_target, Observer&& observe,
                         const std::vector<Event<X>>& events, const Finite& is_finite);

 private:
  template <class X>
  struct Trial {
    double t0 = 0.0, t1 = 0.0;
    X x1{};
    X stage_states[3]{};  // x + k1/2 and x + k2/2 (at t0 + h/2), x + k3 (at t1)
    double stage_times[3]{};
  };

  template <class X, class System>
  X rhs(const System& f, double t, const X& x) {
    ++stats_.rhs_evaluations;
    return f(t, x);
  }

  // rk4_step's arithmetic (Eq. 22, 23), keeping the stage states; f0 = f(t0, x0).
  template <class X, class System>
  Trial<X> attempt(const System& f, double t0, const X& x0, const X& f0, double t1) {
    Trial<X> s;
    const double h = t1 - t0;
    s.t0 = t0;
    s.t1 = t1;
    const X k1 = h * f0;
    s.stage_states[0] = x0 + k1 / 2.0;
    const X k2 = h * rhs(f, t0 + h / 2.0, s.stage_states[0]);
    s.stage_states[1] = x0 + k2 / 2.0;
    const X k3 = h * rhs(f, t0 + h / 2.0, s.stage_states[1]);
    s.stage_states[2] = x0 + k3;
    const X k4 = h * rhs(f, t0 + h, s.stage_states[2]);
    s.x1 = x0 + (k1 + 2.0 * (k2 + k3) + k4) / 6.0;
    s.stage_times[0] = s.stage_times[1] = t0 + h / 2.0;
    s.stage_times[2] = t0 + h;
    return s;
  }

  double event_time_tolerance_ = 1e-12;  // relative to max(|t|, step)
  double event_margin_ = 1e-2;           // the clean candidate ends this fraction of the gap short
  Rk4EventStats stats_;
};

template <class X, class System, class Observer, class Finite>
Rk4EventResult<X> Rk4EventStepper::step(const System& f, double t0, const X& x0, double t_target, Observer&& observe,
                                        const std::vector<Event<X>>& events, const Finite& is_finite) {
  Rk4EventResult<X> result;
  double t = t0;
  X x = x0;
  X f0 = rhs(f, t, x);
  const CountedEvents<X> event_fns{events, stats_.event_evaluations};
  std::vector<double> g, g1;  // g: the event values at (t, x), g1 at a trial's end
  LandingScratch scratch;
  event_fns.values(t, x, g);

  auto finish = [&](Rk4EventStatus status) {
    result.status = status;
    result.t = t;
    result.x = x;
    return result;
  };
  // Moves to an accepted point; f_new is f there if known (else evaluated fresh), g_new the
  // event values there.
  auto accept = [&](double t_new, const X& x_new, const X* f_new, const std::vector<double>& g_new) {
    ++stats_.accepted_steps;
    t = t_new;
    x = x_new;
    observe(t, x);
    if (t < t_target) f0 = f_new ? *f_new : rhs(f, t, x);
    take_sides(g, g_new);
  };

  for (std::size_t pieces = 0; t < t_target; ++pieces) {
    if (pieces == max_pieces) return finish(Rk4EventStatus::too_many_pieces);
    const Trial<X> trial = attempt(f, t, x, f0, t_target);
    if (!is_finite(trial.x1)) return finish(Rk4EventStatus::non_finite_state);
    bool straddles = false;
    if (!events.empty()) {
      event_fns.values(t_target, trial.x1, g1);
      straddles = any_crossing(events, g, g1);
    }
    if (!straddles) {
      accept(t_target, trial.x1, nullptr, events.empty() ? g : g1);
      break;
    }

    // ---- the trial straddles a crossing: land on it (integrate/event_landing.h) ----
    ++stats_.straddling_trials;
    const X f1 = rhs(f, t_target, trial.x1);
    if (!is_finite(f1)) return finish(Rk4EventStatus::non_finite_state);
    Trial<X> cand;  // the last redone step, f at its end and its interpolant
    X f_c{};
    HermiteCubic<X> p;
    const auto redo = [&](double t_c) -> std::optional<RedoneStep<X, HermiteCubic<X>>> {
      cand = attempt(f, t, x, f0, t_c);
      ++stats_.landing_attempts;
      if (!is_finite(cand.x1)) return std::nullopt;
      f_c = rhs(f, t_c, cand.x1);
      if (!is_finite(f_c)) return std::nullopt;
      p = HermiteCubic<X>(t, x, f0, t_c, cand.x1, f_c);
      return RedoneStep<X, HermiteCubic<X>>{t_c, cand.x1, p, cand.stage_times, cand.stage_states, 3};
    };
    const LandingRules rules{event_time_tolerance_, event_margin_, 0.0, true};
    const HermiteCubic<X> interpolant(t, x, f0, t_target, trial.x1, f1);
    const auto landing = land_on_crossing(event_fns, g, t, t_target, g1, interpolant, rules, redo, scratch);
    if (landing.end == LandingEnd::unusable) return finish(Rk4EventStatus::non_finite_state);
    if (landing.end == LandingEnd::before_crossing) {  // the estimate was early: an ordinary piece
      accept(landing.t, cand.x1, &f_c, *landing.values);
      continue;
    }
    const std::size_t located = result.events.size();
    const bool stop = append_hits(events, g, landing.t, *landing.values, result.events);
    stats_.events_located += result.events.size() - located;
    accept(landing.t, landing.x, nullptr, *landing.values);
    if (stop) return finish(Rk4EventStatus::stopped_at_event);
  }
  return finish(Rk4EventStatus::reached_target);
}

}  // namespace ascent
