// Closed-loop guidance flown in the 3-D model (flight/guided_stage.h, flight/fly_with_events.h),
// on missions/guided/cape-canaveral-upfg.yaml: the report's vehicle, its second burn guided by
// UPFG into 185.2 x 400 km at 28.6 deg.
//
// Reference values: the target itself. Done-when of issue 21: the insertion within 0.1 km of
// the target perigee and apogee and 0.001 deg of its inclination, and the reported orbit the one
// computed from the flown ECI state (here: the summary's insertion error against the two-body
// elements of the final state recomputed in the test, which equal the cutoff's on the coast that
// follows it without J2). The flown thrust and Isp dispersed (thrust_scale, isp_scale) and J2
// flown: guidance is told none of it and must still insert within the same tolerances. Failures:
// a target beyond the burn's propellant is guidance_propellant with the velocity still to go; a
// plane the position at guidance start cannot lie in is guidance_failed with the latitude.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "loader/load_mission.h"
#include "solve/solve_mission.h"

namespace ascent {
namespace {

const std::string kMission = std::string(ASCENT_SOURCE_DIR) + "/missions/guided/cape-canaveral-upfg.yaml";

Summary solve(const std::vector<Override>& sets) {
  return solve_mission(load_mission_file(kMission, sets));
}

void expect_inserted(const Summary& s) {
  ASSERT_TRUE(s.ok()) << s.reason;
  ASSERT_TRUE(s.guidance.has_value());
  EXPECT_LT(std::abs(s.guidance->perigee_error_m), 100.0);
  EXPECT_LT(std::abs(s.guidance->apogee_error_m), 100.0);
  EXPECT_LT(std::abs(s.guidance->inclination_error_rad) * 180 / M_PI, 1e-3);
  EXPECT_EQ(s.guidance->cutoff_stage, "burn2");
  EXPECT_GT(s.guidance->cycles, 100);
}

TEST(GuidedFlight, NominalInsertsAndReportsTheFlownOrbit) {
  const Summary s = solve({});
  expect_inserted(s);
  ASSERT_FALSE(s.injections.empty());
  // The orbit of the flown final state (the coast after cutoff keeps the cutoff's conic).
  const Injection& flown = s.injections.front();
  EXPECT_NEAR(flown.perigee_altitude_m - 185.2e3, s.guidance->perigee_error_m, 1e-3);
  EXPECT_NEAR(flown.apogee_altitude_m - 400e3, s.guidance->apogee_error_m, 1e-3);
  EXPECT_NEAR(flown.inclination_rad - 28.6 * M_PI / 180, s.guidance->inclination_error_rad, 1e-9);
  // Cut off inside burn2 (130 s to 290 s), burn2's propellant not all burnt.
  EXPECT_GT(s.guidance->cutoff_time_s, 130.0);
  EXPECT_LT(s.guidance->cutoff_time_s, 290.0);
  EXPECT_GT(s.guidance->propellant_remaining_kg, 0.0);
}

TEST(GuidedFlight, ThrustScale095StillInserts) {
  const Summary nominal = solve({});
  const Summary s = solve({{"burn2.thrust_scale", "0.95"}});
  expect_inserted(s);
  ASSERT_TRUE(nominal.guidance.has_value());
  EXPECT_GT(s.guidance->cutoff_time_s, nominal.guidance->cutoff_time_s + 5.0);  // a longer burn
}

TEST(GuidedFlight, IspScaleAndJ2AreAbsorbed) {
  expect_inserted(solve({{"burn2.thrust_scale", "1.03"}, {"burn2.isp_scale", "0.99"}}));
  expect_inserted(solve({{"environment.j2", "1.08263e-3"}, {"burn2.isp_scale", "1.01"}}));
}

TEST(GuidedFlight, BurningOutFirstIsGuidancePropellant) {
  const Summary s = solve({{"guidance.target.apogee_altitude", "100000 km"}});
  EXPECT_EQ(s.termination, Termination::guidance_propellant);
  EXPECT_NE(s.reason.find("burn2 burned out with "), std::string::npos) << s.reason;
  EXPECT_NE(s.reason.find(" m/s still to go"), std::string::npos) << s.reason;
}

TEST(GuidedFlight, AnUnreachablePlaneIsGuidanceFailed) {
  // 28.5 deg passes the loader (it is the launch latitude), but launched north-east the vehicle is
  // at 28.9 deg when guidance starts, which no 28.5 deg plane reaches.
  const Summary s = solve({{"launch_site.azimuth", "45 deg"}, {"guidance.target.inclination", "28.5 deg"}});
  EXPECT_EQ(s.termination, Termination::guidance_failed);
  EXPECT_NE(s.reason.find("target plane unreachable at latitude"), std::string::npos) << s.reason;
}

}  // namespace
}  // namespace ascent
