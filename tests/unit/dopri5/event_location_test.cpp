// Event location in the Dormand-Prince stepper (integrate/event_location.h, integrate/dopri5.h).
//
// Where the reference values come from: closed forms. cos t = t has its root at
// 0.73908513321516064166 (the Dottie number); sin t = 0.5 at pi/6 + 2 pi k and 5 pi/6 + 2 pi k;
// sin t = 0 falling at pi. The jump oscillator (test_problems.h) x'' = -k x with k = 1 for
// x <= 0.5 and k = 4 above has crossings at pi/6, pi/6 + atan(sqrt(3)/2), ... and a piecewise
// closed-form solution; its acceleration jumps by 1.5 at every crossing.
//
// Why the tolerances are what they are:
//  * the bracket is asked for 1e-12 relative and must be at most that wide;
//  * an event time is the root of g on the interpolant of a step whose error is ~tol, so it is
//    off by ~tol / |g'|; with tol = 1e-13 and |g'| = |cos t| >= 0.5 at the sin t = 0.5 crossings,
//    1e-10 leaves a wide margin (measured worst is printed);
//  * "straddling": a step [t0, t1] straddles an event at t_e when t0 < t_e - d and t1 > t_e + d,
//    with d = 1000 tol, above the event-time error the global error causes (measured: ~3 tol after
//    10 time units) and far below a step (0.03 at tol 1e-9): there must be none with events, and
//    (as a check that the test can fail) some without;
//  * the discontinuous problem: with fixed steps h = T/N, a step across a jump in f commits an
//    O(h * jump) error, so the global error is first order without events; with event location
//    every step sees one smooth branch and the order is the method's. The orders fitted over
//    N = 100..635 (with; beyond it the error is at rounding, 5e-12) and 100..1600 (without) are
//    asserted in [4.5, 5.5] and <= 1.5 (measured 5.01 and 1.02); the adaptive run with events
//    must stay within 100 tol of the exact solution (measured ~3.5 tol) with fewer RHS
//    evaluations than the run without.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "integrate/dopri5.h"
#include "integrate/event_location.h"
#include "physics/atmosphere.h"
#include "physics/equations_of_motion.h"
#include "test_problems.h"
#include "least_squares.h"  // tests/support

