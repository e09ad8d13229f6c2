// UPFG (guidance/upfg.h, guidance/upfg_guidance.h) against closed forms.
//
//  * The thrust integrals of Block 4 against their definitions, integrated by composite
//    Simpson's rule with 20000 panels per burn (error ~1e-14 relative for the smooth
//    a_T = v_e / (tau - t)): 1e-9 relative.
//  * The linear-tangent law in a uniform field: with gravity a constant vector g and a constant
//    thrust acceleration, steering b(t) = unit(lambda + lambda_dot t) is the optimal law, and its
//    burn from rest gives the velocity v = int a b dt + g t in closed form for a planar law
//    (tan theta = tan theta0 - c t; Bryson & Ho, Applied Optimal Control, Sec. 2.7). Checked:
//    UpfgSteering::direction has exactly that tangent, linear in t.
//  * A vacuum burn from a circular orbit to a higher one, flown closed-loop by a test-local RK4
//    (step 0.02 s, cycle 1 s, cutoff landed exactly where the time to go reaches 0): the cutoff
//    orbit's perigee and apogee (from the flown state's two-body elements: a = 1/(2/r - v^2/mu),
//    e from the eccentricity vector) against the target's, within 0.1 km (the insertion
//    requirement), the flight-path angle at cutoff within 1e-4 rad (insertion at perigee), the
//    plane within 1e-6 rad. The same with the flown thrust and mass flow 0.95 of what guidance is
//    told (the contract's thrust_scale) and with two burns (stage 2 then stage 3).
//  * Failures: a burn too short for the target is seen by the flier as burning out with v_go
//    left; a target plane the position cannot lie in is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "guidance/upfg.h"
#include "guidance/upfg_guidance.h"

