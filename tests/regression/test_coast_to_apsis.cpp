// Problems 3 and 4 of the report (Tables IV and V: coast-time iteration) have no printed numbers.
// Their independent check: where the final coast flies through vacuum (the rally6 table is vacuum
// above 140 km; the vacuum variant has no atmosphere at all) only inverse-square gravity acts, so
// the coast to psi = 0 must last exactly Kepler's time from the burnout state to the next apsis.
// That time is computed here from the two-body formulas (vis-viva, the eccentric anomaly), with no
// code shared with the integrator. Tolerance: the RK4 mesh error of the coast, which keeps its
// report mesh of 10 steps. Measured: 6e-9 s (Problem 3, a 79 s coast, 7.9 s steps), 5e-8 s
// (Problem 4, 122 s), 6.7e-5 s (the vacuum variant, 560 s in 56 s steps); 2e-4 s bounds them all.
#include <gtest/gtest.h>

#include <cmath>

#include "report_vehicle.h"
#include "solve/solve_mission.h"

namespace ascent::testing {
namespace {

// Time from the state (r, v, psi) to the next apsis of the Kepler orbit: the apogee when
// climbing, the perigee when descending.
double kepler_time_to_apsis(double mu, double r, double v, double psi) {
  const double energy = v * v / 2.0 - mu / r;
  const double a = -mu / (2.0 * energy);
  const double h = r * v * std::cos(psi);
  const double e = std::sqrt(1.0 + 2.0 * energy * h * h / (mu * mu));
  const double p = h * h / mu;
  double nu = std::acos(std::clamp((p / r - 1.0) / e, -1.0, 1.0));  // true anomaly
  if (psi < 0.0) nu = -nu;                                            // descending: before perigee
  const double big_e = 2.0 * std::atan(std::sqrt((1.0 - e) / (1.0 + e)) * std::tan(nu / 2.0));
  const double mean_anomaly = big_e - e * std::sin(big_e);
  const double n = std::sqrt(mu / (a * a * a));
  return psi > 0.0 ? (M_PI - mean_anomaly) / n : -mean_anomaly / n;
}

// The converged duration of the stage before which the coast starts, against Kepler.
void expect_keplerian_coast(const MissionSettings& mission, std::size_t coast_index, std::size_t target_index) {
  const Summary summary = solve_mission(mission);
  ASSERT_TRUE(summary.ok()) << summary.reason;
  const StateRecord& burnout = summary.stages.at(coast_index - 1).end;
  ASSERT_GT(burnout.altitude_m, 140e3) << "the coast must start in vacuum for this check";
  ASSERT_GT(summary.stages.at(coast_index).end.altitude_m, 140e3) << "and stay there";
  const double kepler_s = kepler_time_to_apsis(mission.environment.gravitational_parameter_m3_s2,
                                               mission.environment.earth_radius_m + burnout.altitude_m,
                                               burnout.speed_m_s, burnout.flight_path_angle_rad);
  EXPECT_NEAR(summary.targets.at(target_index).values[0], kepler_s, 2e-4);
}

MissionSettings problem3(double burn2_amplitude, double first_guess, double second_guess) {
  MissionSettings m = report_mission(TiltSettings{-0.006, 10, 25}, TiltSettings{burn2_amplitude, 5, 140});
  m.targets = {psi_target(3, StageField::duration, first_guess, second_guess)};
  m.targets[0].vary[0].tolerance = 1e-6;
  return m;
}

TEST(CoastToApsis, Problem3CoastsToThePerigeeInKeplersTime) {
  expect_keplerian_coast(problem3(-0.0072, 10, 30), 3, 0);
}

TEST(CoastToApsis, Problem3VacuumVariantCoastsToTheApogeeInKeplersTime) {
  MissionSettings m = problem3(-0.02, 10, 100);
  m.environment.atmosphere = AtmosphereModel::vacuum;
  m.environment.aerodynamics = AerodynamicsModel::none;
  expect_keplerian_coast(m, 3, 0);
}

TEST(CoastToApsis, Problem4SolvesBothCoastsInOrder) {
  MissionSettings m = report_mission(TiltSettings{-0.006, 10, 25}, TiltSettings{-0.0065, 5, 140});
  TargetSettings first_coast = psi_target(1, StageField::duration, 10, 20);
  first_coast.at_stage_index = 1;
  first_coast.goals[0].value = 0.5;
  first_coast.vary[0].tolerance = 1e-6;
  TargetSettings last_coast = psi_target(3, StageField::duration, 10, 100);
  last_coast.vary[0].tolerance = 1e-6;
  m.targets = {first_coast, last_coast};

  const Summary summary = solve_mission(m);
  ASSERT_TRUE(summary.ok()) << summary.reason;
  EXPECT_NEAR(summary.stages.at(1).end.flight_path_angle_rad, 0.5, 1e-6);
  // The first coast's change moves every later stage: the last stage ends at the sum.
  const double total_s = 120.0 + summary.targets[0].values[0] + 150.0 + summary.targets[1].values[0];
  EXPECT_NEAR(summary.final->time_s, total_s, 1e-9);
  expect_keplerian_coast(m, 3, 1);
}

}  // namespace
}  // namespace ascent::testing