namespace {

using ascent::bracket_sign_change;
using ascent::Dopri5;
using ascent::Dopri5Settings;
using ascent::Dopri5Status;
using ascent::Event;
using ascent::EventAction;
using ascent::EventDirection;
using dopri5_test::Vec2;

TEST(EventLocationTest, BracketsAKnownRoot) {
  int calls = 0;
  auto g = [&](double t) {
    ++calls;
    return std::cos(t) - t;
  };
  const double root = 0.73908513321516064166;
  const auto b = bracket_sign_change(g, +1, 0.0, g(0.0), 1.0, g(1.0), 1e-12);
  EXPECT_LE(std::fabs(b.after - b.before), 1e-12);
  EXPECT_GE(g(b.before), 0.0);
  EXPECT_LT(g(b.after), 0.0);
  EXPECT_NEAR(b.after, root, 1e-12);
  EXPECT_NEAR(b.before, root, 1e-12);
  std::printf("[ cos t = t to 1e-12: %d evaluations ]\n", b.evaluations);
  EXPECT_LE(b.evaluations, 20);
  // The same from the other side (descending in t, negative start).
  const auto c = bracket_sign_change(g, -1, 1.0, g(1.0), 0.0, g(0.0), 1e-12);
  EXPECT_NEAR(c.after, root, 1e-12);
  EXPECT_GT(g(c.after), 0.0);
}

TEST(EventLocationTest, AnExactZeroCountsAsNotYetCrossed) {
  // g = t - 0.5 on [0, 1]: the first secant point is 0.5 exactly, where g = 0. Zero is the
  // starting side (the integrator must restart strictly past a discontinuity), so the bracket
  // closes in on 0.5 from the far side by bisection: `after` has g > 0 strictly.
  auto g = [](double t) { return t - 0.5; };
  const auto b = bracket_sign_change(g, -1, 0.0, -0.5, 1.0, 0.5, 1e-12);
  EXPECT_EQ(b.before, 0.5);
  EXPECT_GT(g(b.after), 0.0);
  EXPECT_LE(b.after - b.before, 1e-12);
  EXPECT_LE(b.evaluations, 45);  // one secant step, then ~40 halvings of [0.5, 1]
}

TEST(EventLocationTest, DirectionsAndSigns) {
  using ascent::event_triggers;
  EXPECT_TRUE(event_triggers(EventDirection::either, -1, 1.0));
  EXPECT_TRUE(event_triggers(EventDirection::either, 1, -1.0));
  EXPECT_TRUE(event_triggers(EventDirection::rising, -1, 1.0));
  EXPECT_FALSE(event_triggers(EventDirection::rising, 1, -1.0));
  EXPECT_TRUE(event_triggers(EventDirection::falling, 1, -1.0));
  EXPECT_FALSE(event_triggers(EventDirection::falling, -1, 1.0));
  EXPECT_FALSE(event_triggers(EventDirection::either, -1, 0.0));  // reaching 0 is not crossing
  EXPECT_FALSE(event_triggers(EventDirection::either, 0, 1.0));
  EXPECT_FALSE(event_triggers(EventDirection::either, 1, std::nan("")));
}

std::vector<Event<Vec2>> half_event(EventDirection d = EventDirection::either, EventAction a = EventAction::restart) {
  return {Event<Vec2>{[](double, const Vec2& x) { return x[0] - 0.5; }, d, a, "x = 0.5"}};
}

TEST(Dopri5EventTest, LocatesTheCrossingsOfASineTo1e10) {
  Dopri5 stepper(1e-13);
  const auto r = stepper.integrate(dopri5_test::oscillator_rhs, 0.0, Vec2{{0.0, 1.0}}, 20.0,
                                   ascent::NoDopri5Observer{}, half_event());
  ASSERT_EQ(r.status, Dopri5Status::reached_end);
  std::vector<double> expected;
  for (int k = 0; k < 4; ++k) {
    expected.push_back(M_PI / 6 + 2 * M_PI * k);
    expected.push_back(5 * M_PI / 6 + 2 * M_PI * k);
  }
  while (expected.back() > 20.0) expected.pop_back();
  ASSERT_EQ(r.events.size(), expected.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(r.events[i].time, expected[i], 1e-10) << i;
    EXPECT_EQ(r.events[i].index, 0u);
    EXPECT_FALSE(r.events[i].stop);
    worst = std::max(worst, std::fabs(r.events[i].time - expected[i]));
  }
  std::printf("[ %zu crossings of sin t = 0.5, tol 1e-13: worst time error %.2e; %zu located, %zu landing attempts ]\n",
              expected.size(), worst, stepper.stats().events_located, stepper.stats().landing_attempts);
  EXPECT_EQ(stepper.stats().events_located, expected.size());
  EXPECT_NEAR(r.x[0], std::sin(20.0), 1e-11);
}

TEST(Dopri5EventTest, DirectionFiltersCrossings) {
  Dopri5 stepper(1e-12);
  const auto r = stepper.integrate(dopri5_test::oscillator_rhs, 0.0, Vec2{{0.0, 1.0}}, 20.0,
                                   ascent::NoDopri5Observer{}, half_event(EventDirection::falling));
  ASSERT_EQ(r.events.size(), 3u);  // 5 pi/6, 17 pi/6, 29 pi/6
  EXPECT_NEAR(r.events[0].time, 5 * M_PI / 6, 1e-10);
  EXPECT_NEAR(r.events[2].time, 29 * M_PI / 6, 1e-10);
}

int count_straddles(const std::vector<std::pair<double, double>>& steps, const std::vector<double>& events,
                    double d) {
  int n = 0;
  for (const auto& [t0, t1] : steps)
    for (double te : events)
      if (t0 < te - d && t1 > te + d) ++n;
  return n;
}

TEST(Dopri5EventTest, NoAcceptedStepStraddlesAnEvent) {
  const double t_end = 30.0;
  const std::vector<double> crossings = dopri5_test::jump_crossings(t_end);
  ASSERT_EQ(crossings.size(), 13u);
  using Steps = std::vector<std::pair<double, double>>;
  auto record = [](Steps& steps) {
    return [&steps](const ascent::Dopri5Step<Vec2>& s) { steps.emplace_back(s.t_begin, s.t_end); };
  };
  // Adaptive, with events.
  for (double tol : {1e-6, 1e-9, 1e-12}) {
    Steps with, without;
    Dopri5 a(tol), b(tol);
    a.integrate(dopri5_test::jump_rhs, 0.0, Vec2{{0.0, 1.0}}, t_end, record(with), half_event());
    b.integrate(dopri5_test::jump_rhs, 0.0, Vec2{{0.0, 1.0}}, t_end, record(without));
    const int n_with = count_straddles(with, crossings, 1e3 * tol);
    std::printf("[ adaptive, tol %.0e: steps straddling one of %zu known crossings: %d with events; without events %d "
                "(counted strictly: the error control has shrunk the steps there to ~tol, at the price of %zu "
                "rejections) ]\n",
                tol, crossings.size(), n_with, count_straddles(without, crossings, 0.0), b.stats().rejected_steps);
    EXPECT_EQ(n_with, 0) << tol;
    // Every crossing is a step end.
    for (double te : crossings) {
      bool found = false;
      for (const auto& st : with) found = found || std::fabs(st.second - te) < 1e3 * tol;
      EXPECT_TRUE(found) << te;
    }
  }
  // Fixed steps of 0.05: without events a step straddles every crossing (the test can fail).
  Dopri5Settings fixed;
  fixed.adaptive = false;
  fixed.initial_step = 0.05;
  Steps with, without;
  Dopri5 a(fixed), b(fixed);
  a.integrate(dopri5_test::jump_rhs, 0.0, Vec2{{0.0, 1.0}}, t_end, record(with), half_event());
  b.integrate(dopri5_test::jump_rhs, 0.0, Vec2{{0.0, 1.0}}, t_end, record(without));
  const int n_with = count_straddles(with, crossings, 1e-6), n_without = count_straddles(without, crossings, 1e-6);
  std::printf("[ fixed h = 0.05: steps straddling a crossing: %d with events, %d without ]\n", n_with, n_without);
  EXPECT_EQ(n_with, 0);
  EXPECT_EQ(n_without, 13);
}

TEST(Dopri5EventTest, StopEventEndsTheIntegrationAtTheCrossing) {
  Dopri5 stepper(1e-12);
  std::vector<Event<Vec2>> events{
      {[](double, const Vec2& x) { return x[0]; }, EventDirection::falling, EventAction::stop, "impact"}};
  double last_observed = 0.0;
  const auto r = stepper.integrate(dopri5_test::oscillator_rhs, 0.0, Vec2{{0.0, 1.0}}, 10.0,
                                   [&](double t, const Vec2&) { last_observed = t; }, events);
  EXPECT_EQ(r.status, Dopri5Status::stopped_at_event);
  EXPECT_NEAR(r.t, M_PI, 1e-10);
  EXPECT_EQ(last_observed, r.t);
  EXPECT_LT(r.x[0], 0.0);  // just past the crossing
  EXPECT_GT(r.x[0], -1e-10);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_TRUE(r.events[0].stop);
  EXPECT_EQ(r.events[0].time, r.t);
  // Restarting from there carries on (the event's side is now the far one: no immediate stop).
  const auto again = stepper.integrate(dopri5_test::oscillator_rhs, r.t, r.x, 10.0, ascent::NoDopri5Observer{}, events);
  EXPECT_EQ(again.status, Dopri5Status::stopped_at_event);
  EXPECT_NEAR(again.t, 3 * M_PI, 1e-10);
}

double jump_error_fixed(int n, bool with_events, double t_end) {
  Dopri5Settings s;
  s.adaptive = false;
  s.initial_step = t_end / n;
  Dopri5 stepper(s);
  const auto r = with_events ? stepper.integrate(dopri5_test::jump_rhs, 0.0, Vec2{{0.0, 1.0}}, t_end,
                                                 ascent::NoDopri5Observer{}, half_event())
                             : stepper.integrate(dopri5_test::jump_rhs, 0.0, Vec2{{0.0, 1.0}}, t_end);
  EXPECT_EQ(r.status, Dopri5Status::reached_end);
  return dopri5_test::max_abs_diff(r.x, dopri5_test::jump_exact(t_end));
}

using ascent::testing::fitted_order;

TEST(Dopri5EventTest, DiscontinuousRhsKeepsFifthOrderWithEventsAndDropsToFirstWithout) {
  const double t_end = 10.0;  // four crossings
  // N = 100 * 2^(i/3): where a mesh point falls against a crossing changes the error without
  // events erratically from one N to the next, so the order is a fit over many N, not a ratio.
  std::vector<int> n_with, n_all;
  std::vector<double> with, without;
  for (int i = 0; i <= 12; ++i) {
    const int n = static_cast<int>(std::lround(100.0 * std::pow(2.0, i / 3.0)));
    const double e_with = jump_error_fixed(n, true, t_end), e_without = jump_error_fixed(n, false, t_end);
    std::printf("[ fixed N=%4d: error %.3e with events, %.3e without ]\n", n, e_with, e_without);
    if (n <= 640) {  // above, the error with events reaches rounding (~5e-12)
      n_with.push_back(n);
      with.push_back(e_with);
    }
    n_all.push_back(n);
    without.push_back(e_without);
    EXPECT_GT(e_without, 1e3 * e_with) << n;
  }
  const double p_with = fitted_order(n_with, with), p_without = fitted_order(n_all, without);
  std::printf("[ fitted order: %.2f with events (N = 100..635), %.2f without (N = 100..1600) ]\n", p_with, p_without);
  EXPECT_GE(p_with, 4.5);
  EXPECT_LE(p_with, 5.5);
  EXPECT_LE(p_without, 1.5);
}

TEST(Dopri5EventTest, DiscontinuousRhsAdaptiveWorkPrecision) {
  const double t_end = 10.0;
  const Vec2 exact = dopri5_test::jump_exact(t_end);
  std::printf("[ jump oscillator to t = 10, adaptive: tol, error and RHS evaluations with / without events ]\n");
  for (double tol = 1e-6; tol >= 0.99e-12; tol /= 100.0) {
    Dopri5 a(tol), b(tol);
    const auto ra = a.integrate(dopri5_test::jump_rhs, 0.0, Vec2{{0.0, 1.0}}, t_end, ascent::NoDopri5Observer{}, half_event());
    const auto rb = b.integrate(dopri5_test::jump_rhs, 0.0, Vec2{{0.0, 1.0}}, t_end);
    const double ea = dopri5_test::max_abs_diff(ra.x, exact), eb = dopri5_test::max_abs_diff(rb.x, exact);
    std::printf("[   tol %.0e: with %.3e (%zu RHS + %zu g, %zu rejected, %zu landing attempts) | without %.3e (%zu RHS, "
                "%zu rejected) ]\n",
                tol, ea, a.stats().rhs_evaluations, a.stats().event_evaluations, a.stats().rejected_steps,
                a.stats().landing_attempts, eb, b.stats().rhs_evaluations, b.stats().rejected_steps);
    EXPECT_LE(ea, 100.0 * tol) << tol;
    EXPECT_LT(a.stats().rhs_evaluations, b.stats().rhs_evaluations) << tol;
  }
}

}  // namespace