namespace ascent {
namespace {

constexpr double mu = 3.986012e14;
constexpr double R = 6378145.0;

TEST(UpfgThrustIntegrals, MatchTheirDefinitionsOverTwoBurns) {
  const std::vector<double> tau{400.0, 300.0}, ve{3000.0, 3400.0}, tb{150.0, 120.0};
  const double T = tb[0] + tb[1];
  const auto a = [&](double t) { return t < tb[0] ? ve[0] / (tau[0] - t) : ve[1] / (tau[1] - (t - tb[0])); };
  double L = 0, J = 0, S = 0, Q = 0, P = 0, H = 0;
  const int n = 20000;
  for (int burn = 0; burn < 2; ++burn) {
    const double t0 = burn == 0 ? 0.0 : tb[0], h = tb[burn] / n;
    for (int k = 0; k <= n; ++k) {
      const double t = t0 + k * h + (burn == 1 && k == 0 ? 1e-12 : 0.0);  // stage 2's side of the edge
      const double w = (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0)) * h / 3.0;
      const double at = a(t == tb[0] && burn == 0 ? t - 1e-12 : t);
      L += w * at;
      J += w * at * t;
      S += w * (T - t) * at;
      Q += w * (T - t) * t * at;
      P += w * (T - t) * t * t * at;
      H += w * t * t * at;
    }
  }
  const ThrustIntegrals k = thrust_integrals(tau, ve, tb);
  EXPECT_NEAR(k.L / L, 1.0, 1e-9);
  EXPECT_NEAR(k.J / J, 1.0, 1e-9);
  EXPECT_NEAR(k.S / S, 1.0, 1e-9);
  EXPECT_NEAR(k.Q / Q, 1.0, 1e-9);
  EXPECT_NEAR(k.P / P, 1.0, 1e-9);
  EXPECT_NEAR(k.H / H, 1.0, 1e-9);
}

TEST(UpfgSteering, IsTheLinearTangentLaw) {
  // lambda along x (horizontal), lambda_dot along z (up): the pitch theta above x has
  // tan theta = (lambda_z + lambda_dot t) / lambda_x, linear in time, as the uniform-field optimum.
  UpfgSteering s;
  s.lambda = {2.0, 0.0, 0.5};
  s.lambda_dot = {0.0, 0.0, -0.01};
  s.time_s = 100.0;
  for (const double t : {100.0, 130.0, 180.0, 260.0}) {
    const Vec3 b = s.direction(t);
    EXPECT_NEAR(norm(b), 1.0, 1e-15);
    EXPECT_NEAR(b.z / b.x, (0.5 - 0.01 * (t - 100.0)) / 2.0, 1e-14) << t;
    EXPECT_EQ(b.y, 0.0);
  }
}

struct Orbit {
  double perigee_km, apogee_km, flight_path_angle_rad, inclination_rad;
};

Orbit orbit_of(const Vec3& r, const Vec3& v) {
  const double rn = norm(r);
  const double a = 1.0 / (2.0 / rn - dot(v, v) / mu);
  const Vec3 e_vec = (1.0 / mu) * ((dot(v, v) - mu / rn) * r - dot(r, v) * v);
  const double e = norm(e_vec);
  const Vec3 h = cross(r, v);
  return {(a * (1 - e) - R) / 1e3, (a * (1 + e) - R) / 1e3, std::asin(dot(r, v) / (rn * norm(v))),
          std::acos(h.z / norm(h))};
}

struct Burn {
  double thrust_n, ve_m_s, mass_kg, duration_s;
};

struct FlownBurn {
  bool inserted = false;    // cut off by guidance
  bool burned_out = false;  // reached the end of the last burn first
  std::string failure;
  double cutoff_time_s = 0.0, velocity_to_go_m_s = 0.0;
  Vec3 r, v;
  int cycles = 0;
};

// Flies `burns` (stated) from (r, v) with flown thrust and mass flow `scale` times the stated,
// guided by UPFG to `target` each `cycle_s`, by RK4 in steps of at most `h`.
FlownBurn fly_guided(std::vector<Burn> burns, double scale, const UpfgTarget& target, Vec3 r, Vec3 v,
                     double cycle_s = 1.0, double h = 0.02) {
  UpfgGuidance guidance(mu, target);
  FlownBurn out;
  double t = 0.0;
  for (std::size_t i = 0; i < burns.size(); ++i) {
    const Burn& b = burns[i];
    const double flow = scale * b.thrust_n / b.ve_m_s;  // flown
    const double start = t;
    const auto accel = [&](double tt, const Vec3& rr) {
      const double m = b.mass_kg - flow * (tt - start);
      const double rn = norm(rr);
      return (-mu / (rn * rn * rn)) * rr + (scale * b.thrust_n / m) * guidance.direction(tt);
    };
    double next_cycle = t;
    const double end = start + b.duration_s;
    while (t < end) {
      if (t >= next_cycle - 1e-9 && !guidance.runs_cycle(t)) next_cycle = t + cycle_s;
      if (t >= next_cycle - 1e-9) {
        UpfgVehicle now{t, r, v, scale * b.thrust_n / (b.mass_kg - flow * (t - start)), {}};
        for (std::size_t j = i; j < burns.size(); ++j)
          now.burns.push_back({burns[j].thrust_n, burns[j].ve_m_s, burns[j].mass_kg,
                               j == i ? burns[j].duration_s - (t - start) : burns[j].duration_s});
        if (!guidance.update(now)) {
          out.failure = guidance.failure() + " at t = " + std::to_string(t);
          return out;
        }
        next_cycle = t + cycle_s;
      }
      const double cutoff = t + guidance.time_to_go(t);
      double stop = std::min({t + h, next_cycle, end});
      const bool cuts = cutoff <= stop;
      if (cuts) stop = cutoff;
      const double dt = stop - t;
      // RK4 on (r, v).
      const Vec3 k1r = v, k1v = accel(t, r);
      const Vec3 k2r = v + 0.5 * dt * k1v, k2v = accel(t + 0.5 * dt, r + 0.5 * dt * k1r);
      const Vec3 k3r = v + 0.5 * dt * k2v, k3v = accel(t + 0.5 * dt, r + 0.5 * dt * k2r);
      const Vec3 k4r = v + dt * k3v, k4v = accel(t + dt, r + dt * k3r);
      r = r + (dt / 6.0) * (k1r + 2.0 * k2r + 2.0 * k3r + k4r);
      v = v + (dt / 6.0) * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
      t = stop;
      if (cuts) {
        out.inserted = true;
        out.cutoff_time_s = t;
        out.r = r;
        out.v = v;
        out.cycles = guidance.cycles();
        return out;
      }
    }
  }
  out.burned_out = true;
  out.velocity_to_go_m_s = guidance.velocity_to_go_m_s();
  out.r = r;
  out.v = v;
  return out;
}

UpfgTarget target_orbit(double perigee_km, double apogee_km, const Vec3& normal) {
  const double rp = R + perigee_km * 1e3, ra = R + apogee_km * 1e3;
  return {rp, std::sqrt(mu * (2.0 / rp - 2.0 / (rp + ra))), 0.0, unit(normal)};
}

// A circular orbit at 180 km inclined 28.5 deg, at its ascending node.
Vec3 circular_position() { return {R + 180e3, 0.0, 0.0}; }
Vec3 circular_velocity() {
  const double vc = std::sqrt(mu / (R + 180e3));
  return {0.0, vc * std::cos(28.5 * M_PI / 180), vc * std::sin(28.5 * M_PI / 180)};
}
// An upper stage's start: 150 km up, 6.6 km/s, climbing at 1 deg, in the same plane.
Vec3 suborbital_position() { return {R + 150e3, 0.0, 0.0}; }
Vec3 suborbital_velocity() {
  const double g = 1.0 * M_PI / 180, v = 6600.0;
  return {v * std::sin(g), v * std::cos(g) * std::cos(28.5 * M_PI / 180), v * std::cos(g) * std::sin(28.5 * M_PI / 180)};
}

void expect_inserted(const FlownBurn& f, const UpfgTarget& target, double perigee_km, double apogee_km) {
  ASSERT_TRUE(f.inserted) << f.failure << (f.burned_out ? " (burned out)" : "");
  const Orbit o = orbit_of(f.r, f.v);
  std::printf("inserted at %.3f s: perigee %+.4f km apogee %+.4f km gamma %.2e rad\n", f.cutoff_time_s,
              o.perigee_km - perigee_km, o.apogee_km - apogee_km, o.flight_path_angle_rad);
  EXPECT_NEAR(o.perigee_km, perigee_km, 0.1);
  EXPECT_NEAR(o.apogee_km, apogee_km, 0.1);
  EXPECT_NEAR(o.flight_path_angle_rad, 0.0, 1e-4);
  EXPECT_NEAR(dot(unit(cross(f.r, f.v)), target.normal), 1.0, 1e-12);  // within 1.4e-6 rad
}

const Burn upper_stage{60e3, 3200.0, 8000.0, 300.0};  // 7.5 m/s^2 at ignition, tau = 427 s

TEST(UpfgClosedLoop, VacuumBurnFromACircularOrbitInsertsIntoTheHigherOne) {
  // From 180 km circular to 180 x 600 km, inserted at its perigee: Hohmann's first burn,
  // dv = v_c (sqrt(2 r2 / (r1 + r2)) - 1) (BMW Sec. 6.3), which the rocket equation turns into
  // t = tau (1 - exp(-dv / v_e)); the finite burn of ~16 s over 1 deg of arc costs ~1e-4 more.
  const Vec3 normal = cross(circular_position(), circular_velocity());
  const UpfgTarget target = target_orbit(180.0, 600.0, normal);
  const FlownBurn f = fly_guided({upper_stage}, 1.0, target, circular_position(), circular_velocity());
  expect_inserted(f, target, 180.0, 600.0);
  const double r1 = R + 180e3, r2 = R + 600e3;
  const double dv = std::sqrt(mu / r1) * (std::sqrt(2 * r2 / (r1 + r2)) - 1.0);
  const double tau = upper_stage.ve_m_s * upper_stage.mass_kg / upper_stage.thrust_n;
  const double impulsive = tau * (1.0 - std::exp(-dv / upper_stage.ve_m_s));
  EXPECT_NEAR(f.cutoff_time_s / impulsive, 1.0, 1e-3);
  EXPECT_GT(f.cycles, 10);
}

TEST(UpfgClosedLoop, AnUpperStageClimbsIntoItsTargetOrbit) {
  const UpfgTarget target = target_orbit(200.0, 400.0, cross(suborbital_position(), suborbital_velocity()));
  const FlownBurn f = fly_guided({upper_stage}, 1.0, target, suborbital_position(), suborbital_velocity());
  expect_inserted(f, target, 200.0, 400.0);
}

TEST(UpfgClosedLoop, ThrustScaledBy095StillInserts) {
  const UpfgTarget target = target_orbit(200.0, 400.0, cross(suborbital_position(), suborbital_velocity()));
  const FlownBurn nominal = fly_guided({upper_stage}, 1.0, target, suborbital_position(), suborbital_velocity());
  const FlownBurn f = fly_guided({upper_stage}, 0.95, target, suborbital_position(), suborbital_velocity());
  expect_inserted(f, target, 200.0, 400.0);
  // Less thrust, the same Isp: about the same propellant, burned over a longer time.
  EXPECT_GT(f.cutoff_time_s, nominal.cutoff_time_s * 1.04);
}

TEST(UpfgClosedLoop, TwoBurnsInSequenceInsert) {
  // A plane change besides: the target plane is 1 deg off the start's.
  const double i = 29.5 * M_PI / 180;
  const UpfgTarget target = target_orbit(200.0, 300.0, {0.0, -std::sin(i), std::cos(i)});
  const FlownBurn f = fly_guided({{90e3, 3000.0, 12000.0, 60.0}, upper_stage}, 1.0, target, suborbital_position(),
                                 suborbital_velocity());
  expect_inserted(f, target, 200.0, 300.0);
  EXPECT_GT(f.cutoff_time_s, 60.0);  // into the second burn
}

TEST(UpfgClosedLoop, ABurnTooShortBurnsOutWithVelocityToGo) {
  const UpfgTarget target = target_orbit(200.0, 400.0, cross(suborbital_position(), suborbital_velocity()));
  const FlownBurn f = fly_guided({{60e3, 3200.0, 8000.0, 60.0}}, 1.0, target, suborbital_position(), suborbital_velocity());
  EXPECT_FALSE(f.inserted);
  EXPECT_TRUE(f.burned_out);
  EXPECT_GT(f.velocity_to_go_m_s, 300.0);
}

TEST(UpfgCycle, NotConvergingIsAFailureWithItsReason) {
  // The first cycle of the climb needs ~20 passes to settle to 1e-4; allowed 3 it must say so.
  const UpfgTarget target = target_orbit(200.0, 400.0, cross(suborbital_position(), suborbital_velocity()));
  const UpfgVehicle now{0.0, suborbital_position(), suborbital_velocity(), upper_stage.thrust_n / upper_stage.mass_kg,
                        {{upper_stage.thrust_n, upper_stage.ve_m_s, upper_stage.mass_kg, upper_stage.duration_s}}};
  const UpfgCycle c = upfg_cycle(mu, now, target, upfg_first_memory(mu, now, target), 3);
  EXPECT_FALSE(c.ok);
  EXPECT_EQ(c.failure, "did not converge in 3 iterations");
  EXPECT_TRUE(upfg_cycle(mu, now, target, upfg_first_memory(mu, now, target)).ok);
}

TEST(UpfgTargetPlane, ChoosesThePlaneNearerTheVelocityAndRefusesTheUnreachable) {
  // At latitude 28.5 deg, longitude 0: a 51.6 deg plane, moving north-east or south-east.
  const double lat = 28.5 * M_PI / 180, inc = 51.6 * M_PI / 180;
  const Vec3 r{R * std::cos(lat), 0.0, R * std::sin(lat)};
  const Vec3 east{0, 1, 0}, north{-std::sin(lat), 0.0, std::cos(lat)};
  Vec3 h;
  ASSERT_TRUE(target_plane_normal(r, 7000.0 * unit(east + 0.3 * north), inc, h));
  EXPECT_NEAR(h.z, std::cos(inc), 1e-15);
  EXPECT_NEAR(dot(h, r), 0.0, 1e-6);
  const Vec3 motion = cross(h, unit(r));
  EXPECT_GT(dot(motion, north), 0.0);  // the ascending pass
  // Heading: sin beta = cos i / cos lat (spherical trigonometry, the launch-azimuth formula).
  EXPECT_NEAR(dot(motion, east), std::cos(inc) / std::cos(lat), 1e-15);
  ASSERT_TRUE(target_plane_normal(r, 7000.0 * unit(east - 0.3 * north), inc, h));
  EXPECT_LT(dot(cross(h, unit(r)), north), 0.0);  // the descending pass
  EXPECT_FALSE(target_plane_normal(r, 7000.0 * east, 20.0 * M_PI / 180, h));
}

}  // namespace
}  // namespace ascent
