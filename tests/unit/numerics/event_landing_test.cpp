// The event landing shared by Dopri5 and RK4 with events (integrate/event_landing.h), driven by a
// stand-in stepper: the state is a closed-form x(t), which also serves as every step's
// interpolant, so the only error left in a landed time is the root bracket's width.
//
// Where the reference values come from: closed forms. sin t = 0.5 at pi/6 = 0.52359877559829887;
// sin t = 0.3 at asin(0.3) = 0.30469265401539751; cos t = 0 falling at pi/2; g = t - 1 at 1.
//
// Why the tolerances are what they are: the bracket is asked for event_time_tolerance(1e-12, ...),
// 1e-12 of the larger of |t| and the interval, and every test step lies within |t| <= 2, so a landed
// time is within 2e-12 of the exact root (asserted), and strictly past it (the far side: asserted
// on the sign of g there). Event sides and the candidate counts are exact.

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "integrate/event_landing.h"

namespace {

using ascent::CountedEvents;
using ascent::Event;
using ascent::EventAction;
using ascent::EventDirection;
using ascent::EventHit;
using ascent::Landing;
using ascent::LandingEnd;
using ascent::LandingRules;
using ascent::LandingScratch;
using ascent::RedoneStep;

// x(t) for the stand-in stepper, and the interpolant of each of its steps.
struct Exact {
  double (*x)(double) = nullptr;
  double operator()(double t) const { return x(t); }
};

double sine(double t) { return std::sin(t); }
double cosine(double t) { return std::cos(t); }

Event<double> level(double a, EventDirection d = EventDirection::either) {
  return {[a](double, const double& x) { return x - a; }, d, EventAction::restart, "x = a"};
}

// A step redone from t0 to t_c of the closed form: its end x(t_c), its interpolant x itself, and
// stage states as given (none unless a test plants some).
struct StandInStepper {
  Exact exact;
  std::vector<double> asked;  // every t_c redo was asked for
  double x1 = 0.0;
  std::vector<double> stage_times, stage_states;