// ---- the real right-hand side: burn 1 of RALLY 6 Problem 1 ----
//
// Eq. (16)-(20) with Table 1 and Eq. (10)-(12): the right-hand side jumps where the altitude
// crosses a Table 1 edge whose layers disagree (25, 45, 55, 90, 100, 120, 140 km; 10 and 85 km
// are continuous with a kink) and where the Mach number crosses 0.88889, 1.28 (C_D0) or 1.5
// (C_L slope, C_DL). The burn (Table 6 vehicle, 120 s, tilt -0.002 rad/s from 10 s for 25 s) is
// flown in three pieces split at the tilt window's edges (known times), with every edge and
// branch point as an event (kinks too: a kink costs a low-order error the controller then has to
// buy back with small steps). The reference is the same flight at tol 1e-14. Measured speed errors
// at the burnout (v = 1907 m/s, y = 72 km) are printed: 0.1-0.45 x tol x v with events, 35-440 x
// larger without; asserted: within 20 x tol x v with events at tol = 1e-8, 1e-10, 1e-12, no step
// straddling one of the reference's event times (d = 1000 tol as above), and at 1e-10 and 1e-12
// a smaller error than the same run without events.
namespace rally6_burn {

using ascent::State;

struct Flight {
  State x;
  ascent::Dopri5Stats stats;
  std::vector<std::pair<double, double>> steps;
  std::vector<double> event_times;
};

Flight fly(double tol, bool with_events) {
  ascent::StageModel stage;
  stage.initial_mass_kg = 400000.0 * 0.45359237;
  stage.mass_flow_kg_s = 2200.0 * 0.45359237;
  stage.vacuum_thrust_n = 665000.0 * 4.4482216152605;
  stage.thrust_ratio = 1.15;
  stage.reference_area_m2 = M_PI * 9.0 / 4.0;
  stage.has_tilt = true;
  stage.tilt = {-0.002, 10.0, 25.0};
  const ascent::EnvironmentSettings env;  // rally6 atmosphere and aerodynamics
  auto rhs = [&](double t, const State& s) { return ascent::equations_of_motion(stage, env, t, s); };
  auto mach = [&](const State& s) {
    const ascent::AtmosphereSample air = ascent::rally6_atmosphere(s.altitude_m);
    return air.density_kg_m3 > 0.0 ? s.speed_m_s / air.speed_of_sound_m_s : std::nan("");
  };
  std::vector<Event<State>> events;
  for (double km : {10.0, 25.0, 45.0, 55.0, 85.0, 90.0, 100.0, 120.0, 140.0})
    events.push_back({[km](double, const State& s) { return s.altitude_m - km * 1000.0; }, EventDirection::either,
                      EventAction::restart, "altitude"});
  for (double m : {0.88889, 1.28, 1.5})
    events.push_back(
        {[&mach, m](double, const State& s) { return mach(s) - m; }, EventDirection::either, EventAction::restart, "mach"});
  Flight out;
  Dopri5 stepper(tol);
  State x = ascent::launch_state();
  const double cuts[] = {0.0, 10.0, 35.0, 120.0};
  for (int j = 0; j < 3; ++j) {
    auto observe = [&](const ascent::Dopri5Step<State>& s) { out.steps.emplace_back(s.t_begin, s.t_end); };
    const auto r = with_events ? stepper.integrate(rhs, cuts[j], x, cuts[j + 1], observe, events)
                               : stepper.integrate(rhs, cuts[j], x, cuts[j + 1], observe);
    EXPECT_EQ(r.status, Dopri5Status::reached_end);
    for (const auto& e : r.events) out.event_times.push_back(e.time);
    x = r.x;
    stepper.settings().initial_step = r.next_step;  // carry the step size over the split
  }
  out.x = x;
  out.stats = stepper.stats();
  return out;
}

}  // namespace rally6_burn

