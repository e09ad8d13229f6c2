// RK4 on a fixed mesh that ends steps on events (integrate/rk4_events.h).
//
// Where the reference values come from: closed forms only. The jump oscillator of
// tests/unit/dopri5/test_problems.h (x'' = -k x, k = 1 for x <= 0.5, k = 4 above; crossings at
// pi/6, pi/6 + atan(sqrt(3)/2), ...; the acceleration jumps by 1.5 at each) and the harmonic
// oscillator x'' = -x (cos t, -sin t).
//
// Why the tolerances are what they are:
//  * without events the stepper is rk4_step itself: compared with ==;
//  * order: a step across a jump in f costs O(h * jump), so the plain mesh is first order; with
//    the crossings landed on (and the interpolant's O(h^4) error paid once per crossing) the mesh
//    is fourth order. Fitted over N = 100 * 2^(i/3) up to 1600 (t = 10, four crossings; the
//    error goes from 2e-6 to 3e-11, far above rounding): measured 4.0 with events and 1.0
//    without; asserted in [3.7, 4.3] and <= 1.5, and with events at least 100 times smaller at
//    every N (measured 490 .. 3.5e6);
//  * straddling: a step [t0, t1] straddles a crossing t_e when t0 < t_e - d and t1 > t_e + d,
//    d = 1e-5: the landed crossing is the numerical solution's, off the exact one by its error
//    over |x'| (h = 0.025 over 30 time units: measured 3.7e-7, printed), and far below a step:
//    none with events, all 13 without (the test can fail);
//  * a stop event ends the call at the numerical solution's crossing (sin t = 0 falling at pi):
//    with h = 0.1 RK4's phase error after pi is pi h^4 / 120 = 2.6e-6 (measured 2.58e-6), so the
//    time is asserted within 5e-6 of pi; the state just past it, within 1e-8 of 0.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "../dopri5/test_problems.h"
#include "integrate/rk4.h"
#include "integrate/rk4_events.h"
#include "least_squares.h"  // tests/support

namespace dopri5_test {
template <std::size_t N>
Vec<N> operator/(const Vec<N>& a, double k) {
  Vec<N> r;
  for (std::size_t i = 0; i < N; ++i) r[i] = a[i] / k;
  return r;
}
}  // namespace dopri5_test

