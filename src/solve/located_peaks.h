// The maxima of the dynamic pressure and of the sensed acceleration over a flight, located within
// the integrator's steps rather than sampled at their ends. Sampled, a 50 kPa bound read 49 999.93
// Pa while the same trajectory flown with 0.01 s output peaked at 50 021.8 Pa. Where three
// consecutive points of a stage have the middle one highest, the maximum lies within the two steps
// around it; it is found there by golden-section search (Press et al., Numerical Recipes, 3rd ed.,
// section 10.2) on the state's cubic Hermite interpolant over each step, built from the state and
// its derivative at the step's ends (Hairer, Norsett & Wanner, Solving ODEs I, 2nd ed., section
// II.6, Eq. (6.7): a dense output of order 3, whose error over a dopri5 step is far below the
// sampling error it replaces). A maximum at a stage's start or end, where the loads jump, is the
// sample itself.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "flight/flight_model.h"
#include "flight/flight_plan.h"
#include "solve/flight_loads.h"
#include "solve/trial_flights.h"

namespace ascent {

struct LocatedPeak {
  double value = 0.0;
  double time_s = 0.0;
  std::size_t stage_index = 0;
  bool seen = false;
};

// X is the plain state of the flight model (State or EciState); observe() every point a flight
// observer sees, in order.
template <class X>
class LocatedPeaks {
 public:
  explicit LocatedPeaks(const FlightPlan& plan) : plan_(plan) {}

  const LocatedPeak& dynamic_pressure() const { return q_; }
  const LocatedPeak& acceleration() const { return a_; }

  void observe(std::size_t stage, double stage_time_s, double time_s, const X& x) {
    // A point at the same time as the last one is a jump (a pitch-over's kick): the window restarts.
    if (count_ > 0 && (stage != stage_ || !(stage_time_s > window_[count_ - 1].t))) count_ = 0;
    stage_ = stage;
    if (count_ == 3) {
      window_[0] = window_[1];
      window_[1] = window_[2];
      count_ = 2;
    }
    Point& p = window_[count_++];
    p.t = stage_time_s;
    p.offset = time_s - stage_time_s;
    p.x = x;
    p.loads = loads_at(stage_time_s, x);
    p.have_derivative = false;
    keep(q_, p.loads.dynamic_pressure_pa, time_s);
    keep(a_, p.loads.acceleration_m_s2, time_s);
    if (count_ < 3) return;
    const Point &a = window_[0], &b = window_[1], &c = window_[2];
    const auto q = [](const FlightLoads& l) { return l.dynamic_pressure_pa; };
    const auto g = [](const FlightLoads& l) { return l.acceleration_m_s2; };
    if (q(b.loads) >= q(a.loads) && q(b.loads) >= q(c.loads) && q(b.loads) > 0.0) locate(q_, q);
    if (g(b.loads) >= g(a.loads) && g(b.loads) >= g(c.loads) && g(b.loads) > 0.0) locate(a_, g);
  }

 private:
  struct Point {
    double t = 0.0, offset = 0.0;  // stage time; flight time - stage time
    X x{};
    X dx{};
    bool have_derivative = false;
    FlightLoads loads;
  };

  FlightLoads loads_at(double stage_time_s, const X& x) const {
    const double mass = state_record(plan_, stage_, stage_time_s, 0.0, x).mass_kg;
    return flight_loads(plan_, stage_, stage_time_s, mass, x);
  }

  void keep(LocatedPeak& peak, double value, double time_s) const {
    if (!std::isfinite(value)) return;
    if (!peak.seen || value > peak.value) peak = {value, time_s, stage_, true};
  }

  const X& derivative(Point& p) {
    if (!p.have_derivative) {
      p.dx = flight_derivative(plan_, plan_.stages[stage_].model, p.t, p.x);
      p.have_derivative = true;
    }
    return p.dx;
  }

  // The cubic Hermite interpolant between p and r at t.
  X between(Point& p, Point& r, double t) {
    const double h = r.t - p.t, s = (t - p.t) / h;
    const double h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s), h10 = s * (1.0 - s) * (1.0 - s);
    const double h01 = s * s * (3.0 - 2.0 * s), h11 = s * s * (s - 1.0);
    return h00 * p.x + (h10 * h) * derivative(p) + h01 * r.x + (h11 * h) * derivative(r);
  }

  template <class Of>
  void locate(LocatedPeak& peak, Of of) {
    Point &a = window_[0], &b = window_[1], &c = window_[2];
    auto value = [&](double t) {
      const X x = t <= b.t ? between(a, b, t) : between(b, c, t);
      return of(loads_at(t, x));
    };
    // Golden section on [a.t, c.t], bracketing b.t; 60 reductions bring the bracket to 1e-12 of
    // its width, below the time's rounding.
    constexpr double kGolden = 0.6180339887498949;  // (sqrt(5) - 1) / 2
    double lo = a.t, hi = c.t;
    double x1 = hi - kGolden * (hi - lo), x2 = lo + kGolden * (hi - lo);
    double f1 = value(x1), f2 = value(x2);
    for (int k = 0; k < 60 && hi - lo > 1e-12 * (1.0 + std::fabs(hi)); ++k) {
      if (f1 >= f2) {
        hi = x2;
        x2 = x1;
        f2 = f1;
        x1 = hi - kGolden * (hi - lo);
        f1 = value(x1);
      } else {
        lo = x1;
        x1 = x2;
        f1 = f2;
        x2 = lo + kGolden * (hi - lo);
        f2 = value(x2);
      }
    }
    const double t = f1 >= f2 ? x1 : x2;
    keep(peak, std::max(f1, f2), b.offset + t);
  }

  const FlightPlan& plan_;
  std::size_t stage_ = 0;
  Point window_[3];
  int count_ = 0;
  LocatedPeak q_, a_;
};

}  // namespace ascent