TEST(Dopri5EventTest, Rally6BurnWithEventsConvergesWithTheTolerance) {
  const rally6_burn::Flight ref = rally6_burn::fly(1e-14, true);
  ASSERT_EQ(ref.event_times.size(), 7u);  // Mach 0.88889, 1.28, 10 km, Mach 1.5, 25, 45, 55 km
  const double v = ref.x.speed_m_s;
  for (double tol : {1e-8, 1e-10, 1e-12}) {
    const rally6_burn::Flight with = rally6_burn::fly(tol, true), without = rally6_burn::fly(tol, false);
    const double e_with = std::fabs(with.x.speed_m_s - v), e_without = std::fabs(without.x.speed_m_s - v);
    const double y_with = std::fabs(with.x.altitude_m - ref.x.altitude_m);
    const double y_without = std::fabs(without.x.altitude_m - ref.x.altitude_m);
    std::printf("[ burn 1 to 120 s (v %.1f m/s, y %.0f m), tol %.0e: with events dv %.2e dy %.2e (%zu RHS, %zu g, %zu "
                "rejected) | without dv %.2e dy %.2e (%zu RHS, %zu rejected) ]\n",
                v, ref.x.altitude_m, tol, e_with, y_with, with.stats.rhs_evaluations, with.stats.event_evaluations,
                with.stats.rejected_steps, e_without, y_without, without.stats.rhs_evaluations,
                without.stats.rejected_steps);
    EXPECT_LE(e_with, 20.0 * tol * v) << tol;
    EXPECT_EQ(count_straddles(with.steps, ref.event_times, 1e3 * tol), 0) << tol;
    if (tol <= 1e-10) {
      EXPECT_LT(e_with, e_without) << tol;
    }
  }
}