  std::optional<RedoneStep<double, Exact>> operator()(double t_c) {
    asked.push_back(t_c);
    x1 = exact(t_c);
    return RedoneStep<double, Exact>{t_c, x1, exact, stage_times.data(), stage_states.data(), stage_times.size()};
  }
};

struct Landed {
  Landing<double, Exact> landing;
  std::vector<double> end_values;  // the events at the landing's end
  std::size_t evaluations;
};

// Lands a trial step [t0, t1] of x with `events`, as a stepper does after seeing its end across.
Landed land(const std::vector<Event<double>>& events, StandInStepper& stepper, double t0, double t1) {
  Landed run{{LandingEnd::unusable, 0.0, 0.0, stepper.exact}, {}, 0};
  const CountedEvents<double> fns{events, run.evaluations};
  std::vector<double> sides, g1;
  fns.values(t0, stepper.exact(t0), sides);
  fns.values(t1, stepper.exact(t1), g1);
  LandingScratch scratch;
  run.landing = land_on_crossing(fns, sides, t0, t1, g1, stepper.exact, LandingRules{}, stepper, scratch);
  if (run.landing.values) run.end_values = *run.landing.values;  // copied: scratch dies here
  return run;
}

TEST(EventLandingTest, LocatesAKnownRootToTheToleranceOnTheFarSide) {
  StandInStepper sin_stepper{{sine}};
  const std::vector<Event<double>> rising{level(0.5)};
  const Landed a = land(rising, sin_stepper, 0.0, 1.0);
  const double pi_6 = 0.52359877559829887;
  ASSERT_EQ(a.landing.end, LandingEnd::on_crossing);
  EXPECT_NEAR(a.landing.t, pi_6, 2e-12);
  EXPECT_GT(a.landing.x - 0.5, 0.0);  // past the root
  EXPECT_EQ(a.landing.x, std::sin(a.landing.t));
  // An exact interpolant: the first candidate, 1 % short of the estimate, is clean.
  ASSERT_EQ(sin_stepper.asked.size(), 1u);
  EXPECT_NEAR(sin_stepper.asked[0], 0.99 * pi_6, 2e-12);

  // cos t through 0, falling, on a step not starting at 0.
  StandInStepper cos_stepper{{cosine}};
  const std::vector<Event<double>> falling{level(0.0, EventDirection::falling)};
  const Landed b = land(falling, cos_stepper, 1.0, 2.0);
  ASSERT_EQ(b.landing.end, LandingEnd::on_crossing);
  EXPECT_NEAR(b.landing.t, M_PI / 2, 2e-12);
  EXPECT_LT(b.landing.x, 0.0);
}

TEST(EventLandingTest, TheEarliestOfTwoEventsInOneStepWins) {
  // x = sin t crosses 0.5 at pi/6 and 0.3 at asin(0.3) inside [0, 1]; the later one is listed first.
  StandInStepper stepper{{sine}};
  const std::vector<Event<double>> events{level(0.5), level(0.3)};
  const Landed r = land(events, stepper, 0.0, 1.0);
  ASSERT_EQ(r.landing.end, LandingEnd::on_crossing);
  EXPECT_NEAR(r.landing.t, 0.30469265401539751, 2e-12);
  std::vector<EventHit> hits;
  std::vector<double> start{-0.5, -0.3};
  ascent::append_hits(events, start, r.landing.t, r.end_values, hits);
  ASSERT_EQ(hits.size(), 1u);  // only x = 0.3 is across there
  EXPECT_EQ(hits[0].index, 1u);
  EXPECT_EQ(hits[0].time, r.landing.t);
}

TEST(EventLandingTest, ACrossingExactlyAtTheStepEndIsMetAtTheNextStepsStart) {
  // g = t - 1 on [0, 1]: g is exactly 0 at the end, which is no side, so the step does not straddle;
  // the event keeps its side (-) and the next step, [1, 2], lands on it within the tolerance of 1.
  const std::vector<Event<double>> events{
      {[](double t, const double&) { return t - 1.0; }, EventDirection::either, EventAction::restart, "t = 1"}};
  std::vector<double> sides{-1.0}, g1{0.0};
  EXPECT_FALSE(ascent::any_crossing(events, sides, g1));
  ascent::take_sides(sides, g1);
  EXPECT_EQ(sides[0], -1.0);

  StandInStepper stepper{{sine}};
  std::size_t evaluations = 0;
  const CountedEvents<double> fns{events, evaluations};
  std::vector<double> g2{1.0};
  ASSERT_TRUE(ascent::any_crossing(events, sides, g2));
  LandingScratch scratch;
  const auto landing = land_on_crossing(fns, sides, 1.0, 2.0, g2, stepper.exact, LandingRules{}, stepper, scratch);
  EXPECT_TRUE(landing.end == LandingEnd::on_estimate || landing.end == LandingEnd::on_crossing);
  EXPECT_GT(landing.t, 1.0);
  EXPECT_LE(landing.t - 1.0, 2e-12);
}

TEST(EventLandingTest, AStepWithNoCrossingIsNotLanded) {
  // sin t stays below 0.9 on [0, 1] (sin 1 = 0.84): neither the step's end nor any bracket sees a crossing.
  const std::vector<Event<double>> events{level(0.9)};
  std::vector<double> sides{-0.9}, g1{std::sin(1.0) - 0.9};
  EXPECT_FALSE(ascent::any_crossing(events, sides, g1));
  std::size_t evaluations = 0;
  const CountedEvents<double> fns{events, evaluations};
  const ascent::Crossing c = ascent::earliest_crossing(fns, sides, 0.0, sides, 1.0, g1, Exact{sine}, 1e-12);
  EXPECT_FALSE(c.found);
  EXPECT_EQ(evaluations, 0u);  // an event not across at the end is not bracketed
}

TEST(EventLandingTest, AnEventStartingAtZeroIsNoCrossingAtTheStepStart) {
  // The ground at launch: altitude 0 has no side, so leaving it either way is no crossing; the
  // event takes the side of its first non-zero value and counts crossings from there.
  const std::vector<Event<double>> events{level(0.0, EventDirection::falling)};
  std::vector<double> sides{0.0};
  EXPECT_FALSE(ascent::any_crossing(events, sides, std::vector<double>{0.25}));
  EXPECT_FALSE(ascent::any_crossing(events, sides, std::vector<double>{-0.25}));
  ascent::take_sides(sides, std::vector<double>{0.25});
  EXPECT_EQ(sides[0], 0.25);
  EXPECT_TRUE(ascent::any_crossing(events, sides, std::vector<double>{-0.25}));
}

TEST(EventLandingTest, AStageAcrossMovesTheEstimateToThatStage) {
  // The first candidate's end is clean but a stage state (planted at 0.3) is across: the next
  // candidate aims 1 % short of that stage, and has no stage across.
  StandInStepper stepper{{sine}};
  const std::vector<Event<double>> events{level(0.5)};
  std::vector<double> sides;
  std::size_t evaluations = 0;
  const CountedEvents<double> fns{events, evaluations};
  fns.values(0.0, 0.0, sides);
  std::vector<double> g1{std::sin(1.0) - 0.5};
  LandingScratch scratch;
  auto redo = [&](double t_c) {
    if (stepper.asked.empty()) {
      stepper.stage_times = {0.3};
      stepper.stage_states = {0.7};  // above 0.5: across
    } else {
      stepper.stage_states = {0.0};
    }
    return stepper(t_c);
  };
  const auto landing = land_on_crossing(fns, sides, 0.0, 1.0, g1, stepper.exact, LandingRules{}, redo, scratch);
  ASSERT_EQ(stepper.asked.size(), 2u);
  EXPECT_EQ(stepper.asked[1], 0.3 * (1.0 - 0.01));
  // sin(0.297) < 0.5, and the crossing at pi/6 is beyond 4 x (0.3 - 0.297) of it: an ordinary step.
  EXPECT_EQ(landing.end, LandingEnd::before_crossing);
  EXPECT_EQ(landing.t, 0.3 * (1.0 - 0.01));
}

TEST(EventLandingTest, OutOfCandidatesGivesUpOrCrossesOnTheEstimate) {
  // A candidate whose every stage is across never comes clean.
  const std::vector<Event<double>> events{level(0.5)};
  for (const bool cross : {false, true}) {
    StandInStepper stepper{{sine}};
    stepper.stage_times = {0.0};
    stepper.stage_states = {1.0};
    LandingRules rules;
    rules.cross_when_out_of_candidates = cross;
    auto redo = [&](double t_c) {
      stepper.stage_times[0] = 0.5 * t_c;  // a stage half-way, across
      return stepper(t_c);
    };
    std::vector<double> sides{-0.5}, g1{std::sin(1.0) - 0.5};
    std::size_t evaluations = 0;
    const CountedEvents<double> fns{events, evaluations};
    LandingScratch scratch;
    const auto landing = land_on_crossing(fns, sides, 0.0, 1.0, g1, stepper.exact, rules, redo, scratch);
    EXPECT_EQ(stepper.asked.size(), static_cast<std::size_t>(ascent::max_landing_candidates));
    EXPECT_EQ(landing.end, cross ? LandingEnd::on_estimate : LandingEnd::out_of_candidates);
  }
}

TEST(EventLandingTest, AnUnusableCandidateEndsTheLanding) {
  const std::vector<Event<double>> events{level(0.5)};
  std::vector<double> sides{-0.5}, g1{std::sin(1.0) - 0.5};
  std::size_t evaluations = 0;
  const CountedEvents<double> fns{events, evaluations};
  LandingScratch scratch;
  int calls = 0;
  auto refuse = [&](double) {
    ++calls;
    return std::optional<RedoneStep<double, Exact>>{};
  };
  const auto landing = land_on_crossing(fns, sides, 0.0, 1.0, g1, Exact{sine}, LandingRules{}, refuse, scratch);
  EXPECT_EQ(landing.end, LandingEnd::unusable);
  EXPECT_EQ(calls, 1);
}

}  // namespace
