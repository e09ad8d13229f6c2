// The classic gravity turn (missions/gravity-turn/): a 68 t single stage, lift-off thrust-to-weight
// 1.4, I_sp 390 s, 5 m diameter, C_D 0.5, rho = 1.225 e^(-h / 7.5 km), vertical rise to 130 m,
// pitch-over to 89.85 deg, then alpha = 0 to burnout at a mass ratio of 7.
//
// Where the reference values come from: an independent integration written here from the
// equations alone, sharing no code with ascent: the point-mass equations over a spherical,
// non-rotating Earth with inverse-square gravity (the report's Eq. 16, 17, 19, 20 with alpha = 0:
// v' = (T - D)/m - g sin(psi), psi' = -(g/v - v/r) cos(psi), y' = v sin(psi),
// x' = v cos(psi) R/r), constant thrust, D = rho v^2 C_D S / 2. The vertical rise (psi = pi/2,
// so only v and y move) is integrated by RK4 until y passes 130 m, the crossing found by the secant
// method on the length of the last RK4 step (to 1e-13 s), psi set, and the turn integrated by RK4
// with the same step to burnout. Run with steps of 1/32 and 1/64 s: they agree to ~1e-11
// relative (measured, printed), so the 1/64 s run is exact to far below what is compared.
//
// Tolerances: the mission flies dopri5 at tolerance 1e-10, whose global error on this smooth
// problem is a few 1e-10 relative (measured, printed): asserted 1e-8 relative on speed, altitude
// and range, 1e-8 rad on psi. The mission files' expect blocks hold the reference values printed
// here, with their own tolerances (see their descriptions); `ascent check` holds them to those.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "loader/load_mission.h"
#include "solve/solve_mission.h"

namespace {

// The example's numbers, in SI.
constexpr double kMu = 3.986012e14, kEarthRadius = 6378145.0;  // ascent's defaults (the report's)
constexpr double kG0 = 9.80665;
constexpr double kInitialMass = 68000.0;
constexpr double kThrust = 1.4 * kInitialMass * kG0;
constexpr double kIsp = 390.0;
constexpr double kMassFlow = kThrust / (kIsp * kG0);
constexpr double kBurnTime = (kInitialMass - kInitialMass / 7.0) / kMassFlow;
constexpr double kArea = M_PI * 2.5 * 2.5;
constexpr double kDragCoefficient = 0.5;
constexpr double kPitchOverAltitude = 130.0;
constexpr double kPitchOverAngle = 89.85 * M_PI / 180.0;

struct S {
  double v, psi, y, x;
};
S operator+(S a, S b) { return {a.v + b.v, a.psi + b.psi, a.y + b.y, a.x + b.x}; }
S operator*(double k, S a) { return {k * a.v, k * a.psi, k * a.y, k * a.x}; }

S rhs(double t, const S& s, bool vertical) {
  const double m = kInitialMass - kMassFlow * t;
  const double r = kEarthRadius + s.y;
  const double g = kMu / (r * r);
  const double rho = 1.225 * std::exp(-s.y / 7500.0);
  const double drag = 0.5 * rho * s.v * s.v * kDragCoefficient * kArea;
  const double dv = (kThrust - drag) / m - g * (vertical ? 1.0 : std::sin(s.psi));
  if (vertical) return {dv, 0.0, s.v, 0.0};
  return {dv, -(g / s.v - s.v / r) * std::cos(s.psi), s.v * std::sin(s.psi), s.v * std::cos(s.psi) * kEarthRadius / r};
}

S rk4(double t, const S& s, double h, bool vertical) {
  const S k1 = h * rhs(t, s, vertical);
  const S k2 = h * rhs(t + h / 2, s + 0.5 * k1, vertical);
  const S k3 = h * rhs(t + h / 2, s + 0.5 * k2, vertical);
  const S k4 = h * rhs(t + h, s + k3, vertical);
  return s + (1.0 / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

S reference_burnout(double h) {
  S s{0.0, M_PI / 2, 0.0, 0.0};
  double t = 0.0;
  // The vertical rise, step by step until the next step would pass 130 m.
  while (rk4(t, s, h, true).y < kPitchOverAltitude) {
    s = rk4(t, s, h, true);
    t += h;
  }
  // The last piece of the rise: the step length that ends at 130 m, by the secant method.
  double a = 0.0, fa = s.y - kPitchOverAltitude, b = h, fb = rk4(t, s, h, true).y - kPitchOverAltitude;
  for (int i = 0; i < 100 && std::fabs(b - a) > 1e-13; ++i) {
    const double c = b - fb * (b - a) / (fb - fa);
    a = b;
    fa = fb;
    b = c;
    fb = rk4(t, s, b, true).y - kPitchOverAltitude;
  }
  s = rk4(t, s, b, true);
  t += b;
  s.psi = kPitchOverAngle;
  // The turn, to burnout.
  while (t < kBurnTime) {
    const double step = std::min(h, kBurnTime - t);
    s = rk4(t, s, step, false);
    t += step;
  }
  return s;
}

TEST(GravityTurn, TheMissionAgreesWithAnIndependentIntegration) {
  const S coarse = reference_burnout(1.0 / 32.0), ref = reference_burnout(1.0 / 64.0);
  std::printf("[ reference (RK4, h = 1/64 s) at burnout t = %.6f s: v %.10f m/s, psi %.12f rad, y %.6f m, x %.6f m ]\n",
              kBurnTime, ref.v, ref.psi, ref.y, ref.x);
  std::printf("[ h = 1/32 s against 1/64 s: dv/v %.1e, dy/y %.1e, dx/x %.1e, dpsi %.1e ]\n",
              std::fabs(coarse.v - ref.v) / ref.v, std::fabs(coarse.y - ref.y) / ref.y, std::fabs(coarse.x - ref.x) / ref.x,
              std::fabs(coarse.psi - ref.psi));
  ASSERT_LT(std::fabs(coarse.v - ref.v) / ref.v, 1e-9);  // the reference is converged

  for (const char* file : {"classic.yaml", "classic-rk4-split.yaml"}) {
    SCOPED_TRACE(file);
    const ascent::MissionSettings mission =
        ascent::load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/missions/gravity-turn/" + file);
    const ascent::Summary summary = ascent::solve_mission(mission);
    ASSERT_TRUE(summary.ok()) << summary.reason;
    const ascent::StateRecord& f = *summary.final;
    std::printf("[ %s: dv/v %.1e, dy/y %.1e, dx/x %.1e, dpsi %.1e ]\n", file, std::fabs(f.speed_m_s - ref.v) / ref.v,
                std::fabs(f.altitude_m - ref.y) / ref.y, std::fabs(f.range_m - ref.x) / ref.x,
                std::fabs(f.flight_path_angle_rad - ref.psi));
    // classic.yaml is dopri5 at 1e-10; the split RK4 mesh (h = 0.05 s) is fourth order: its error
    // is ~5e-10 relative (measured, printed), held to the same bound.
    EXPECT_NEAR(f.time_s, kBurnTime, 1e-9);
    EXPECT_NEAR(f.speed_m_s, ref.v, 1e-8 * ref.v);
    EXPECT_NEAR(f.altitude_m, ref.y, 1e-8 * ref.y);
    EXPECT_NEAR(f.range_m, ref.x, 1e-8 * ref.x);
    EXPECT_NEAR(f.flight_path_angle_rad, ref.psi, 1e-8);
    EXPECT_NEAR(f.mass_kg, kInitialMass / 7.0, 1e-8);
  }
}

}  // namespace
