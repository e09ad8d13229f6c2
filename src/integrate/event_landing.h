// Ending a step on the earliest event crossing inside it, one routine for the two steppers that
// must never step across a discontinuity of the right-hand side: Dormand-Prince with its dense
// output (integrate/dopri5.h) and RK4 on a fixed mesh with a cubic Hermite interpolant
// (integrate/rk4_events.h). Discontinuities located on the dense output as in Hairer, Norsett &
// Wanner I, II.6; why the step ends on a clean candidate's interpolant rather than on a step
// redone to the root is in the steppers' headers (the last stage and the restart point would sit
// on the boundary, each on a side set by the sign of its own local error: O(h * jump)).
//
// The landing, once a trial step [t, t1] ends across an event (event_triggers against the sides
// at t):
//  1. the crossing is estimated on the trial's interpolant (earliest_crossing);
//  2. the step is redone from t to a margin short of the estimate (redo). If the candidate's end is
//     across, the estimate is refined on the candidate's interpolant; if only one of its stage
//     states is, the estimate moves to the earliest such stage; then 2. repeats;
//  3. the clean candidate's interpolant, built from near-side values only, is extrapolated over the
//     margin (at most 4 x its distance to the estimate: theta up to ~1.04, where the interpolant is
//     as accurate as inside), the crossing located on it, and the step ends there, at the `after`
//     end of the bracket: provably past the root, so the restart sees the far side only.
// A crossing closer to t than the time tolerance (or than the stepper's shortest step) is crossed
// on the estimate's interpolant directly: its error over a sliver s is O(s^2).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "integrate/event_location.h"

namespace ascent {

// The events of one integration and the count of their evaluations (the steppers' statistics).
template <class X>
struct CountedEvents {
  const std::vector<Event<X>>& list;
  std::size_t& evaluations;

