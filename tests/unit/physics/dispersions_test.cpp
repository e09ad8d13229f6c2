// The dispersions of the contract's "Dispersions and Monte Carlo statistics", at one instant:
// environment.density_scale on every atmosphere model, and environment.wind (physics/wind.h) with
// environment.wind_scale, through v_rel = v - omega x r - w into the 3-D forces.
//
// Where the reference values come from: by hand.
//  * density_scale s: rho is the model's times s, p and c the model's own. The models' values
//    themselves are tested elsewhere (atmosphere_test, us1976/exponential/table tests); here the
//    literal ones are those whose value is known without a model: the exponential model at h = 0
//    and h = H (rho0 and rho0/e), the table's own rows, vacuum's 0. Exact, or 1 ulp (one product).
//  * the wind table [[0 km, 0 m/s, 270 deg], [12 km, 40 m/s, 260 deg]]: at 6 km, half way,
//    20 m/s from 265 deg; below 0 km the first row's 0 m/s; above 12 km none; at 12 km the last
//    row's 40 m/s from 260 deg. The interpolation is one fraction and one product: 1e-15.
//  * the direction: a wind FROM 270 deg (west) blows TOWARD the east, so at a point on the equator
//    at longitude 0 (r = (R + h) x, where east is y and north is z) w = (0, s, 0); from 0 deg
//    (north) it blows toward the south, w = (0, 0, -s). cos(270 deg) in double is -1.8e-16, not
//    0: 1e-12 of s absorbs it.
//  * a wind changes q as predicted: at that point, flying east at 300 m/s relative to the ground
//    through the 20 m/s of the table at 6 km, v_rel = 280 m/s east, so q = rho(6 km) 280^2 / 2 and
//    M = 280 / c(6 km), rho and c of the rally6 model at 6 km. One rounding chain: 1e-14.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "flight/flight_derivative.h"
#include "flight/flight_plan.h"
#include "physics/atmosphere.h"
#include "physics/forces.h"
#include "physics/rotating_earth.h"
#include "physics/table_atmosphere.h"
#include "physics/wind.h"

