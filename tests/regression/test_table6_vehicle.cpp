// The Table 6 vehicle in vehicle form (missions/vehicle/table6-problem-1.yaml) against the raw
// form the report fed its program (missions/rally6/problem-1.yaml): how close, and why not the
// same.
//
// The vehicle form applies the report's relations exactly: SMD = T_vac / I_sp gives 2199.80 and
// 699.968 lb/s where the report typed 2200 and 700, so TBD = M_p / SMD gives 120.0108 s and
// 150.0068 s where it typed 120 and 150; and Table 6's diameter is 10 ft (3.048 m) where the
// report typed 3 m. Flown with those exact values typed into the raw form, the raw form gives the
// vehicle form's results to rounding (1e-12 relative here; measured 2e-15: the masses are sums
// of the same doubles in another order). Then each difference is measured on its own, the
// other held at the report's value, and the sum is the whole difference (measured with this
// program, RK4 as the missions mesh it):
//   rounding only: tilt amplitude -1.211e-4 relative (less tilt), final speed +0.561 m/s: the
//     exact SMD means 0.009 % more specific impulse (302.3 s instead of 665000 / 2200 = 302.27 s),
//     about 0.6 m/s more ideal speed over the two burns;
//   10 ft only: amplitude -4.87e-3, final speed -3.31 m/s: 3.2 % more drag area;
//   both: amplitude -4.995e-3 (-8.02779e-3 against -8.06809e-3 rad/s), speed -2.75 m/s, altitude
//     +18.8 m, range -0.597 km, at 290.0176 s instead of 290 s.
// The windows below are 3 % of each measured difference: the two flights of each pair are both
// converged to EPS = 2e-6 rad/s (1e-9 of the value once the secant has converged), so the
// differences are far better known than that; 3 % keeps the test about the explanation, not the
// last digits of a mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "loader/load_mission.h"
#include "solve/solve_mission.h"

namespace ascent {
namespace {

const std::string kRaw = std::string(ASCENT_SOURCE_DIR) + "/missions/rally6/problem-1.yaml";
const std::string kVehicle = std::string(ASCENT_SOURCE_DIR) + "/missions/vehicle/table6-problem-1.yaml";

struct Result {
  double amplitude_rad_s;
  StateRecord final;
};

Result solved(const std::string& file, const std::vector<Override>& overrides = {}) {
  const Summary s = solve_mission(load_mission_file(file, overrides));
  EXPECT_TRUE(s.ok()) << file << ": " << s.reason;
  if (!s.ok() || !s.final) return {0.0, {}};
  return {s.targets.at(0).values.at(0), *s.final};
}

// The report's SMD and TBD replaced by Table 6's exact ones: T_vac / I_sp and M_p / SMD, in lb/s and s.
const std::vector<Override> kExactFlows = {{"burn1.mass_flow", "2199.801521667218 lb/s"},
                                           {"burn1.duration", "120.01082706766917 s"},
                                           {"burn2.mass_flow", "699.968183264397 lb/s"},
                                           {"burn2.duration", "150.00681818181818 s"}};
const std::vector<Override> kTenFeet = {{"burn1.diameter", "10 ft"},
                                        {"coast1.diameter", "10 ft"},
                                        {"burn2.diameter", "10 ft"},
                                        {"coast2.diameter", "10 ft"}};

std::vector<Override> both() {
  std::vector<Override> all = kExactFlows;
  all.insert(all.end(), kTenFeet.begin(), kTenFeet.end());
  return all;
}

// The relative change of the tilt amplitude's size: negative, less tilt.
double relative(double a, double b) { return (std::fabs(a) - std::fabs(b)) / std::fabs(b); }

void expect_within_3_percent(double got, double measured, const char* what) {
  EXPECT_NEAR(got, measured, 0.03 * std::fabs(measured)) << what;
}

TEST(Table6Vehicle, IsTheRawFormFedTheExactValues) {
  const Result vehicle = solved(kVehicle);
  const Result raw = solved(kRaw, both());
  EXPECT_NEAR(vehicle.amplitude_rad_s, raw.amplitude_rad_s, 1e-12 * std::fabs(raw.amplitude_rad_s));
  EXPECT_NEAR(vehicle.final.time_s, raw.final.time_s, 1e-12 * raw.final.time_s);
  EXPECT_NEAR(vehicle.final.speed_m_s, raw.final.speed_m_s, 1e-12 * raw.final.speed_m_s);
  EXPECT_NEAR(vehicle.final.altitude_m, raw.final.altitude_m, 1e-12 * raw.final.altitude_m);
  EXPECT_NEAR(vehicle.final.range_m, raw.final.range_m, 1e-12 * raw.final.range_m);
  EXPECT_NEAR(vehicle.final.mass_kg, raw.final.mass_kg, 1e-12 * raw.final.mass_kg);
}

TEST(Table6Vehicle, DiffersFromTheReportsInputsByItsRoundingAndDiameter) {
  const Result report = solved(kRaw);
  const Result rounding = solved(kRaw, kExactFlows);
  const Result diameter = solved(kRaw, kTenFeet);
  const Result vehicle = solved(kVehicle);

  expect_within_3_percent(relative(rounding.amplitude_rad_s, report.amplitude_rad_s), -1.211e-4, "rounding: amplitude");
  expect_within_3_percent(rounding.final.speed_m_s - report.final.speed_m_s, 0.561, "rounding: speed, m/s");
  expect_within_3_percent(relative(diameter.amplitude_rad_s, report.amplitude_rad_s), -4.874e-3, "10 ft: amplitude");
  expect_within_3_percent(diameter.final.speed_m_s - report.final.speed_m_s, -3.308, "10 ft: speed, m/s");

  expect_within_3_percent(relative(vehicle.amplitude_rad_s, report.amplitude_rad_s), -4.995e-3, "both: amplitude");
  expect_within_3_percent(vehicle.final.speed_m_s - report.final.speed_m_s, -2.747, "both: speed, m/s");
  expect_within_3_percent(vehicle.final.altitude_m - report.final.altitude_m, 18.76, "both: altitude, m");
  expect_within_3_percent(vehicle.final.range_m - report.final.range_m, -597.4, "both: range, m");
  EXPECT_NEAR(vehicle.final.time_s - report.final.time_s, 0.0176452494874, 1e-9);  // the two longer burns
  // The two causes add up to the whole (to 2 % of it: they interact only weakly).
  EXPECT_NEAR(relative(rounding.amplitude_rad_s, report.amplitude_rad_s) +
                  relative(diameter.amplitude_rad_s, report.amplitude_rad_s),
              relative(vehicle.amplitude_rad_s, report.amplitude_rad_s), 0.02 * 4.995e-3);
}

}  // namespace
}  // namespace ascent
