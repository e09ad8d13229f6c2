// The 3-D flight over the rotating Earth, with a pitch-over, a tilt window, lift and a coast,
// against a second implementation written here from the contract (interface.md, "3-D flight over
// a rotating Earth" and "More models"), not from src/physics: the same frames, launch state,
// steering, forces and pitch-over, integrated by classical RK4 at 1/64 s, its steps landed on
// every break point (the pitch-over, the tilt window's ends, the stage end). The mission is the
// gravity-turn fixture (tests/fixtures/good/rotating-earth-gravity-turn.yaml) with its pitch-over
// at 9 s instead of at 130 m (no event to locate here), flown by ascent with dopri5 at 1e-12.
// cli.reflight checks the same flights against scipy's DOP853; this one runs without Python. Tried
// by hand, it fails when omega x r is dropped from the launch state, the aerodynamics, the steering
// or the pitch-over (tests/unit/physics/rotation_sites_test.cpp lists the mutations).
// Tolerances: halving the reference's step moves its stage ends by 1.0e-11 relative in v (held
// below 1e-10), and ascent's dopri5 at 1e-12 is converged as far, so the stage ends must agree to
// 1e-9 relative in r and v (measured 2.9e-12 in r, 5.7e-11 in v).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "flight/flight_plan.h"
#include "flight/fly.h"
#include "loader/load_mission.h"
#include "solve/trial_flights.h"

namespace ascent {
namespace {

constexpr double kDeg = M_PI / 180.0;

MissionSettings timed_gravity_turn() {
  MissionSettings m =
      load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/tests/fixtures/good/rotating-earth-gravity-turn.yaml");
  m.launch.pitch_over = PitchOverSettings{std::nullopt, 9.0, 89.85 * kDeg};
  m.integrator.output_step_s.reset();
  return m;
}

// The contract's model, on its own.
struct Reference {
  const MissionSettings& m;
  Vec3 omega{0.0, 0.0, m.environment.rotation_rate_rad_s};
  double R = m.environment.earth_radius_m;
  Vec3 u0, p;  // the pad's vertical; the launch plane's normal u0 x h0
  bool rising = true;