  double value(std::size_t i, double t, const X& x) const {
    ++evaluations;
    return list[i].function(t, x);
  }
  void values(double t, const X& x, std::vector<double>& out) const {
    out.resize(list.size());
    for (std::size_t i = 0; i < list.size(); ++i) out[i] = value(i, t, x);
  }
};

// The bracket width asked for a root between ta and tb: `relative` of the larger of |t| and the
// interval, and never below 4 ulp there (a tighter bracket cannot be represented).
inline double event_time_tolerance(double relative, double ta, double tb) {
  const double scale = std::max({std::fabs(ta), std::fabs(tb), std::fabs(tb - ta)});
  return std::max(relative * scale, 4.0 * std::numeric_limits<double>::epsilon() * scale);
}

// The earliest crossing in [ta, tb]: which event, and the far end of its bracket
// (SignChangeBracket::after), where a step may end.
struct Crossing {
  bool found = false;
  std::size_t index = 0;
  double after = 0.0;
};

// The earliest triggering crossing on [ta, tb] of x(t) = p(t), values g_a at ta and g_b at tb,
// sides taken from `sides` (the step's start). Each event that is across at tb is bracketed on p;
// the earliest `after` wins, the lowest index on a tie.
template <class X, class Interpolant>
Crossing earliest_crossing(const CountedEvents<X>& events, const std::vector<double>& sides, double ta,
                           const std::vector<double>& g_a, double tb, const std::vector<double>& g_b,
                           const Interpolant& p, double relative_tolerance) {
  Crossing best;
  const double tol = event_time_tolerance(relative_tolerance, ta, tb);
  for (std::size_t i = 0; i < events.list.size(); ++i) {
    const int s0 = event_sign(sides[i]);
    if (!event_triggers(events.list[i].direction, s0, g_b[i])) continue;
    const auto g = [&](double t) { return events.value(i, t, p(t)); };
    const SignChangeBracket br = bracket_sign_change(g, s0, ta, g_a[i], tb, g_b[i], tol);
    if (!best.found || br.after < best.after) best = {true, i, br.after};
  }
  return best;
}

// A step redone from the landing's start to t1, as the landing reads it. The stage states are
// those the step evaluated f at before its end (whose event values the landing takes itself).
template <class X, class Interpolant>
struct RedoneStep {
  double t1;
  const X& x1;
  const Interpolant& interpolant;
  const double* stage_times;
  const X* stage_states;
  std::size_t stages;
};

// A landing redoes the step at most this often. A candidate that is not clean moves the estimate
// nearer the step's start by at least the margin, usually by far more (onto its own crossing, or
// to a stage), so a landing that needs many is one the estimate is not converging on. Measured on
// every shipped mission and fixture, flown with dopri5 at 1e-6 .. 1e-12 and rk4 split_at_events
// (50 000 landings): at most 7 candidates; on the integrator tests' problems at most 9.
inline constexpr int max_landing_candidates = 12;

struct LandingRules {
  double time_tolerance = 1e-12;  // relative, see event_time_tolerance
  double margin = 1e-2;           // a candidate ends this fraction of the gap short of the estimate
  double shortest_step = 0.0;     // a candidate would be shorter: cross on the estimate instead
  // Out of candidates: cross on the last estimate (a fixed mesh cannot reject the step), or give
  // up (an adaptive stepper rejects the trial and retries shorter).
  bool cross_when_out_of_candidates = false;
};

enum class LandingEnd {
  on_estimate,        // t, x: just past the crossing, on the estimate's interpolant
  on_crossing,        // t, x: just past the crossing, on the last candidate's interpolant
  before_crossing,    // the last candidate saw no crossing up to its end: an ordinary step
  unusable,           // redo refused the last candidate (not finite, error too large)
  out_of_candidates,  // t: the last estimate
};

template <class X, class Interpolant>
struct Landing {
  LandingEnd end;
  double t = 0.0;
  X x{};
  Interpolant interpolant;                      // what x comes from (on_estimate, on_crossing)
  const std::vector<double>* values = nullptr;  // the events at the step's end (landed ones)
};

// Scratch for the event values of one landing, kept by the stepper so that the landing allocates
// nothing once the vectors have their size.
struct LandingScratch {
  std::vector<double> candidate_end, far;
};

// The earliest crossing of a trial step [t, t1] that ends across an event (values g1 at t1),
// landed on as in the header comment. redo(t_c) takes the step from t to t_c and returns it as a
// RedoneStep, or nothing if it cannot be used; the caller keeps the step (its FSAL derivative,
// its error) for before_crossing and on_crossing.
template <class X, class Interpolant, class Redo>
Landing<X, Interpolant> land_on_crossing(const CountedEvents<X>& events, const std::vector<double>& sides, double t,
                                         double t1, const std::vector<double>& g1, const Interpolant& trial,
                                         const LandingRules& rules, Redo&& redo, LandingScratch& scratch) {
  using Result = Landing<X, Interpolant>;
  Interpolant source = trial;  // the interpolant the estimate comes from
  double t_root = earliest_crossing(events, sides, t, sides, t1, g1, trial, rules.time_tolerance).after;
  for (int candidates = 0;; ++candidates) {
    const double gap = t_root - t;
    const bool exhausted = candidates == max_landing_candidates;
    if (exhausted && !rules.cross_when_out_of_candidates)
      return Result{LandingEnd::out_of_candidates, t_root, X{}, source};
    if (exhausted || gap <= event_time_tolerance(rules.time_tolerance, t, t_root) ||
        gap * (1.0 - rules.margin) < rules.shortest_step) {
      Result out{LandingEnd::on_estimate, t_root, source(t_root), source, &scratch.far};
      events.values(t_root, out.x, scratch.far);
      return out;
    }
    const std::optional<RedoneStep<X, Interpolant>> cand = redo(t + gap * (1.0 - rules.margin));
    if (!cand) return Result{LandingEnd::unusable, t, X{}, source};
    const Interpolant& p = cand->interpolant;
    std::vector<double>& g_c = scratch.candidate_end;
    events.values(cand->t1, cand->x1, g_c);
    if (any_crossing(events.list, sides, g_c)) {  // the candidate's end is across: refine on it
      t_root = earliest_crossing(events, sides, t, sides, cand->t1, g_c, p, rules.time_tolerance).after;
      source = p;
      continue;
    }
    // Only a stage across: aim before the earliest such stage.
    double t_stage = -1.0;
    for (std::size_t st = 0; st < cand->stages && t_stage < 0.0; ++st)
      for (std::size_t i = 0; i < events.list.size(); ++i) {
        const int s0 = event_sign(sides[i]);
        if (s0 != 0 && event_triggers(events.list[i].direction, s0,
                                      events.value(i, cand->stage_times[st], cand->stage_states[st]))) {
          t_stage = cand->stage_times[st];
          break;
        }
      }
    if (t_stage >= 0.0) {
      t_root = t_stage;
      source = p;
      continue;
    }
    // Clean: locate the crossing just past the candidate's end on its own interpolant.
    const double t_far = std::min(t1, cand->t1 + 4.0 * (t_root - cand->t1));
    Crossing c;
    if (t_far > cand->t1) {
      events.values(t_far, p(t_far), scratch.far);
      c = earliest_crossing(events, sides, cand->t1, g_c, t_far, scratch.far, p, rules.time_tolerance);
    }
    if (!c.found) return Result{LandingEnd::before_crossing, cand->t1, X{}, p, &g_c};
    Result out{LandingEnd::on_crossing, c.after, p(c.after), p, &scratch.far};
    events.values(c.after, out.x, scratch.far);
    return out;
  }
}

}  // namespace ascent
