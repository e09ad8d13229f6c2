// environment.wind in whole 3-D flights (physics/wind.h, through air_velocity in
// physics/rotating_earth.h). References:
//  * no wind is today's flight bit for bit: a calm table (every speed 0) and a real table scaled
//    by wind_scale: 0 fly exactly the mission without a table (the contract's v_rel = v - omega x
//    r - w with w = 0; no wind edges, so the same steps), on the report's RK4 mesh and on dopri5,
//    whose steps the wind table's rows would otherwise end;
//  * the outputs are air-relative: every trajectory row's speed is |v - omega x r - w| of its own
//    ECI state and the table's w at its altitude (the contract's speed, with v_rel), to rounding
//    (1e-9 of the speed: the row's r and v are the flown doubles, the norm a few ulps);
//  * a wind acts: the same mission in a wind ends elsewhere, and its q at a row is rho v_rel^2 / 2
//    of that row's air-relative speed (q itself is a column), to 1e-12;
//  * the loss budget closes on the air-relative speed in a wind, its `wind` term (the integral of
//    v_hat_rel . (omega x w + dw/dt), physics/loss_budget.h) included: ideal - the losses - rotation
//    - wind = the final speed. Flown with dopri5 at 1e-10 it closed to 2e-7 m/s (the calm flight
//    to 5e-7); 1e-4 m/s holds that with room for another compiler, and is 4e-5 of the 2.5 m/s the
//    wind term itself is here, so a wrong sign or a missing part of dw/dt fails.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "loader/load_mission.h"
#include "physics/atmosphere.h"
#include "physics/rotating_earth.h"
#include "physics/wind.h"
#include "solve/solve_mission.h"

