// The first-order optimality an optimisation reports (solve/optimality.h): each multiplier is
// d(objective)/d(target or bound), so the reference is the optimisation itself re-solved with
// that target or bound moved by a small step, the central difference of the two optima (issue 22:
// "multipliers agree with finite differences of the optimum to 5 %"). The mission is the Table 6
// payload optimisation (missions/vehicle/table6-optimal-payload.yaml, about 100 flights a solve):
// its three equalities are all active. The step is 0.5 km of altitude, 0.5 m/s of speed and 1 s of
// a bound: large against the optimum's noise (each re-optimum converges to a relative 1e-9 on a
// 5770 kg payload, 6e-6 kg, against changes of about 10 kg) and small enough that the curvature of
// the optimum in the target (a second-order term, cancelled by the central difference to third
// order) stays far below 5 %.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "loader/load_mission.h"
#include "solve/solve_mission.h"

namespace ascent {
namespace {

const std::string kTable6 = std::string(ASCENT_SOURCE_DIR) + "/missions/vehicle/table6-optimal-payload.yaml";

double payload_with(const std::vector<Override>& sets) {
  const Summary s = solve_mission(load_mission_file(kTable6, sets));
  EXPECT_TRUE(s.ok()) << s.reason;
  EXPECT_EQ(s.optimization->status, "optimal");
  return s.optimization->objective_value;
}

TEST(Optimality, ConstraintMultipliersAgreeWithTheOptimumReoptimisedAtAMovedTarget) {
  const Summary s = solve_mission(load_mission_file(kTable6));
  ASSERT_TRUE(s.ok()) << s.reason;
  ASSERT_EQ(s.optimization->status, "optimal");
  EXPECT_LE(s.optimization->kkt_residual, 1e-4);
  ASSERT_EQ(s.optimization->constraints.size(), 3u);

  // Altitude: 185.2 km +- 0.5 km; kg per m.
  const double altitude = (payload_with({{"optimize.constraints.1.altitude", "185.7 km"}}) -
                           payload_with({{"optimize.constraints.1.altitude", "184.7 km"}})) /
                          1000.0;
  EXPECT_LT(altitude, 0.0);  // higher costs payload
  EXPECT_NEAR(s.optimization->constraints[0].multiplier, altitude, 0.05 * std::fabs(altitude));

  // Inertial speed: 7793.0424 m/s +- 0.5 m/s; kg per m/s.
  const double speed = (payload_with({{"optimize.constraints.3.inertial_speed", "7793.5424 m/s"}}) -
                        payload_with({{"optimize.constraints.3.inertial_speed", "7792.5424 m/s"}})) /
                       1.0;
  EXPECT_LT(speed, 0.0);
  EXPECT_NEAR(s.optimization->constraints[2].multiplier, speed, 0.05 * std::fabs(speed));
}

TEST(Optimality, ABoundsMultiplierAgreesWithTheOptimumReoptimisedAtAMovedBound) {
  // coast1 capped at 30 s, short of the free optimum's 43.9 s: the variable sits at its max, and
  // its multiplier is what one more second of coast is worth.
  const auto capped = [](const char* max) {
    return std::vector<Override>{{"optimize.vary.4.max", max}};
  };
  const Summary s = solve_mission(load_mission_file(kTable6, capped("30 s")));
  ASSERT_TRUE(s.ok()) << s.reason;
  ASSERT_EQ(s.optimization->status, "optimal");
  const OptimizationVariable& coast = s.optimization->variables[3];
  ASSERT_TRUE(coast.at_bound);
  ASSERT_TRUE(coast.multiplier);
  const double reference = (payload_with(capped("31 s")) - payload_with(capped("29 s"))) / 2.0;
  EXPECT_GT(reference, 0.0);
  EXPECT_NEAR(*coast.multiplier, reference, 0.05 * reference);
  // A free variable has none.
  EXPECT_FALSE(s.optimization->variables[0].multiplier);
}

TEST(Optimality, TheReportedPointIsTheLastIterateFarInsideItsTolerances) {
  // The solvers run with constraint tolerances of 1e-3 of the user's and the reported point is
  // their last iterate: every residual below 1 % of its tolerance (they sat at 47-99 % when the
  // solver's best point within the user's own tolerances was reported), and the objective is
  // that of the flight re-flown at the point (the payload the final flight carries).
  for (const char* method : {"slsqp", "ipopt"}) {
    const Summary s = solve_mission(load_mission_file(kTable6, {{"optimize.method", method}}));
    ASSERT_TRUE(s.ok()) << method << ": " << s.reason;
    for (const OptimizationConstraint& c : s.optimization->constraints)
      EXPECT_LT(c.violation, 0.01 * c.tolerance) << method << " " << c.goal;
    EXPECT_EQ(s.optimization->objective_value, s.final->mass_kg) << method;
  }
}

TEST(Optimality, GradientJobsGiveTheSameOptimumBitForBit) {
  // The finite-difference flights are pure and scored in one order: any number of threads gives
  // the same iterates, flights and numbers.
  const MissionSettings m = load_mission_file(kTable6);
  SolveObservers one, three;
  three.gradient_jobs = 3;
  const Summary a = solve_mission(m, one), b = solve_mission(m, three);
  ASSERT_TRUE(a.ok()) << a.reason;
  ASSERT_TRUE(b.ok()) << b.reason;
  EXPECT_EQ(a.optimization->evaluations, b.optimization->evaluations);
  EXPECT_EQ(a.optimization->iterations, b.optimization->iterations);
  EXPECT_EQ(a.optimization->objective_value, b.optimization->objective_value);
  for (std::size_t j = 0; j < a.optimization->variables.size(); ++j)
    EXPECT_EQ(a.optimization->variables[j].value, b.optimization->variables[j].value);
  for (std::size_t i = 0; i < a.optimization->constraints.size(); ++i)
    EXPECT_EQ(a.optimization->constraints[i].multiplier, b.optimization->constraints[i].multiplier);
}

}  // namespace
}  // namespace ascent
