// The loss budget closes: ideal delta-v minus the gravity, drag, steering and back-pressure losses
// equals the speed gained, to the integration error. The identity is Eq. (16) regrouped
// (physics/loss_budget.h), so with every term integrated by the same RK4 steps it holds to
// rounding (1e-9 relative). Against the rocket equation v_e ln(m0/m1) it holds to the RK4
// quadrature error of the integral of T_vac/M: RK4 integrates a function of time alone by
// Simpson's rule, so that error is fourth order in the step. Measured on Run 1's mesh: 1.23 m/s
// (the second burn's 15 s steps while 1/M grows eightfold); halving the steps three times divides
// it by 13.7, 15.2, 15.8, closing on Simpson's 16 as the steps enter the asymptotic range.
// Asserted: under 2 m/s on the report mesh, each ratio within [13, 17] and rising.
//
// In 3-D (flight: rotating_earth) the budget gains the rotation term, the centrifugal part of the
// air-relative acceleration (the contract: ideal - back-pressure - steering - drag - gravity -
// rotation = the air-relative speed gained, the Coriolis force doing no work on v_rel). |v_rel| is
// not a state there, so the identity closes to the integration error, not to rounding: flown with
// dopri5 at 1e-12, measured 3e-9 m/s (the gravity-turn fixture) and 6e-9 m/s (Cape Canaveral due
// east); asserted 1e-6 m/s, while the rotation term is -3.8 and -2.7 m/s, so a budget without it
// misses by a thousand times the tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "loader/load_mission.h"
#include "report_vehicle.h"
#include "solve/solve_mission.h"

