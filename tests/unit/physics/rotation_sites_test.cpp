// Each place where the contract's 3-D model ("3-D flight over a rotating Earth", interface.md)
// subtracts or adds the Earth's rotation omega x r, tested on its own with the rotation on, so that
// dropping the term fails a named test (issue 25). Each mutation was tried once by hand (edit
// src/physics, build, run the unit and regression suites and cli.reflight, revert); what failed:
//   v0 = 0 instead of omega x r0 (eci_launch_state): RotatingEarth.TheLaunchStateIsAtRestOnThePad,
//     LossBudget.ClosesIn3DWithItsRotationTerm, RotatingEarthTargets.OverTheTurningEarth...,
//     ...TheFlownPerigeeIsAGoalNewtonReaches, cli.reflight (every 3-D comparison);
//   v instead of v_rel for q, Mach and the drag's direction (eci_forces): RotationSites.AtRest...,
//     ...TheDragActsOnTheAirRelativeVelocity, LossBudget.ClosesIn3D..., RotatingEarthTargets.Over...,
//     cli.reflight (Delta III, the gravity-turn fixture, the four missions); for q and Mach alone
//     (the direction kept) the same;
//   v instead of v_rel in the steering (eci_forces' body axis): RotationSites.TheBodyAxisFollows...,
//     LossBudget.ClosesIn3D..., RotatingEarthTargets.Over... and ...TheFlownPerigee..., cli.reflight;
//   |v| instead of |v_rel| in the pitch-over, or omega x r not added back (eci_pitch_over), each
//     alone: RotationSites.ThePitchOverTurnsTheAirRelativeVelocity, LossBudget.ClosesIn3D...,
//     cli.reflight (the gravity-turn fixture, both triggers);
//   the budget's centrifugal term 0 (eci_budget_derivative): RotationSites.TheBudgetsRotationTerm...,
//     LossBudget.ClosesIn3D..., cli.reflight (the budget of every 3-D comparison).
// The sites and their references, all closed forms of the contract's formulas:
//  * the launch state v0 = omega x r0: RotatingEarth.TheLaunchStateIsAtRestOnThePad
//    (tests/unit/flight/rotating_earth_test.cpp);
//  * the air velocity v_rel = v - omega x r in the aerodynamics: at rest in the air no force acts;
//    rising through it at 300 m/s relative, the drag is C_D0 q S against v_rel, q = rho |v_rel|^2/2
//    with rho = rho0 e^(-h/H), and M = |v_rel| / c with c = sqrt(1.4 p / rho) (the exponential
//    atmosphere of "More models");
//  * v_rel in the steering: outside a tilt window b = v_p/|v_p| (v_p the part of v_rel in the launch
//    plane), inside it b is v_p turned by Eq. (18)'s alpha about p (b . v_p = cos alpha, b . p = 0);
//  * v_rel in the pitch-over: v_rel <- |v_rel| (cos gamma d + sin gamma u), d = unit(p x u), so the
//    inertial velocity after the kick is that plus omega x r;
//  * the loss budget's centrifugal term, d(rotation)/dt = v_rel/|v_rel| . (omega x (omega x r)):
//    for v_rel along u at latitude L it is -omega^2 |r| cos^2 L (omega x (omega x r) =
//    -omega^2 (x, y, 0)).
// The states are chosen with v_rel small against omega x r (300 m/s against the pad's 462 m/s),
// so a formula that used v where v_rel is meant is off by order 1, far outside the tolerances:
// 1e-12 relative (a few double operations on values of order 1e3 to 1e7), 1e-14 on unit vectors.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/loss_budget.h"
#include "physics/rotating_earth.h"

