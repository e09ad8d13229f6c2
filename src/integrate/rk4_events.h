// The report's RK4 step (integrate/rk4.h), one mesh step at a time, ending steps exactly on the
// crossings of event functions (integrate/event_location.h): what `split_at_events` gives a fixed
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
// side costs O(h * jump) again. So, as integrate/dopri5.h does for the adaptive method:
//  1. a trial step [t, t1] whose end is across an event (a sign change of g in its direction) is
//     discarded; the crossing is estimated on the cubic Hermite interpolant of the trial
//     (x, f at both ends: one extra RHS evaluation);
//  2. the step is redone from t to a small margin (1 % of the gap) SHORT of the estimate, and its
//     stage states x + k1/2, x + k2/2, x + k3 and its end are checked: if one is already across,
//     the estimate is refined from this candidate's own interpolant and 2. repeats;
//  3. the clean candidate's interpolant (built from near-side values only) is extrapolated over
//     the margin (theta up to ~1.04, where the cubic is as accurate as inside), the crossing is
//     located on it to the event time tolerance, and the step ENDS THERE, at the `after` end of
//     the bracket (provably past the root), with x from the interpolant;
//  4. the next step restarts from (t_event, x_event) with a fresh f (on the far side) and goes on
//     to the same mesh target.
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
#include <limits>
#include <vector>

#include "integrate/event_location.h"

namespace ascent {

// The cubic Hermite interpolant through (t0, x0, x0') and (t1, x1, x1'), usable slightly beyond
// either end.
template <class X>
class HermiteCubic {
 public:
  HermiteCubic(double t0, const X& x0, const X& f0, double t1, const X& x1, const X& f1)
      : t0_(t0), h_(t1 - t0), x0_(x0), f0_(f0), x1_(x1), f1_(f1) {}
  X operator()(double t) const {
    const double s = (t - t0_) / h_;
    const double s2 = s * s, s3 = s2 * s;
    return (2.0 * s3 - 3.0 * s2 + 1.0) * x0_ + (h_ * (s3 - 2.0 * s2 + s)) * f0_ + (3.0 * s2 - 2.0 * s3) * x1_ +
           (h_ * (s3 - s2)) * f1_;
  }

 private:
  double t0_, h_;
  X x0_, f0_, x1_, f1_;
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

  struct Crossing {
    bool found = false;
    std::size_t index = 0;
    double after = 0.0;
  };

  template <class X, class System>
  X rhs(const System& f, double t, const X& x) {
    ++stats_.rhs_evaluations;
    return f(t, x);
  }

  template <class X>
  void event_values(const std::vector<Event<X>>& events, double t, const X& x, std::vector<double>& out) {
    out.resize(events.size());
    for (std::size_t i = 0; i < events.size(); ++i) {
      ++stats_.event_evaluations;
      out[i] = events[i].function(t, x);
    }
  }