  explicit Reference(const MissionSettings& mission) : m(mission) {
    const double lat = m.launch_site->latitude_rad, lon = m.launch_site->longitude_rad;
    const double az = m.launch_site->azimuths_rad.front();
    u0 = {std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
    const Vec3 e0 = unit(cross({0.0, 0.0, 1.0}, u0));
    const Vec3 n0 = cross(u0, e0);
    p = cross(u0, std::sin(az) * e0 + std::cos(az) * n0);
  }

  // r' = v; v' = -mu r/|r|^3 + (T b - D v_rel/|v_rel| + L w)/M at stage time tau.
  void derivative(const StageSettings& s, double tau, const Vec3& r, const Vec3& v, Vec3& dr, Vec3& dv) const {
    const double radius = norm(r);
    const double h = radius - R;
    const ExponentialAtmosphereSettings& air = m.environment.exponential_atmosphere;
    const double rho = air.density_kg_m3 * std::exp(-h / air.scale_height_m);
    const double pressure = m.environment.sea_level_pressure_pa * std::exp(-h / air.scale_height_m);
    const double x = s.thrust_ratio;
    const double thrust = s.vacuum_thrust_n * (1.0 - (x - 1.0) / x * pressure / m.environment.sea_level_pressure_pa);
    const double mass = s.initial_mass_kg - s.mass_flow_kg_s * tau;
    const Vec3 v_rel = v - cross(omega, r);
    const Vec3 u = r / radius;
    Vec3 b = u;  // the vertical rise
    if (!rising) {
      const Vec3 v_p = v_rel - dot(v_rel, p) * p;
      const Vec3 along = unit(v_p);
      double alpha = 0.0;
      if (s.tilt && tau > s.tilt->start_s && tau <= s.tilt->start_s + s.tilt->duration_s) {
        const double t = tau - s.tilt->start_s;  // Eq. (18)
        alpha = s.tilt->amplitude_rad_s * t * (1.0 - t / s.tilt->duration_s);
      }
      b = std::cos(alpha) * along - std::sin(alpha) * cross(p, along);
    }
    Vec3 force = thrust * b;
    const double speed = norm(v_rel);
    if (speed > 0.0) {
      const Vec3 flow = v_rel / speed;
      const double q_s = rho * speed * speed / 2.0 * M_PI * s.diameter_m * s.diameter_m / 4.0;
      const ConstantAerodynamicsSettings& aero = m.environment.constant_aerodynamics;
      force = force - aero.drag_coefficient * q_s * flow;
      const Vec3 normal = b - dot(b, flow) * flow;
      if (norm(normal) > 0.0) force = force + aero.lift_slope_per_rad * q_s * norm(cross(b, flow)) * unit(normal);
    }
    dr = v;
    dv = (-m.environment.gravitational_parameter_m3_s2 / (radius * radius * radius)) * r + force / mass;
  }

  void kick(const Vec3& r, Vec3& v) {
    const Vec3 spin = cross(omega, r);
    const double speed = norm(v - spin);
    const Vec3 u = unit(r);
    const Vec3 d = unit(cross(p, u));
    const double gamma = m.launch.pitch_over->flight_path_angle_rad;
    v = speed * (std::cos(gamma) * d + std::sin(gamma) * u) + spin;
    rising = false;
  }

  // Stage ends (r, v), RK4 at steps of about h_s, landed on the break points.
  std::vector<std::pair<Vec3, Vec3>> fly(double h_s) {
    Vec3 r = R * u0;
    Vec3 v = cross(omega, r);
    double t0 = 0.0;
    std::vector<std::pair<Vec3, Vec3>> ends;
    for (const StageSettings& s : m.stages) {
      std::vector<double> breaks{0.0, s.duration_s};
      const double kick_at = *m.launch.pitch_over->time_s - t0;
      if (kick_at > 0.0 && kick_at < s.duration_s) breaks.push_back(kick_at);
      if (s.tilt) breaks.insert(breaks.end(), {s.tilt->start_s, s.tilt->start_s + s.tilt->duration_s});
      std::sort(breaks.begin(), breaks.end());
      for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
        if (rising && t0 + breaks[k] >= *m.launch.pitch_over->time_s) kick(r, v);
        const int n = static_cast<int>(std::ceil((breaks[k + 1] - breaks[k]) / h_s));
        const double h = (breaks[k + 1] - breaks[k]) / n;
        for (int i = 0; i < n; ++i) {
          const double tau = breaks[k] + i * h;
          Vec3 r1, v1, r2, v2, r3, v3, r4, v4;
          derivative(s, tau, r, v, r1, v1);
          derivative(s, tau + h / 2, r + (h / 2) * r1, v + (h / 2) * v1, r2, v2);
          derivative(s, tau + h / 2, r + (h / 2) * r2, v + (h / 2) * v2, r3, v3);
          derivative(s, tau + h, r + h * r3, v + h * v3, r4, v4);
          r = r + (h / 6) * (r1 + 2.0 * r2 + 2.0 * r3 + r4);
          v = v + (h / 6) * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
        }
      }
      t0 += s.duration_s;
      ends.emplace_back(r, v);
    }
    return ends;
  }
};

TEST(RotatingFlightReference, APitchOverATiltAndLiftOverTheTurningEarthAgreeWithASecondImplementation) {
  const MissionSettings m = timed_gravity_turn();
  ASSERT_GT(m.environment.rotation_rate_rad_s, 7e-5);
  ASSERT_GT(m.environment.constant_aerodynamics.lift_slope_per_rad, 0.0);
  const FlightPlan plan = make_flight_plan(m, m.stages);
  std::vector<StateRecord> flown(m.stages.size());
  const FlightOutcome outcome = fly_model(plan, 0, m.stages.size() - 1, FlightStart{},
                                          [&](std::size_t i, double stage_time_s, double time_s, const auto& x) {
                                            flown[i] = state_record(plan, i, stage_time_s, time_s, x);
                                          });
  ASSERT_EQ(outcome.termination, Termination::ok);
  const auto reference = Reference(m).fly(1.0 / 64.0);
  const auto finer = Reference(m).fly(1.0 / 128.0);
  for (std::size_t i = 0; i < m.stages.size(); ++i) {
    SCOPED_TRACE(m.stages[i].id);
    const auto& [r, v] = reference[i];
    EXPECT_LT(norm(finer[i].first - r), 1e-10 * norm(r)) << "the reference is converged";
    EXPECT_LT(norm(finer[i].second - v), 1e-10 * norm(v)) << "the reference is converged";
    EXPECT_LT(norm(flown[i].position_m - r), 1e-9 * norm(r));
    EXPECT_LT(norm(flown[i].velocity_m_s - v), 1e-9 * norm(v));
  }
  // The flight is one the rotation shapes: 96 km off the launch plane at the end.
  EXPECT_LT(flown.back().crossrange_m, -50e3);
}

}  // namespace
}  // namespace ascent