namespace ascent::testing {
namespace {

Summary run1_converged() {
  MissionSettings m = report_mission(TiltSettings{-0.001, 10, 25}, std::nullopt);
  m.targets = {psi_target(0, StageField::tilt_amplitude, -0.001, -0.005)};
  return solve_mission(m);
}

double closure_error_m_s(const Summary& s) {
  const LossBudget& b = *s.budget;
  const double losses = b.gravity_loss_m_s + b.drag_loss_m_s + b.steering_loss_m_s + b.back_pressure_loss_m_s;
  return b.ideal_delta_v_m_s - losses - s.final->speed_m_s;
}

TEST(LossBudget, ClosesOnRun1) {
  const Summary s = run1_converged();
  ASSERT_TRUE(s.ok()) << s.reason;
  ASSERT_TRUE(s.budget.has_value());
  const LossBudget& b = *s.budget;
  const double losses = b.gravity_loss_m_s + b.drag_loss_m_s + b.steering_loss_m_s + b.back_pressure_loss_m_s;
  const double gained = s.final->speed_m_s;  // from rest
  EXPECT_NEAR(b.integrated_ideal_m_s - losses, gained, 1e-9 * gained);
  EXPECT_LT(std::fabs(closure_error_m_s(s)), 2.0);
  ASSERT_EQ(b.burns.size(), 2u);
  EXPECT_EQ(b.burns[0].stage, "burn1");
  // Each loss has its physical sign and a plausible size for this vehicle.
  EXPECT_GT(b.gravity_loss_m_s, 500.0);
  EXPECT_GT(b.drag_loss_m_s, 0.0);
  EXPECT_GT(b.steering_loss_m_s, 0.0);
  EXPECT_GT(b.back_pressure_loss_m_s, 0.0);
}

TEST(LossBudget, ClosureErrorIsFourthOrderInTheStep) {
  double previous = 0.0, previous_ratio = 0.0;
  for (int refine : {1, 2, 4, 8}) {
    MissionSettings m = report_mission(TiltSettings{-8.06768e-3, 10, 25}, std::nullopt);
    for (StageSettings& stage : m.stages) stage.intervals *= refine;
    const Summary s = solve_mission(m);
    ASSERT_TRUE(s.ok()) << s.reason;
    const double error = std::fabs(closure_error_m_s(s));
    if (refine > 1) {
      const double ratio = previous / error;
      EXPECT_GT(ratio, 13.0) << "refinement " << refine;
      EXPECT_LT(ratio, 17.0) << "refinement " << refine;
      EXPECT_GT(ratio, previous_ratio) << "refinement " << refine;
      previous_ratio = ratio;
    }
    previous = error;
  }
}

TEST(LossBudget, RocketEquationPerBurnByHand) {
  const Summary s = run1_converged();
  ASSERT_TRUE(s.budget.has_value());
  // burn1: v_e = 665000 lbf / 2200 lb/s = 302.27 s * g0 (the lbf/lb ratio is g0 exactly):
  // v_e = 665000 * 4.4482216152605 / (2200 * 0.45359237) m/s; m0/m1 = 400000 / (400000 - 264000).
  const double ve1 = 665000 * 4.4482216152605 / (2200 * 0.45359237);
  EXPECT_NEAR(s.budget->burns[0].ideal_delta_v_m_s, ve1 * std::log(400000.0 / 136000.0), 1e-9);
  const double ve2 = 220000 * 4.4482216152605 / (700 * 0.45359237);
  EXPECT_NEAR(s.budget->burns[1].ideal_delta_v_m_s, ve2 * std::log(120000.0 / 15000.0), 1e-9);
}

// The rocket equation's sum and the integral of T_vac / M count the same stages. Run 1 with its
// coast given a propellant vent (mass flow, no thrust: neither counts it) and then a thrust of
// 500 kN without mass flow (which the loader rejects, but a programmatic mission can hold; the
// integral counts 500 kN * 10 s / 61688.6 kg = 81.05 m/s): the gap between the two stays the RK4
// quadrature error of the burns, under the 2 m/s asserted above, in all three flights.
TEST(Regression, RocketEquationCountsEveryStageTheIntegralCounts) {
  for (const auto& [vent_kg_s, thrust_n] : {std::pair{0.0, 0.0}, {50.0, 0.0}, {0.0, 500e3}}) {
    MissionSettings m = report_mission(TiltSettings{-8.06768e-3, 10, 25}, std::nullopt);
    m.stages[1].mass_flow_kg_s = vent_kg_s;
    m.stages[1].vacuum_thrust_n = thrust_n;
    const Summary s = solve_mission(m);
    ASSERT_TRUE(s.ok()) << s.reason;
    const LossBudget& b = *s.budget;
    EXPECT_LT(std::fabs(b.ideal_delta_v_m_s - b.integrated_ideal_m_s), 2.0)
        << "vent " << vent_kg_s << " kg/s, thrust " << thrust_n << " N";
  }
}

// The 3-D closure: the integral of T_vac/M less every loss, the rotation term included, is the
// final air-relative speed.
double closure_3d_m_s(const Summary& s) {
  const LossBudget& b = *s.budget;
  const double losses = b.gravity_loss_m_s + b.drag_loss_m_s + b.steering_loss_m_s + b.back_pressure_loss_m_s +
                        b.rotation_m_s.value_or(0.0);
  return b.integrated_ideal_m_s - losses - s.final->speed_m_s;
}

TEST(LossBudget, ClosesIn3DWithItsRotationTerm) {
  MissionSettings cape =
      load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/missions/rotating-earth/cape-canaveral-due-east.yaml");
  cape.targets.clear();
  cape.stages[0].tilt->amplitude_rad_s = -0.00900950871572478;  // the mission's converged tilt
  cape.integrator.method = IntegratorMethod::dopri5;
  cape.integrator.tolerance = 1e-12;
  const MissionSettings turn =
      load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/tests/fixtures/good/rotating-earth-gravity-turn.yaml");
  for (const MissionSettings& m : {cape, turn}) {
    SCOPED_TRACE(m.name);
    const Summary s = solve_mission(m);
    ASSERT_TRUE(s.ok()) << s.reason;
    ASSERT_TRUE(s.budget.has_value());
    ASSERT_TRUE(s.budget->rotation_m_s.has_value()) << "3-D: the rotation term is reported";
    EXPECT_LT(*s.budget->rotation_m_s, -2.0) << "the centrifugal term helps an eastward ascent by metres per second";
    EXPECT_NEAR(closure_3d_m_s(s), 0.0, 1e-6);
  }
}

TEST(FlightEvents, PeaksLieWhereTheAtmosphereMatters) {
  const Summary s = run1_converged();
  ASSERT_TRUE(s.events.has_value());
  // Max q of a large launcher falls in the first burn, low in the atmosphere (the report: the
  // aerodynamic forces "peak somewhere around 10 km"); max acceleration at the end of a burn,
  // where the mass is least.
  EXPECT_EQ(s.events->max_dynamic_pressure_pa.stage, "burn1");
  EXPECT_GT(s.events->max_dynamic_pressure_pa.value, 1e4);
  EXPECT_EQ(s.events->max_acceleration_g.stage, "burn2");
  EXPECT_DOUBLE_EQ(s.events->max_acceleration_g.time_s, 280.0);
  EXPECT_EQ(s.events->max_q_alpha_pa_rad.stage, "burn1");
}

}  // namespace
}  // namespace ascent::testing
