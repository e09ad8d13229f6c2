// A vertical flight through its apex (flight/apex.h), with every integrator: the report's RK4
// mesh (the apex located inside its step, flight/mesh_landing.h), RK4 with split_at_events and
// dopri5.
//
// Where the reference values come from: tests/fixtures/good/sounding-rocket-falls-back.yaml is
// issue 11's case (a 20 s vertical burn, then a 100 s coast at 500 kg, C_D 2 on 1 m, the rally6
// atmosphere), whose figures with drag opposing the motion are ground impact at 74.06 s and
// 72.3 m/s; before the fix the flight hit the ground at 42.1 s at -12.5 km/s. The vacuum throw is
// checked against energy: with gravity alone v^2/2 - K/r is conserved through the apex, so the
// vehicle comes back down to its burnout altitude at its burnout speed.
//
// Tolerances: the figures are printed to 4 and 3 digits, so 0.005 s and 0.05 m/s. The
// integrators against each other: dopri5 at 1e-10 and RK4 (smooth but for the
// apex and the impact, which all three land on) agree to 8.5e-8 s and 2e-9 m/s on the fixture's
// 0.1 s steps (1 s steps are 1.4 ms off); asserted 1e-5. The located impact: altitude within 1e-6 m of
// 0 (the crossing located to 1e-12 in time). The energy check: all three conserve it to 4.4e-6
// J/kg over the throw (v^2/2 is 1.6e5 J/kg at burnout); asserted 1e-4 J/kg.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "flight/flight_plan.h"
#include "flight/fly.h"
#include "loader/load_mission.h"
#include "solve/solve_mission.h"

namespace {

using namespace ascent;

MissionSettings sounding_rocket(IntegratorMethod method, bool split) {
  MissionSettings m =
      load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/tests/fixtures/good/sounding-rocket-falls-back.yaml");
  m.integrator.method = method;
  m.integrator.split_at_events = split;
  return m;
}

struct Method {
  IntegratorMethod method;
  bool split;
  const char* name;
};
constexpr Method kMethods[] = {{IntegratorMethod::rk4, false, "rk4 mesh"},
                               {IntegratorMethod::rk4, true, "rk4 split"},
                               {IntegratorMethod::dopri5, false, "dopri5"}};

struct Flown {
  FlightOutcome outcome;
  std::vector<State> rows;
};

Flown fly(const MissionSettings& m) {
  Flown f;
  f.outcome = fly_stages(make_flight_plan(m, m.stages), 0, m.stages.size() - 1, launch_state(),
                         [&](std::size_t, double, double, const State& s) { f.rows.push_back(s); });
  return f;
}

TEST(Regression, VerticalRocketFallsBackAgainstItsDrag) {
  std::vector<FlightOutcome> outcomes;
  for (const Method& method : kMethods) {
    const Flown f = fly(sounding_rocket(method.method, method.split));
    const FlightOutcome& o = f.outcome;
    ASSERT_EQ(o.termination, Termination::ground_impact) << method.name;
    EXPECT_EQ(o.stage_index, 1u) << method.name;
    EXPECT_NEAR(o.time_s, 74.06, 0.005) << method.name;
    EXPECT_NEAR(o.state.speed_m_s, 72.3, 0.05) << method.name;
    EXPECT_LE(o.state.altitude_m, 0.0) << method.name;
    EXPECT_GT(o.state.altitude_m, -1e-6) << method.name;
    EXPECT_EQ(o.state.flight_path_angle_rad, -M_PI / 2.0) << method.name;
    // Up, then down, each exactly vertical; the speed never negative.
    bool fallen = false;
    for (const State& s : f.rows) {
      EXPECT_GE(s.speed_m_s, 0.0) << method.name;
      if (s.flight_path_angle_rad == -M_PI / 2.0) fallen = true;
      else EXPECT_TRUE(!fallen && s.flight_path_angle_rad == M_PI / 2.0) << method.name;
    }
    EXPECT_TRUE(fallen) << method.name;
    outcomes.push_back(o);
  }
  for (const FlightOutcome& o : outcomes) {
    EXPECT_NEAR(o.time_s, outcomes.back().time_s, 1e-5);
    EXPECT_NEAR(o.state.speed_m_s, outcomes.back().state.speed_m_s, 1e-5);
  }
}

TEST(Apex, ThrowInVacuumComesBackAtItsBurnoutSpeed) {
  for (const Method& method : kMethods) {
    MissionSettings m = sounding_rocket(method.method, method.split);
    m.environment.atmosphere = AtmosphereModel::vacuum;
    m.environment.aerodynamics = AerodynamicsModel::none;
    m.stages[1].duration_s = 200.0;  // up to 21.7 km at 78.5 s, back down by 145 s
    m.stages[1].intervals = 2000;
    const FlightPlan plan = make_flight_plan(m, m.stages);
    const FlightOutcome burnout = fly_stages(plan, 0, 0, launch_state(), NoFlightObserver{});
    ASSERT_EQ(burnout.termination, Termination::ok) << method.name;
    // Down through the burnout altitude at the burnout speed: a coast that stops as it returns
    // there is one that flies up and back; fly it long and find the crossing in the rows.
    std::vector<State> rows;
    const FlightOutcome o = fly_stages(plan, 1, 1, burnout.state, [&](std::size_t, double, double, const State& s) {
      rows.push_back(s);
    });
    ASSERT_EQ(o.termination, Termination::ground_impact) << method.name;
    const double k = m.environment.gravitational_parameter_m3_s2, r = m.environment.earth_radius_m;
    const auto energy = [&](const State& s) { return s.speed_m_s * s.speed_m_s / 2.0 - k / (r + s.altitude_m); };
    for (const State& s : rows) EXPECT_NEAR(energy(s), energy(burnout.state), 1e-4) << method.name;
    EXPECT_NEAR(energy(o.state), energy(burnout.state), 1e-4) << method.name;
  }
}

TEST(Apex, LaunchIsNoApex) {
  // At rest on the pad v = 0 and psi = pi/2, as at an apex; the climb must not turn over.
  for (const Method& method : kMethods) {
    const MissionSettings m = sounding_rocket(method.method, method.split);
    const FlightOutcome o = fly_stages(make_flight_plan(m, m.stages), 0, 0, launch_state(), NoFlightObserver{});
    ASSERT_EQ(o.termination, Termination::ok) << method.name;
    EXPECT_EQ(o.state.flight_path_angle_rad, M_PI / 2.0) << method.name;
    EXPECT_GT(o.state.speed_m_s, 0.0) << method.name;
  }
}

// A trial of tests/fixtures/newton/two-tilts.yaml aimed at 1000 km (out of the vehicle's reach,
// as tests/cli/newton.sh makes it) takes 15 s mesh steps that end at v < 0 far off the vertical:
// an overshoot of the fixed step, not an apex. Taken for one, the turn sent the vehicle back the
// way it came, the next step overshot again, and the solve never ended. The apex belongs to
// vertical flight only (flight/apex.h, is_vertical): the solve ends as the CLI test expects.
TEST(Regression, OvershootToNegativeSpeedOffTheVerticalIsNoApex) {
  const MissionSettings m = load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/tests/fixtures/newton/two-tilts.yaml",
                                              {{"targets.1.altitude", "1000 km"}});
  EXPECT_EQ(solve_mission(m).termination, Termination::goal_missed);
}

}  // namespace
