// Events for the integrators that end steps on them (integrate/event_landing.h): scalar
// functions g(t, x) whose sign change marks a discontinuity of the right-hand side (an atmosphere
// layer edge: altitude - 25 km; an aerodynamic branch point: Mach - 1.5) or a point to stop at
// (impact: altitude, falling). Also the sign rules of a crossing and the root bracketing that
// locates them.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace ascent {

enum class EventDirection {
  either,   // any sign change (what a discontinuity needs: it is one whichever way it is crossed)
  rising,   // g from < 0 to > 0 only
  falling,  // g from > 0 to < 0 only
};

enum class EventAction {
  restart,  // end the step at the crossing and carry on with fresh derivatives
  stop,     // end the step at the crossing and return from integrate() there
};

template <class X>
struct Event {
  std::function<double(double, const X&)> function;  // g(t, x)
  EventDirection direction = EventDirection::either;
  EventAction action = EventAction::restart;
  std::string name;  // for reports only
};

// One event met: the step ended at `time`, on the far side of the crossing (see Dopri5).
struct EventHit {
  std::size_t index = 0;  // into the vector of events passed to integrate()
  double time = 0.0;
  bool stop = false;      // its action was EventAction::stop
};

// +1, -1, or 0 for zero and NaN (a NaN event value, e.g. Mach in vacuum, is "no side").
inline int event_sign(double g) { return g > 0.0 ? 1 : (g < 0.0 ? -1 : 0); }

// Whether going from the side `reference_sign` (the sign at the start of the step) to the value
// g1 is a crossing this event reacts to. A zero or NaN at either end is no crossing: an event
// whose function starts at exactly 0 takes its side from the first non-zero value it meets.
inline bool event_triggers(EventDirection direction, int reference_sign, double g1) {
  const int s1 = event_sign(g1);
  if (reference_sign == 0 || s1 == 0 || s1 == reference_sign) return false;
  switch (direction) {
    case EventDirection::either: return true;
    case EventDirection::rising: return reference_sign < 0;
    case EventDirection::falling: return reference_sign > 0;
  }
  return false;
}

// Whether any event is across at g, relative to `sides` (the values at the step's start).
template <class X>
bool any_crossing(const std::vector<Event<X>>& events, const std::vector<double>& sides, const std::vector<double>& g) {
  for (std::size_t i = 0; i < events.size(); ++i)
    if (event_triggers(events[i].direction, event_sign(sides[i]), g[i])) return true;
  return false;
}

// Appends the events that a step ending at (t, g) is across to `hits`; true if one of them stops.
template <class X>
bool append_hits(const std::vector<Event<X>>& events, const std::vector<double>& sides, double t,
                 const std::vector<double>& g, std::vector<EventHit>& hits) {
  bool stop = false;
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (!event_triggers(events[i].direction, event_sign(sides[i]), g[i])) continue;
    const bool stops = events[i].action == EventAction::stop;
    hits.push_back({i, t, stops});
    stop = stop || stops;
  }
  return stop;
}

// The sides after a step that ends at g. An event at exactly 0 (or NaN) keeps its previous side
// until it has a sign again.
inline void take_sides(std::vector<double>& sides, const std::vector<double>& g) {
  for (std::size_t i = 0; i < sides.size(); ++i)
    if (event_sign(g[i]) != 0) sides[i] = g[i];
}

// A bracket of a sign change: g is on the starting side (reference_sign * g >= 0, or NaN) at
// `before` and strictly on the other side at `after`, |after - before| <= the tolerance asked.
struct SignChangeBracket {
  double before = 0.0;
  double after = 0.0;
  int evaluations = 0;
};

// Locates a sign change of the scalar function g between t_before (value g_before, on the side
// `reference_sign`, or 0) and t_after (value g_after, strictly on the other side) by the Illinois
// variant of regula falsi, with a bisection safeguard whenever the secant point falls outside the
// bracket or within a quarter tolerance of an end. It keeps a bracket at every step, so the
// result's `after` end is a point that is provably past the crossing: what the integrator needs to
// restart on the far side of a discontinuity. Converges superlinearly (order ~1.44) for a simple
// root; a root where g only touches zero at the before end (g = 0 exactly there) is closed in
// by bisection. t_before may be above or below t_after.
template <class G>
SignChangeBracket bracket_sign_change(const G& g, int reference_sign, double t_before, double g_before, double t_after,
                                      double g_after, double time_tolerance, int max_evaluations = 200) {
  const double s = reference_sign < 0 ? -1.0 : 1.0;
  double a = t_before, fa = s * g_before;  // fa >= 0: the starting side
  double b = t_after, fb = s * g_after;    // fb < 0: the other side
  if (!(fa > 0.0)) fa = 0.0;               // 0 or NaN: bisect towards b
  SignChangeBracket out;
  int retained = 0;  // +1: a was replaced last, -1: b was
  const double tol = std::max(time_tolerance, 4.0 * std::numeric_limits<double>::epsilon() *
                                                  std::max(std::fabs(a), std::fabs(b)));
  while (std::fabs(b - a) > tol && out.evaluations < max_evaluations) {
    double c = fa > 0.0 ? b - fb * (b - a) / (fb - fa) : 0.5 * (a + b);
    const double lo = std::min(a, b), hi = std::max(a, b), margin = 0.25 * tol;
    if (!(c > lo + margin && c < hi - margin)) c = 0.5 * (a + b);
    const double fc = s * g(c);
    ++out.evaluations;
    if (fc < 0.0) {
      b = c;
      fb = fc;
      if (retained == -1) fa *= 0.5;  // b replaced twice in a row: the Illinois halving of f(a)
      retained = -1;
    } else {  // >= 0 or NaN: still on the starting side
      a = c;
      fa = fc > 0.0 ? fc : 0.0;
      if (retained == +1) fb *= 0.5;
      retained = +1;
    }
  }
  out.before = a;
  out.after = b;
  return out;
}

}  // namespace ascent