namespace ascent {
namespace {

const std::string kMission = std::string(ASCENT_SOURCE_DIR) + "/missions/rotating-earth/cape-canaveral-due-east.yaml";

// The mission with its target's converged amplitude fixed (no solve: one flight), and a wind.
MissionSettings mission(const std::string& method, const std::vector<WindRow>& rows, double wind_scale = 1.0) {
  MissionSettings m = load_mission_file(kMission, {{"integrator.method", method}});
  m.targets.clear();
  m.expect.reset();
  m.stages[0].tilt->amplitude_rad_s = -0.00900950871572478;
  if (!rows.empty()) m.environment.wind = std::make_shared<const WindSettings>(WindSettings{rows});
  m.environment.wind_scale = wind_scale;
  return m;
}

struct Flown {
  Summary summary;
  std::vector<TrajectoryRow> rows;
};

Flown fly(const MissionSettings& m) {
  Flown out;
  SolveObservers observers;
  observers.on_trajectory = [&](const TrajectoryRow& row) { out.rows.push_back(row); };
  out.summary = solve_mission(m, observers);
  EXPECT_TRUE(out.summary.ok()) << out.summary.reason;
  return out;
}

void expect_identical(const Flown& a, const Flown& b, const std::string& what) {
  ASSERT_EQ(a.rows.size(), b.rows.size()) << what;
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    const StateRecord& x = a.rows[i].state;
    const StateRecord& y = b.rows[i].state;
    ASSERT_EQ(x.position_m.x, y.position_m.x) << what << " row " << i;
    ASSERT_EQ(x.position_m.y, y.position_m.y) << what << " row " << i;
    ASSERT_EQ(x.position_m.z, y.position_m.z) << what << " row " << i;
    ASSERT_EQ(x.velocity_m_s.x, y.velocity_m_s.x) << what << " row " << i;
    ASSERT_EQ(x.velocity_m_s.y, y.velocity_m_s.y) << what << " row " << i;
    ASSERT_EQ(x.velocity_m_s.z, y.velocity_m_s.z) << what << " row " << i;
    ASSERT_EQ(x.speed_m_s, y.speed_m_s) << what << " row " << i;
    ASSERT_EQ(a.rows[i].dynamic_pressure_pa, b.rows[i].dynamic_pressure_pa) << what << " row " << i;
  }
}

constexpr double kDeg = M_PI / 180.0;
// Calm at the pad and above 50 km: the shipped jet stream's table
// (missions/rotating-earth/cape-canaveral-due-east-jet-stream.yaml). A table whose last row is
// not calm stops its wind with a jump there, which changes v_rel at once by the wind's size: no
// integral of dw/dt sees that, so such a flight's budget misses v_hat . (the jump).
const std::vector<WindRow> kJetStream = {{0.0, 0.0, 270.0 * kDeg},
                                         {12000.0, 40.0, 260.0 * kDeg},
                                         {30000.0, 10.0, 250.0 * kDeg},
                                         {50000.0, 0.0, 250.0 * kDeg}};

TEST(WindFlight, NoWindIsTodaysFlightBitForBit) {
  for (const char* method : {"rk4", "dopri5"}) {
    const Flown still = fly(mission(method, {}));
    expect_identical(still, fly(mission(method, {{0.0, 0.0, 0.0}, {20000.0, 0.0, 90.0 * kDeg}})),
                     std::string(method) + ", a calm table");
    expect_identical(still, fly(mission(method, kJetStream, 0.0)), std::string(method) + ", wind_scale 0");
  }
}

TEST(WindFlight, TheRowsAreAirRelativeAndTheWindActs) {
  const MissionSettings m = mission("rk4", kJetStream);
  const Flown windy = fly(m);
  const Flown still = fly(mission("rk4", {}));
  ASSERT_FALSE(windy.rows.empty());
  std::size_t in_the_wind = 0;
  for (const TrajectoryRow& row : windy.rows) {
    const EciState x{row.state.position_m, row.state.velocity_m_s, 0.0};
    const Vec3 v_rel = ground_velocity(m.environment, x) - wind_velocity_m_s(m.environment, x.position_m);
    EXPECT_NEAR(row.state.speed_m_s, norm(v_rel), 1e-9 * norm(v_rel) + 1e-12);
    const AtmosphereSample air = atmosphere(m.environment, row.state.altitude_m);
    if (air.density_kg_m3 > 0.0 && row.state.speed_m_s > 0.0) {
      const double q = air.density_kg_m3 * row.state.speed_m_s * row.state.speed_m_s / 2.0;
      EXPECT_NEAR(row.dynamic_pressure_pa, q, 1e-12 * q);
    }
    if (norm(wind_velocity_m_s(m.environment, x.position_m)) > 1.0) ++in_the_wind;
  }
  EXPECT_GT(in_the_wind, 10u);  // the flight did pass through it
  EXPECT_NE(windy.summary.final->altitude_m, still.summary.final->altitude_m);
  EXPECT_NE(windy.summary.final->range_m, still.summary.final->range_m);
}

TEST(WindFlight, TheLossBudgetClosesOnTheAirRelativeSpeed) {
  const Flown windy = fly(mission("dopri5", kJetStream));
  const LossBudget& b = *windy.summary.budget;
  ASSERT_TRUE(b.rotation_m_s.has_value());
  ASSERT_TRUE(b.wind_m_s.has_value());
  EXPECT_GT(std::fabs(*b.wind_m_s), 1.0);  // the term matters: +2.5 m/s here
  const double closed = b.ideal_delta_v_m_s - b.gravity_loss_m_s - b.drag_loss_m_s - b.steering_loss_m_s -
                        b.back_pressure_loss_m_s - *b.rotation_m_s - *b.wind_m_s;
  EXPECT_NEAR(closed, windy.summary.final->speed_m_s, 1e-4);
  // Without a wind there is no wind term (and no key in summary.json).
  EXPECT_FALSE(fly(mission("dopri5", {})).summary.budget->wind_m_s.has_value());
}

}  // namespace
}  // namespace ascent