namespace ascent {
namespace {

constexpr double kDeg = M_PI / 180.0;

EnvironmentSettings with_atmosphere(AtmosphereModel model, double density_scale) {
  EnvironmentSettings e;
  e.atmosphere = model;
  e.density_scale = density_scale;
  e.exponential_atmosphere = {1.225, 7500.0};
  e.atmosphere_table = std::make_shared<const AtmosphereTableSettings>(
      make_atmosphere_table({{0.0, 101325.0, 1.225}, {10000.0, 26500.0, 0.41}, {20000.0, 5529.0, 0.089}}));
  return e;
}

TEST(DensityScale, MultipliesTheDensityOfEveryModelAndNothingElse) {
  for (AtmosphereModel model : {AtmosphereModel::rally6, AtmosphereModel::us1976, AtmosphereModel::exponential,
                                AtmosphereModel::table, AtmosphereModel::vacuum}) {
    for (double h : {0.0, 5000.0, 10000.0, 33000.0, 95000.0}) {
      const AtmosphereSample own = atmosphere(with_atmosphere(model, 1.0), h);
      const AtmosphereSample scaled = atmosphere(with_atmosphere(model, 1.07), h);
      EXPECT_EQ(scaled.density_kg_m3, own.density_kg_m3 * 1.07) << static_cast<int>(model) << " at " << h;
      EXPECT_EQ(scaled.pressure_pa, own.pressure_pa);
      if (own.density_kg_m3 > 0.0) EXPECT_EQ(scaled.speed_of_sound_m_s, own.speed_of_sound_m_s);
      // The model as defined is what a scale of 1 flies, bit for bit.
      EXPECT_EQ(own.density_kg_m3, model_atmosphere(with_atmosphere(model, 1.0), h).density_kg_m3);
    }
  }
}

TEST(DensityScale, AgainstValuesKnownByHand) {
  const EnvironmentSettings exponential = with_atmosphere(AtmosphereModel::exponential, 0.95);
  EXPECT_EQ(atmosphere(exponential, 0.0).density_kg_m3, 1.225 * 0.95);
  EXPECT_NEAR(atmosphere(exponential, 7500.0).density_kg_m3, 1.225 * 0.95 / M_E, 1e-15);
  // c = sqrt(1.4 p / rho) of the model's own p and rho: 1.4 * 101325 / 1.225 at sea level.
  EXPECT_NEAR(atmosphere(exponential, 0.0).speed_of_sound_m_s, std::sqrt(1.4 * 101325.0 / 1.225), 1e-12);
  const EnvironmentSettings table = with_atmosphere(AtmosphereModel::table, 1.05);
  EXPECT_NEAR(atmosphere(table, 10000.0).density_kg_m3, 0.41 * 1.05, 1e-16);
  EXPECT_EQ(atmosphere(table, 10000.0).pressure_pa, 26500.0);
  EXPECT_EQ(atmosphere(with_atmosphere(AtmosphereModel::vacuum, 1.05), 0.0).density_kg_m3, 0.0);
}

// The planar right-hand side in the report's models is inlined separately
// (flight/flight_derivative.h); it must scale the density as the dispatched one does.
TEST(DensityScale, TheInlinedReportModelsScaleAsTheDispatchedOnes) {
  FlightPlan plan;
  plan.environment.density_scale = 1.1;
  StageModel stage;
  stage.initial_mass_kg = 100000.0;
  stage.mass_flow_kg_s = 500.0;
  stage.vacuum_thrust_n = 2.0e6;
  stage.thrust_ratio = 1.1;
  stage.reference_area_m2 = 7.0;
  const State x{450.0, 1.2, 9000.0, 3000.0};
  const State inlined = Rally6PlanarDerivative{}(plan, stage, 40.0, x);
  const State dispatched = PlanDerivative{}(plan, stage, 40.0, x);
  EXPECT_EQ(inlined.speed_m_s, dispatched.speed_m_s);
  EXPECT_EQ(inlined.flight_path_angle_rad, dispatched.flight_path_angle_rad);
  // Drag is the one term rho enters: D(1.1) = 1.1 D(1) to rounding.
  const ForceSample scaled = evaluate_forces(stage, plan.environment, 40.0, x);
  const ForceSample own = evaluate_forces(stage, EnvironmentSettings{}, 40.0, x);
  EXPECT_NEAR(scaled.drag_n, 1.1 * own.drag_n, 1e-14 * own.drag_n);
  EXPECT_EQ(scaled.mach, own.mach);
}

EnvironmentSettings windy(double wind_scale = 1.0) {
  EnvironmentSettings e;
  e.wind = std::make_shared<const WindSettings>(
      WindSettings{{{0.0, 0.0, 270.0 * kDeg}, {12000.0, 40.0, 260.0 * kDeg}}});
  e.wind_scale = wind_scale;
  return e;
}

TEST(Wind, LinearInAltitudeBetweenRowsTheFirstBelowNoneAbove) {
  const EnvironmentSettings e = windy();
  const WindSettings& w = *e.wind;
  const WindAtAltitude mid = wind_at_altitude(w, 6000.0);
  EXPECT_NEAR(mid.speed_m_s, 20.0, 1e-15 * 20.0);
  EXPECT_NEAR(mid.from_azimuth_rad, 265.0 * kDeg, 1e-15 * 265.0 * kDeg);
  EXPECT_EQ(wind_at_altitude(w, -100.0).speed_m_s, 0.0);
  EXPECT_EQ(wind_at_altitude(w, -100.0).from_azimuth_rad, 270.0 * kDeg);
  EXPECT_EQ(wind_at_altitude(w, 12000.0).speed_m_s, 40.0);
  EXPECT_EQ(wind_at_altitude(w, 12000.0).from_azimuth_rad, 260.0 * kDeg);
  EXPECT_EQ(wind_at_altitude(w, 12000.001).speed_m_s, 0.0);
  // One row: that wind from the ground up to it.
  const WindSettings one{{{5000.0, 10.0, 90.0 * kDeg}}};
  EXPECT_EQ(wind_at_altitude(one, 0.0).speed_m_s, 10.0);
  EXPECT_EQ(wind_at_altitude(one, 5000.0).speed_m_s, 10.0);
  EXPECT_EQ(wind_at_altitude(one, 5001.0).speed_m_s, 0.0);
}

Vec3 on_equator(const EnvironmentSettings& e, double altitude_m) { return {e.earth_radius_m + altitude_m, 0.0, 0.0}; }

TEST(Wind, AWindFromTheWestBlowsTowardTheEast) {
  const EnvironmentSettings e = windy();
  // At 12 km the wind is 40 m/s from 260 deg: toward 80 deg, east and a little north.
  const Vec3 w = wind_velocity_m_s(e, on_equator(e, 12000.0));
  EXPECT_NEAR(w.x, 0.0, 1e-12);
  EXPECT_NEAR(w.y, 40.0 * std::sin(80.0 * kDeg), 1e-12);
  EXPECT_NEAR(w.z, 40.0 * std::cos(80.0 * kDeg), 1e-12);
  // From 270 deg exactly: due east (a one-row table: that wind up to its altitude, 5 km).
  EnvironmentSettings west = e;
  west.wind = std::make_shared<const WindSettings>(WindSettings{{{5000.0, 25.0, 270.0 * kDeg}}});
  const Vec3 east = wind_velocity_m_s(west, on_equator(west, 1000.0));
  EXPECT_NEAR(east.y, 25.0, 1e-12);
  EXPECT_NEAR(east.z, 0.0, 1e-12 * 25.0);
  // From the north: toward the south.
  west.wind = std::make_shared<const WindSettings>(WindSettings{{{5000.0, 25.0, 0.0}}});
  const Vec3 south = wind_velocity_m_s(west, on_equator(west, 1000.0));
  EXPECT_EQ(south.y, 0.0);
  EXPECT_EQ(south.z, -25.0);
}

TEST(Wind, TheScaleMultipliesItAndNoneIsNoWind) {
  const Vec3 r = on_equator(windy(), 6000.0);
  const Vec3 w1 = wind_velocity_m_s(windy(1.0), r);
  const Vec3 w2 = wind_velocity_m_s(windy(2.5), r);
  EXPECT_NEAR(w2.y, 2.5 * w1.y, 1e-14 * std::fabs(w2.y));
  EXPECT_NEAR(w2.z, 2.5 * w1.z, 1e-14 * std::fabs(w2.z));
  EXPECT_TRUE(flies_wind(windy()));
  EXPECT_FALSE(flies_wind(windy(0.0)));
  EXPECT_FALSE(flies_wind(EnvironmentSettings{}));
  EnvironmentSettings calm;
  calm.wind = std::make_shared<const WindSettings>(WindSettings{{{0.0, 0.0, 0.0}, {9000.0, 0.0, 1.0}}});
  EXPECT_FALSE(flies_wind(calm));
  EXPECT_TRUE(wind_edges_m(calm).empty());  // so a calm table steps as no table does
  EXPECT_EQ(wind_edges_m(windy()), (std::vector<double>{0.0, 12000.0}));
}

TEST(Wind, TheAirRelativeVelocitySubtractsIt) {
  const EnvironmentSettings e = windy();
  const Vec3 r = on_equator(e, 6000.0);
  // 300 m/s east relative to the ground: v = omega x r + 300 y.
  const EciState x{r, cross(earth_rate(e), r) + Vec3{0.0, 300.0, 0.0}, 0.0};
  const Vec3 w = wind_velocity_m_s(e, r);
  const Vec3 v_rel = air_velocity(e, x);
  EXPECT_NEAR(v_rel.y, 300.0 - w.y, 1e-12);
  EXPECT_NEAR(v_rel.z, -w.z, 1e-12);
  EXPECT_NEAR(w.y, 20.0 * std::sin(85.0 * kDeg), 1e-12);  // 20 m/s from 265 deg at 6 km
  const Vec3 ground = ground_velocity(e, x);
  EXPECT_NEAR(ground.y, 300.0, 1e-12);
  // Without a table v_rel is v - omega x r bit for bit.
  const EnvironmentSettings still;
  EXPECT_EQ(air_velocity(still, x).y, (x.velocity_m_s - cross(earth_rate(still), r)).y);
}

TEST(Wind, ChangesTheDynamicPressureAsPredicted) {
  EnvironmentSettings e;
  e.wind = std::make_shared<const WindSettings>(WindSettings{{{0.0, 0.0, 270.0 * kDeg}, {12000.0, 40.0, 270.0 * kDeg}}});
  const Vec3 r = on_equator(e, 6000.0);
  const EciState x{r, cross(earth_rate(e), r) + Vec3{0.0, 300.0, 0.0}, 0.0};
  StageModel stage;
  stage.initial_mass_kg = 50000.0;
  stage.vacuum_thrust_n = 1.0e6;
  stage.reference_area_m2 = 7.0;
  const LaunchFrame frame = launch_frame(0.0, 0.0, 90.0 * kDeg, e.earth_radius_m);
  const EciForceSample f = eci_forces(stage, e, frame, 10.0, x, false);
  const AtmosphereSample air = rally6_atmosphere(6000.0);
  const double v_rel = 280.0;  // 300 east less the 20 m/s the wind blows east at 6 km
  EXPECT_NEAR(f.dynamic_pressure_pa, air.density_kg_m3 * v_rel * v_rel / 2.0, 1e-14 * f.dynamic_pressure_pa);
  EXPECT_NEAR(f.mach, v_rel / air.speed_of_sound_m_s, 1e-14);
  // The gravity turn flies along v_rel: still due east, so alpha = 0.
  EXPECT_NEAR(f.alpha_rad, 0.0, 1e-12);
  // The planar view the flight loops and the outputs see is air-relative too.
  const State view = eci_planar_view(e, x);
  EXPECT_NEAR(view.speed_m_s, v_rel, 1e-9);
}

TEST(Wind, ThePitchOverSetsTheAirRelativeFlightPathAngle) {
  const EnvironmentSettings e = windy();
  const LaunchFrame frame = launch_frame(28.5 * kDeg, -80.6 * kDeg, 90.0 * kDeg, e.earth_radius_m);
  EciState x = eci_launch_state(e, frame);
  x.position_m = (1.0 + 3000.0 / e.earth_radius_m) * x.position_m;  // 3 km up, rising at 150 m/s
  x.velocity_m_s = cross(earth_rate(e), x.position_m) + 150.0 * frame.up;
  const double speed = norm(air_velocity(e, x));
  eci_pitch_over(e, frame, 88.0 * kDeg, x);
  const State view = eci_planar_view(e, x);
  EXPECT_NEAR(view.flight_path_angle_rad, 88.0 * kDeg, 1e-12);
  EXPECT_NEAR(view.speed_m_s, speed, 1e-9);
  EXPECT_NEAR(dot(air_velocity(e, x), frame.plane_normal), 0.0, 1e-9);  // in the launch plane
}

// dw/dt along the motion (the loss budget's wind term, physics/wind.h) against the central
// difference of w itself along a straight path r0 + v t, off the rows. The difference's error is
// (dt^2 / 6) w''' (measured: 6e-7 m/s^2 at dt = 0.1 s, 6e-9 at 0.01 s, so 6e-11 at the 1e-3 s
// used) and its rounding 1e-16 |w| / dt = 2e-12; 1e-8 of |w'| = 0.5 m/s^2 holds both, while the
// frame's turning term alone (|w| |v_horizontal| / r = 0.02 m/s^2) is 4e6 times that.
TEST(Wind, ItsRateAlongTheMotionIsTheDerivativeOfW) {
  const EnvironmentSettings e = windy();
  const Vec3 r0{4.0e6, 3.0e6, 3.2e6};  // about 33 deg N, altitude ~ 5 km off the rows
  const Vec3 r = (e.earth_radius_m + 5000.0) / norm(r0) * r0;
  const LocalFrame local = local_frame(r);
  const Vec3 v = 150.0 * local.up + 6000.0 * local.east + 3000.0 * local.north;
  const double dt = 1e-3;
  const Vec3 ahead = wind_velocity_m_s(e, r + dt * v);
  const Vec3 behind = wind_velocity_m_s(e, r - dt * v);
  const Vec3 numeric = (ahead - behind) / (2.0 * dt);
  const Vec3 exact = wind_rate_m_s2(e, r, v);
  EXPECT_GT(norm(exact), 0.01);
  EXPECT_LT(norm(exact - numeric), 1e-8 * norm(exact)) << exact.x << " " << exact.y << " " << exact.z;
  EXPECT_EQ(norm(wind_rate_m_s2(EnvironmentSettings{}, r, v)), 0.0);
}

}  // namespace
}  // namespace ascent