namespace ascent {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kOmega = 7.292116e-5;
constexpr double kRadius = 6378145.0;
constexpr double kLatitude = 5.2 * kDeg;

EnvironmentSettings environment() {
  EnvironmentSettings env;
  env.rotation_rate_rad_s = kOmega;
  env.atmosphere = AtmosphereModel::exponential;
  env.exponential_atmosphere = {1.225, 7500.0};
  env.aerodynamics = AerodynamicsModel::constant;
  env.constant_aerodynamics = {0.5, 0.0};
  return env;
}

LaunchFrame frame() { return launch_frame(kLatitude, -52.8 * kDeg, 45.0 * kDeg, kRadius); }

// A coast (no thrust) of 10 t, 5 m across, or the same with a tilt window from 10 s to 70 s.
StageModel coast(bool tilted = false) {
  StageSettings s;
  s.id = "coast";
  s.duration_s = 100.0;
  s.initial_mass_kg = 10000.0;
  s.diameter_m = 5.0;
  if (tilted) s.tilt = TiltSettings{-0.002, 10.0, 60.0};
  StageModel m = make_stage_model(s);
  m.vertical_until_s = -1.0;  // past the vertical rise
  return m;
}

Vec3 spin(const Vec3& r) { return cross(Vec3{0.0, 0.0, kOmega}, r); }

// At altitude h above the pad, moving with the air plus `relative` (m/s).
EciState above_the_pad(double altitude_m, const Vec3& relative) {
  const Vec3 r = (kRadius + altitude_m) * frame().up;
  EciState x;
  x.position_m = r;
  x.velocity_m_s = spin(r) + relative;
  x.vertical_rise = 0.0;
  return x;
}

TEST(RotationSites, AtRestInTheAirNoAerodynamicForceActs) {
  const EciState x = above_the_pad(10e3, {});
  ASSERT_GT(norm(x.velocity_m_s), 460.0) << "the air itself moves at omega R cos L, 462 m/s";
  const EciForceSample f = eci_forces(coast(), environment(), frame(), 50.0, x, false);
  EXPECT_TRUE(f.launch_branch);
  EXPECT_EQ(f.drag_n, 0.0);
  EXPECT_EQ(f.dynamic_pressure_pa, 0.0);
  EXPECT_EQ(norm(f.specific_force), 0.0);
}

TEST(RotationSites, TheDragActsOnTheAirRelativeVelocity) {
  const LaunchFrame pad = frame();
  const EciState x = above_the_pad(10e3, 300.0 * pad.up);
  const EciForceSample f = eci_forces(coast(), environment(), pad, 50.0, x, false);
  const double rho = 1.225 * std::exp(-10e3 / 7500.0);
  const double q = rho * 300.0 * 300.0 / 2.0;
  const double drag = 0.5 * q * M_PI * 25.0 / 4.0;
  EXPECT_NEAR(f.dynamic_pressure_pa, q, 1e-12 * q);
  EXPECT_NEAR(f.drag_n, drag, 1e-12 * drag);
  const double sound = std::sqrt(1.4 * 101325.0 * std::exp(-10e3 / 7500.0) / rho);
  EXPECT_NEAR(f.mach, 300.0 / sound, 1e-12);
  // Against v_rel, which is straight up: nothing along the pad's eastward motion.
  const LocalFrame local = local_frame(x.position_m);
  EXPECT_NEAR(dot(f.specific_force, local.up), -drag / 10000.0, 1e-12 * drag / 10000.0);
  EXPECT_NEAR(dot(f.specific_force, local.east), 0.0, 1e-14 * drag / 10000.0);
  EXPECT_NEAR(dot(f.specific_force, local.north), 0.0, 1e-14 * drag / 10000.0);
}

TEST(RotationSites, TheBodyAxisFollowsTheAirRelativeVelocity) {
  const LaunchFrame pad = frame();
  const Vec3 downrange = unit(cross(pad.plane_normal, pad.up));
  const Vec3 relative = 300.0 * (std::cos(30.0 * kDeg) * downrange + std::sin(30.0 * kDeg) * pad.up);
  const EciState x = above_the_pad(10e3, relative);
  // Outside the tilt window (stage time 5 s): b = v_rel / |v_rel|, v_rel lying in the launch plane.
  const EciForceSample outside = eci_forces(coast(true), environment(), pad, 5.0, x, false);
  EXPECT_NEAR(norm(outside.body_axis - relative / 300.0), 0.0, 1e-14);
  EXPECT_NEAR(outside.alpha_rad, 0.0, 1e-14);
  // Inside it (40 s): Eq. (18)'s alpha = C tau (1 - tau/td) = -0.002 30 (1 - 30/60) = -0.03 rad.
  const EciForceSample inside = eci_forces(coast(true), environment(), pad, 40.0, x, false);
  EXPECT_NEAR(dot(inside.body_axis, relative / 300.0), std::cos(0.03), 1e-14);
  EXPECT_NEAR(dot(inside.body_axis, pad.plane_normal), 0.0, 1e-14);
  EXPECT_NEAR(inside.alpha_rad, -0.03, 1e-13);
  // A negative alpha turns the axis downrange: below v_rel's elevation of 30 deg.
  EXPECT_NEAR(std::asin(dot(inside.body_axis, local_frame(x.position_m).up)), 30.0 * kDeg - 0.03, 1e-7);
}

TEST(RotationSites, ThePitchOverTurnsTheAirRelativeVelocity) {
  const LaunchFrame pad = frame();
  EciState x = above_the_pad(130.0, 50.0 * pad.up);
  x.vertical_rise = 1.0;
  const double gamma = 89.85 * kDeg;
  eci_pitch_over(environment(), pad, gamma, x);
  const Vec3 up = unit(x.position_m);
  const Vec3 d = unit(cross(pad.plane_normal, up));
  const Vec3 expected = 50.0 * (std::cos(gamma) * d + std::sin(gamma) * up) + spin(x.position_m);
  EXPECT_NEAR(norm(x.velocity_m_s - expected), 0.0, 1e-12 * norm(expected));
  EXPECT_NEAR(norm(air_velocity(environment(), x)), 50.0, 1e-12 * 50.0) << "the kick keeps |v_rel|";
  EXPECT_FALSE(x.rising());
}

TEST(RotationSites, TheBudgetsRotationTermIsTheCentrifugalAccelerationAlongTheFlow) {
  const LaunchFrame pad = frame();
  const EciState x = above_the_pad(10e3, 300.0 * pad.up);
  const BudgetedEciState d = eci_budget_derivative(coast(), environment(), pad, 50.0, BudgetedEciState{x, {}});
  const double radius = kRadius + 10e3;
  const double centrifugal = -kOmega * kOmega * radius * std::cos(kLatitude) * std::cos(kLatitude);
  EXPECT_NEAR(d.losses.rotation_m_s, centrifugal, 1e-12 * std::fabs(centrifugal));
  EXPECT_LT(d.losses.rotation_m_s, -0.03) << "-0.0336 m/s^2: the turning Earth helps a rising flight";
  // The gravity term is -v_rel/|v_rel| . g = mu / |r|^2 for a vertical v_rel.
  const double g = 3.986012e14 / (radius * radius);
  EXPECT_NEAR(d.losses.gravity_m_s, g, 1e-12 * g);
}

}  // namespace
}  // namespace ascent