  double time_tolerance(double ta, double tb) const {
    const double scale = std::max({std::fabs(ta), std::fabs(tb), std::fabs(tb - ta)});
    return std::max(event_time_tolerance_ * scale, 4.0 * std::numeric_limits<double>::epsilon() * scale);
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

  // The earliest triggering crossing on [ta, tb] of the interpolant p, values g_a at ta and g_b
  // at tb, sides taken from g_ref (the step's start).
  template <class X, class Interpolant>
  Crossing earliest_crossing(const std::vector<Event<X>>& events, const std::vector<double>& g_ref, double ta,
                             const std::vector<double>& g_a, double tb, const std::vector<double>& g_b,
                             const Interpolant& p) {
    Crossing best;
    const double tol = time_tolerance(ta, tb);
    for (std::size_t i = 0; i < events.size(); ++i) {
      const int s0 = event_sign(g_ref[i]);
      if (!event_triggers(events[i].direction, s0, g_b[i])) continue;
      const auto g = [&](double t) {
        ++stats_.event_evaluations;
        return events[i].function(t, p(t));
      };
      const SignChangeBracket br = bracket_sign_change(g, s0, ta, g_a[i], tb, g_b[i], tol);
      if (!best.found || br.after < best.after) best = {true, i, br.after};
    }
    return best;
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
  std::vector<double> g, g1, g_end, g_far;
  event_values(events, t, x, g);

  auto finish = [&](Rk4EventStatus status) {
    result.status = status;
    result.t = t;
    result.x = x;
    return result;
  };
  // Moves to an accepted point; f_new is f there if known (else evaluated fresh), g_new the
  // event values there. An event at exactly 0 (or NaN) keeps its previous side.
  auto accept = [&](double t_new, const X& x_new, const X* f_new, const std::vector<double>& g_new) {
    ++stats_.accepted_steps;
    t = t_new;
    x = x_new;
    observe(t, x);
    if (t < t_target) f0 = f_new ? *f_new : rhs(f, t, x);
    for (std::size_t i = 0; i < g.size(); ++i)
      if (event_sign(g_new[i]) != 0) g[i] = g_new[i];
  };
  // The events (t_new, x_new) is across, relative to the sides at the piece's start.
  auto collect_hits = [&](double t_new, const std::vector<double>& g_new) {
    bool stop = false;
    for (std::size_t i = 0; i < events.size(); ++i) {
      if (!event_triggers(events[i].direction, event_sign(g[i]), g_new[i])) continue;
      const bool stops = events[i].action == EventAction::stop;
      result.events.push_back({i, t_new, stops});
      ++stats_.events_located;
      stop = stop || stops;
    }
    return stop;
  };

  while (t < t_target) {
    const Trial<X> trial = attempt(f, t, x, f0, t_target);
    if (!is_finite(trial.x1)) return finish(Rk4EventStatus::non_finite_state);
    Crossing crossing;
    if (!events.empty()) {
      event_values(events, t_target, trial.x1, g1);
      for (std::size_t i = 0; i < events.size() && !crossing.found; ++i)
        crossing.found = event_triggers(events[i].direction, event_sign(g[i]), g1[i]);
    }
    if (!crossing.found) {
      accept(t_target, trial.x1, nullptr, events.empty() ? g : g1);
      break;
    }

    // ---- the trial straddles a crossing: land on it (see the header comment) ----
    ++stats_.straddling_trials;
    const X f1 = rhs(f, t_target, trial.x1);
    if (!is_finite(f1)) return finish(Rk4EventStatus::non_finite_state);
    HermiteCubic<X> source(t, x, f0, t_target, trial.x1, f1);
    double t_root = earliest_crossing(events, g, t, g, t_target, g1, source).after;
    bool stop = false;
    bool settled = false;
    for (int iteration = 0; iteration < 50 && !settled; ++iteration) {
      const double gap = t_root - t;
      if (gap <= time_tolerance(t, t_root) || iteration == 49) {
        // The crossing is at the start to within the tolerance (or no clean candidate was
        // found): cross the sliver on the estimate's interpolant, whose error over a sliver s is
        // O(s^2) of the estimate's.
        const X x_new = source(t_root);
        event_values(events, t_root, x_new, g_end);
        stop = collect_hits(t_root, g_end);
        accept(t_root, x_new, nullptr, g_end);
        settled = true;
        break;
      }
      const double t_c = t + gap * (1.0 - event_margin_);
      const Trial<X> cand = attempt(f, t, x, f0, t_c);
      ++stats_.landing_attempts;
      if (!is_finite(cand.x1)) return finish(Rk4EventStatus::non_finite_state);
      const X f_c = rhs(f, t_c, cand.x1);
      if (!is_finite(f_c)) return finish(Rk4EventStatus::non_finite_state);
      const HermiteCubic<X> p(t, x, f0, t_c, cand.x1, f_c);
      event_values(events, t_c, cand.x1, g1);
      // Is every stage, and the end, on the starting side?
      double dirty_time = -1.0;
      for (std::size_t i = 0; i < events.size() && dirty_time < 0.0; ++i) {
        const int s0 = event_sign(g[i]);
        if (s0 == 0) continue;
        for (int st = 0; st < 3 && dirty_time < 0.0; ++st) {
          ++stats_.event_evaluations;
          if (event_triggers(events[i].direction, s0, events[i].function(cand.stage_times[st], cand.stage_states[st])))
            dirty_time = cand.stage_times[st];
        }
        if (event_triggers(events[i].direction, s0, g1[i])) dirty_time = std::max(dirty_time, t_c);
      }
      if (dirty_time >= 0.0) {
        const Crossing c = earliest_crossing(events, g, t, g, t_c, g1, p);
        t_root = c.found ? c.after : dirty_time;  // only a stage crossed: aim before it
        source = p;
        continue;
      }
      // Clean: locate the crossing just past the candidate's end on its own interpolant.
      const double t_far = std::min(t_target, t_c + 4.0 * (t_root - t_c));
      event_values(events, t_far, p(t_far), g_far);
      const Crossing c = earliest_crossing(events, g, t_c, g1, t_far, g_far, p);
      if (!c.found) {  // the estimate was early: the clean candidate is an ordinary piece
        accept(t_c, cand.x1, &f_c, g1);
      } else {
        const X x_event = p(c.after);
        event_values(events, c.after, x_event, g_end);
        stop = collect_hits(c.after, g_end);
        accept(c.after, x_event, nullptr, g_end);
      }
      settled = true;
    }
    if (stop) return finish(Rk4EventStatus::stopped_at_event);
  }
  return finish(Rk4EventStatus::reached_target);
}

}  // namespace ascent
