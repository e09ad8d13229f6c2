// The yardstick the sweep's throughput is measured against: Run 1's solve (one secant target on
// the report's RK4 mesh, rally6 atmosphere and aerodynamics) written once more as one plain loop,
// for the benchmark only. No plan, no models to dispatch on, no observers, no summary: fixed-size
// arrays of the stage numbers, the right-hand side written out, the listing's RK4 and CNVG, and the
// converged trial's own flight taken as the answer. It is the same algorithm in the same
// arithmetic order as ascent's, so its answer is ascent's bit for bit (the benchmarks check that);
// what it leaves out is only what a general tool adds around the arithmetic.
#pragma once

#include <array>
#include <cstddef>

#include "settings/mission_settings.h"

namespace ascent::bench {

struct ReferenceStage {
  double initial_mass_kg, mass_flow_kg_s, vacuum_thrust_n, thrust_ratio, area_m2, duration_s;
  int intervals;
  bool has_tilt;
  double tilt_amplitude_rad_s, tilt_start_s, tilt_duration_s;
};

constexpr std::size_t kReferenceMaxStages = 8;

struct ReferenceProblem {
  std::array<ReferenceStage, kReferenceMaxStages> stages;
  std::size_t stage_count;
  double mu_m3_s2, earth_radius_m, sea_level_pressure_pa;
  std::size_t tilt_stage;  // the stage whose tilt amplitude the target varies
  double first_guess, second_guess, tolerance, goal_psi_rad, goal_tolerance_rad;
  int max_iterations;
};

// Run 1's numbers from the loaded mission. Throws std::invalid_argument for a mission this loop
// does not implement (anything but one flight-path-angle target on a tilt amplitude, at the last
// stage, rally6 models, the rk4 mesh, no pitch-over, no vehicle).
ReferenceProblem reference_problem(const MissionSettings& mission);

struct ReferenceAnswer {
  bool converged;
  double amplitude_rad_s;
  double speed_m_s, flight_path_angle_rad, altitude_m, range_m;  // at the end of the last stage
  int trials;
};

// Solves the problem with the first stage's duration replaced (the sweep's varied value).
ReferenceAnswer reference_solve(const ReferenceProblem& problem, double first_stage_duration_s);

}  // namespace ascent::bench