namespace {

using ascent::Event;
using ascent::EventAction;
using ascent::EventDirection;
using ascent::Rk4EventStatus;
using ascent::Rk4EventStepper;
using dopri5_test::Vec2;

bool finite(const Vec2& x) { return std::isfinite(x[0]) && std::isfinite(x[1]); }

std::vector<Event<Vec2>> half_event() {
  return {{[](double, const Vec2& x) { return x[0] - 0.5; }, EventDirection::either, EventAction::restart, "x = 0.5"}};
}

struct JumpRun {
  Vec2 x;
  std::vector<std::pair<double, double>> steps;
  ascent::Rk4EventStats stats;
};

JumpRun fly_jump(int n, double t_end, bool with_events) {
  const double h = t_end / n;
  Rk4EventStepper stepper;
  JumpRun run;
  Vec2 x{{0.0, 1.0}};
  const std::vector<Event<Vec2>> events = with_events ? half_event() : std::vector<Event<Vec2>>{};
  double t = 0.0;
  for (int j = 0; j < n; ++j) {
    const double target = j + 1 == n ? t_end : (j + 1) * h;
    const auto r = stepper.step(
        dopri5_test::jump_rhs, t, x, target,
        [&](double t1, const Vec2&) {
          run.steps.emplace_back(t, t1);
          t = t1;
        },
        events, finite);
    EXPECT_EQ(r.status, Rk4EventStatus::reached_target);
    EXPECT_EQ(r.t, target);
    x = r.x;
  }
  run.x = x;
  run.stats = stepper.stats();
  return run;
}

int count_straddles(const std::vector<std::pair<double, double>>& steps, const std::vector<double>& events, double d) {
  int n = 0;
  for (const auto& [a, b] : steps)
    for (double te : events)
      if (a < te - d && b > te + d) ++n;
  return n;
}

using ascent::testing::fitted_order;

TEST(Rk4EventsTest, WithoutEventsItIsRk4StepBitForBit) {
  // h = 0.25: the step the stepper takes, (j + 1) h - j h, is h exactly (as for the report's
  // whole-second steps); with an inexact h it would differ in the last bit.
  const int n = 40;
  const double h = 10.0 / n;
  Vec2 plain{{1.0, 0.0}}, split{{1.0, 0.0}};
  Rk4EventStepper stepper;
  for (int j = 0; j < n; ++j) {
    plain = ascent::rk4_step(dopri5_test::oscillator_rhs, j * h, plain, h);
    split = stepper.step(dopri5_test::oscillator_rhs, j * h, split, j * h + h, [](double, const Vec2&) {},
                         std::vector<Event<Vec2>>{}, finite)
                .x;
    ASSERT_EQ(plain[0], split[0]) << j;
    ASSERT_EQ(plain[1], split[1]) << j;
  }
  EXPECT_EQ(stepper.stats().rhs_evaluations, 4u * n);
}

TEST(Rk4EventsTest, FourthOrderAcrossJumpsWithEventsFirstWithout) {
  const double t_end = 10.0;
  const Vec2 exact = dopri5_test::jump_exact(t_end);
  std::vector<int> ns;
  std::vector<double> with, without;
  for (int i = 0; i <= 12; ++i) {
    const int n = static_cast<int>(std::lround(100.0 * std::pow(2.0, i / 3.0)));
    const double e_with = dopri5_test::max_abs_diff(fly_jump(n, t_end, true).x, exact);
    const double e_without = dopri5_test::max_abs_diff(fly_jump(n, t_end, false).x, exact);
    std::printf("[ RK4 N=%4d: error %.3e with events, %.3e without ]\n", n, e_with, e_without);
    ns.push_back(n);
    with.push_back(e_with);
    without.push_back(e_without);
    EXPECT_GT(e_without, 100.0 * e_with) << n;
  }
  const double p_with = fitted_order(ns, with), p_without = fitted_order(ns, without);
  std::printf("[ fitted order: %.2f with events, %.2f without ]\n", p_with, p_without);
  EXPECT_GE(p_with, 3.7);
  EXPECT_LE(p_with, 4.3);
  EXPECT_LE(p_without, 1.5);
}

TEST(Rk4EventsTest, NoStepStraddlesACrossing) {
  const double t_end = 30.0;
  const std::vector<double> crossings = dopri5_test::jump_crossings(t_end);
  ASSERT_EQ(crossings.size(), 13u);
  const JumpRun with = fly_jump(1200, t_end, true), without = fly_jump(1200, t_end, false);
  EXPECT_EQ(count_straddles(with.steps, crossings, 1e-5), 0);
  EXPECT_EQ(count_straddles(without.steps, crossings, 1e-5), 13);
  EXPECT_EQ(with.stats.events_located, 13u);
  // Every crossing is a step end.
  double worst = 0.0;
  for (double te : crossings) {
    double nearest = 1e300;
    for (const auto& st : with.steps) nearest = std::min(nearest, std::fabs(st.second - te));
    worst = std::max(worst, nearest);
    EXPECT_LT(nearest, 1e-5) << te;
  }
  std::printf("[ h = 0.025: landed crossings within %.1e of the exact ones ]\n", worst);
}

TEST(Rk4EventsTest, StopEventEndsTheStepAtTheCrossing) {
  std::vector<Event<Vec2>> events{
      {[](double, const Vec2& x) { return x[0]; }, EventDirection::falling, EventAction::stop, "impact"}};
  Rk4EventStepper stepper;
  Vec2 x{{0.0, 1.0}};
  const double h = 0.1;
  double t = 0.0;
  Rk4EventStatus status = Rk4EventStatus::reached_target;
  for (int j = 0; j < 100 && status == Rk4EventStatus::reached_target; ++j) {
    const auto r = stepper.step(dopri5_test::oscillator_rhs, t, x, (j + 1) * h, [](double, const Vec2&) {}, events,
                                finite);
    status = r.status;
    t = r.t;
    x = r.x;
    if (status == Rk4EventStatus::stopped_at_event) {
      ASSERT_EQ(r.events.size(), 1u);
      EXPECT_TRUE(r.events[0].stop);
      EXPECT_EQ(r.events[0].time, r.t);
    }
  }
  ASSERT_EQ(status, Rk4EventStatus::stopped_at_event);
  EXPECT_NEAR(t, M_PI, 5e-6);
  EXPECT_LT(x[0], 0.0);  // just past the crossing
  EXPECT_GT(x[0], -1e-8);
}

}  // namespace
