#include "reference_loop.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "physics/rally6_atmosphere.h"

namespace ascent::bench {
namespace {

struct X {
  double v, psi, y, x;
};
inline X operator+(const X& a, const X& b) { return {a.v + b.v, a.psi + b.psi, a.y + b.y, a.x + b.x}; }
inline X operator*(double k, const X& a) { return {k * a.v, k * a.psi, k * a.y, k * a.x}; }
inline X operator/(const X& a, double k) { return {a.v / k, a.psi / k, a.y / k, a.x / k}; }

// Eq. (5)-(20) for one stage of motion at stage time t: MASS, TILT, DEN, FORCES, VINCR, PSINCR,
// ALT, GRRG in one function.
inline X derivative(const ReferenceProblem& p, const ReferenceStage& s, double t, const X& z) {
  const double mass = s.initial_mass_kg - s.mass_flow_kg_s * t;  // MASS
  double alpha = 0.0;                                             // Eq. (18)
  if (s.has_tilt && t > s.tilt_start_s) {
    const double tau = t - s.tilt_start_s;
    if (!(tau > s.tilt_duration_s)) alpha = s.tilt_amplitude_rad_s * tau * (1.0 - tau / s.tilt_duration_s);
  }
  const double r = p.earth_radius_m + z.y;
  const double gravity = p.mu_m3_s2 / (r * r);
  X d{0.0, 0.0, 0.0, 0.0};
  if (z.v == 0.0) {  // the launch branch: sea-level thrust, nothing else moves
    const double thrust = s.vacuum_thrust_n / s.thrust_ratio;
    d.v = (alpha == 0.0 ? thrust : thrust * std::cos(alpha)) / mass - gravity * std::sin(z.psi);
    return d;
  }
  // Eq. (15), sharing (H0/H)^(1/beta) between p and rho.
  double pressure_pa = 0.0, density = 0.0, sound = 0.0;
  const double y_km = z.y / 1000.0;
  for (const rally6::Layer& l : rally6::kTable1) {  // Table 1's numbers, not its code
    if (y_km > l.top_km) continue;
    const double dy = y_km - l.base_km;
    const double ratio = l.scale_height_km / (l.scale_height_km + l.beta * dy);
    const double p_factor = std::pow(ratio, 1.0 / l.beta);
    density = l.density_g_cm3 / (1.0 + l.curvature_per_km * dy) * (p_factor * ratio) * 1000.0;
    pressure_pa = l.pressure_dyn_cm2 * p_factor / 10.0;
    sound = std::sqrt(1.4 * pressure_pa / density);
    break;
  }
  const double thrust =
      s.vacuum_thrust_n * (1.0 - (s.thrust_ratio - 1.0) / s.thrust_ratio * pressure_pa / p.sea_level_pressure_pa);
  double drag = 0.0, lift = 0.0;
  if (density > 0.0) {  // Eq. (7)-(12)
    const double mach = z.v / sound;
    const double q_s = density * z.v * z.v / 2.0 * s.area_m2;
    const double a = mach - 1.14;
    const double cd0 = mach <= 0.88889 ? 0.25 + 0.3773 * std::exp(-16.6426 * a * a)
                       : mach <= 1.28  ? 0.6273 - 30.902 * std::pow(std::fabs(a), 3.5)
                                       : 0.17913 + 0.5318 / mach;
    double cla, cdl;
    if (mach <= 1.5) {
      cla = 4.6 - 0.5 * std::cos(M_PI * mach / 1.1);
      cdl = 1.822 - 0.298 * std::cos(M_PI * mach / 1.086);
    } else {
      cla = 0.8 + 6.0 / mach;
      cdl = -0.2818 + 3.2727 / mach;
    }
    drag = (cd0 + cdl * alpha * alpha) * q_s;
    lift = cla * q_s;
  }
  const double axial = alpha == 0.0 ? thrust - drag : thrust * std::cos(alpha) - drag;
  d.v = axial / mass - gravity * std::sin(z.psi);                                             // Eq. (16)
  const double cos_psi = std::sin(M_PI / 2.0 - z.psi);
  d.psi = -(gravity / z.v - z.v / r) * cos_psi + (thrust + lift) * std::sin(alpha) / (mass * z.v);  // Eq. (17)
  d.y = z.v * std::sin(z.psi);                                                                 // Eq. (19)
  d.x = z.v * cos_psi * p.earth_radius_m / r;                                                  // Eq. (20)
  return d;
}

// One flight over every stage from launch on the fixed mesh, Eq. (22), (23); false on a failure
// (mass exhausted, non-finite state, below ground).
bool fly(const ReferenceProblem& p, const std::array<ReferenceStage, kReferenceMaxStages>& stages, X& z) {
  z = {0.0, M_PI / 2.0, 0.0, 0.0};
  for (std::size_t i = 0; i < p.stage_count; ++i) {
    const ReferenceStage& s = stages[i];
    if (s.initial_mass_kg - s.mass_flow_kg_s * s.duration_s <= 0.0) return false;
    const double h = s.duration_s / s.intervals;
    for (int j = 0; j < s.intervals; ++j) {
      const double t = j * h;
      const X k1 = h * derivative(p, s, t, z);
      const X k2 = h * derivative(p, s, t + h / 2.0, z + k1 / 2.0);
      const X k3 = h * derivative(p, s, t + h / 2.0, z + k2 / 2.0);
      const X k4 = h * derivative(p, s, t + h, z + k3);
      const X next = z + (k1 + 2.0 * (k2 + k3) + k4) / 6.0;
      if (!(std::isfinite(next.v) && std::isfinite(next.psi) && std::isfinite(next.y) && std::isfinite(next.x)))
        return false;
      if (next.y < 0.0) return false;
      z = next;
    }
  }
  return true;
}

}  // namespace

ReferenceProblem reference_problem(const MissionSettings& mission) {
  const EnvironmentSettings& env = mission.environment;
  if (env.atmosphere != AtmosphereModel::rally6 || env.aerodynamics != AerodynamicsModel::rally6 ||
      mission.integrator.method != IntegratorMethod::rk4 || mission.integrator.split_at_events ||
      mission.launch.pitch_over || mission.vehicle || mission.targets.size() != 1 ||
      mission.stages.size() > kReferenceMaxStages)
    throw std::invalid_argument("reference loop: not a Run 1 mission");
  const TargetSettings& target = mission.targets.front();
  if (target.method != TargetMethod::secant || target.vary.front().parameter.field != StageField::tilt_amplitude ||
      target.goals.front().kind != GoalKind::flight_path_angle || target.at_stage_index + 1 != mission.stages.size())
    throw std::invalid_argument("reference loop: not Run 1's target");
  ReferenceProblem p{};
  p.stage_count = mission.stages.size();
  for (std::size_t i = 0; i < p.stage_count; ++i) {
    const StageSettings& s = mission.stages[i];
    p.stages[i] = {s.initial_mass_kg, s.mass_flow_kg_s, s.vacuum_thrust_n, s.thrust_ratio,
                   M_PI * s.diameter_m * s.diameter_m / 4.0, s.duration_s, s.intervals, s.tilt.has_value(),
                   s.tilt ? s.tilt->amplitude_rad_s : 0.0, s.tilt ? s.tilt->start_s : 0.0,
                   s.tilt ? s.tilt->duration_s : 0.0};
  }
  p.mu_m3_s2 = env.gravitational_parameter_m3_s2;
  p.earth_radius_m = env.earth_radius_m;
  p.sea_level_pressure_pa = env.sea_level_pressure_pa;
  p.tilt_stage = target.vary.front().parameter.stage_index;
  p.first_guess = target.vary.front().start;
  p.second_guess = target.second_guess;
  p.tolerance = target.vary.front().tolerance;
  p.goal_psi_rad = target.goals.front().value;
  p.goal_tolerance_rad = target.goals.front().tolerance;
  p.max_iterations = target.max_iterations;
  return p;
}

ReferenceAnswer reference_solve(const ReferenceProblem& p, double first_stage_duration_s) {
  std::array<ReferenceStage, kReferenceMaxStages> stages = p.stages;
  stages[0].duration_s = first_stage_duration_s;
  ReferenceAnswer answer{false, 0.0, 0.0, 0.0, 0.0, 0.0, 0};
  X z{};
  auto trial = [&](double amplitude, double& residual) {
    stages[p.tilt_stage].tilt_amplitude_rad_s = amplitude;
    ++answer.trials;
    if (!fly(p, stages, z)) return false;
    residual = z.psi - p.goal_psi_rad;
    return true;
  };
  // CNVG: two guesses, then secant updates until the step is below EPS; the converged iterate's
  // flight is the answer.
  const double step_bound = 100.0 * std::max({std::fabs(p.second_guess - p.first_guess), std::fabs(p.first_guess),
                                               std::fabs(p.second_guess)});
  double x_old = p.first_guess, y_old = 0.0, x = p.second_guess, y = 0.0;
  if (!trial(x_old, y_old) || !trial(x, y)) return answer;
  for (int update = 0; update < p.max_iterations && y != y_old; ++update) {
    const double x_next = x + (-y / ((y - y_old) / (x - x_old)));
    if (!(std::fabs(x_next - x) <= step_bound)) return answer;  // a runaway step
    const bool converged = std::fabs(x - x_next) < p.tolerance;
    x_old = x;
    y_old = y;
    x = x_next;
    if (!trial(x, y)) return answer;
    if (converged) {
      answer = {std::fabs(y) <= p.goal_tolerance_rad, x, z.v, z.psi, z.y, z.x, answer.trials};
      return answer;
    }
  }
  return answer;
}

}  // namespace ascent::bench
