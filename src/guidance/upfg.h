// Unified Powered Flight Guidance (UPFG), standard ascent mode, as pure functions: the state in,
// the steering and the time to go out. Written from the published algorithm: McHenry, Brand,
// Long, Cockrell & Thibodeau, "Space Shuttle Ascent Guidance, Navigation, and Control" (NTRS
// 19740004402; J. Astronaut. Sci. 27, 1979) and the block diagrams it summarises (Brand, Brown &
// Higgins, Space Shuttle GN&C Equation Document 24, 1973), whose Blocks 2-8 the code follows and
// names; PEGAS (github.com/Noiredd/PEGAS-MATLAB, docs/upfg.md) was read for how the blocks sit
// together with perfect navigation. Nothing here knows a mission file, a stage id or a unit.
//
// Conventions (SI, ECI):
//  * the target is a radius r_d, a speed v_d and a flight-path angle gamma_d at cutoff, in the
//    plane of unit normal h (the orbit's angular-momentum direction: v_d = v_d (sin gamma_d i_x +
//    cos gamma_d (h x i_x)), i_x = r_d/|r_d|); the downrange position at cutoff is free;
//  * the thrust is constant in each burn (the "constant thrust" mode), its acceleration
//    a_T(t) = v_e / (tau - t), tau = v_e / a_T(0) (Block 3);
//  * the steering is the linear-tangent form b(t) = unit(lambda_0 + lambda_dot (t - t_cycle)),
//    lambda_0 = lambda - lambda_dot J/L (Block 5: the thrust direction at the cycle's instant).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "base/vec3.h"

namespace ascent {

// One burn as guidance knows it: the vehicle as stated, never as flown.
struct UpfgBurn {
  double thrust_n = 0.0;              // vacuum thrust
  double exhaust_velocity_m_s = 0.0;  // v_e = thrust / mass flow (Isp g0)
  double initial_mass_kg = 0.0;       // at the burn's start (unused for the burn now under way)
  double burn_time_s = 0.0;           // what is left of it: the whole burn for a later one
};

struct UpfgTarget {
  double radius_m = 0.0;               // r_d
  double speed_m_s = 0.0;              // v_d
  double flight_path_angle_rad = 0.0;  // gamma_d (0: insertion at a perigee or apogee)
  Vec3 normal;                         // h: unit normal of the target plane, along r x v
};

// The vehicle now: the exact state (perfect navigation) and the thrust acceleration sensed.
struct UpfgVehicle {
  double time_s = 0.0;
  Vec3 position_m;
  Vec3 velocity_m_s;
  double thrust_acceleration_m_s2 = 0.0;  // |sensed acceleration|: a_T of the burn under way
  std::vector<UpfgBurn> burns;            // the burn under way first, then the later guided ones
};

// What one cycle hands the next (Block 8's outputs and Block 2's bookkeeping).
struct UpfgMemory {
  bool started = false;
  double time_s = 0.0;  // of the cycle that wrote this
  double time_to_go_s = 0.0;
  Vec3 position_m, velocity_m_s;  // the state at that cycle (Block 2's sensed velocity change)
  Vec3 desired_position_m;        // r_d
  Vec3 velocity_to_go_m_s;        // v_go
  Vec3 gravity_position_m;        // r_grav
  Vec3 bias_position_m;           // r_bias
};

// The steering of one cycle.
struct UpfgSteering {
  Vec3 lambda;      // lambda_0: the thrust direction at the cycle's instant (not normalised)
  Vec3 lambda_dot;  // 1/s
  double time_s = 0.0;  // t_cycle
  double time_to_go_s = 0.0;
  Vec3 velocity_to_go_m_s;
  std::size_t burns_used = 0;  // how many of the burns given the plan needs (the last cut short)
  // The thrust direction at time t: unit(lambda + lambda_dot (t - t_cycle)).
  Vec3 direction(double t) const { return unit(lambda + (t - time_s) * lambda_dot); }
};

struct UpfgCycle {
  bool ok = false;
  std::string failure;  // why not, when !ok ("time to go not positive", ...)
  UpfgMemory memory;
  UpfgSteering steering;
  int iterations = 0;
};

// The six thrust integrals of Block 4 over the burns' plan (t from now, T = t_go):
//   L = int a_T, J = int a_T t, S = int (T - t) a_T, Q = int (T - t) t a_T,
//   P = int (T - t) t^2 a_T, H = int a_T t^2 (= J T - Q).
struct ThrustIntegrals {
  double L = 0.0, J = 0.0, S = 0.0, Q = 0.0, P = 0.0, H = 0.0;
};

// Block 3 and Block 4 for the burns' plan: each burn i has its acceleration time tau_i, exhaust
// velocity and burn time; `burn_times` are the times each burn of the plan fires (the last cut to
// what is needed). Returned with t_go = the sum of the burn times.
ThrustIntegrals thrust_integrals(const std::vector<double>& tau_s, const std::vector<double>& exhaust_velocity_m_s,
                                 const std::vector<double>& burn_times_s);

// The memory before the first cycle: a first guess of t_go, r_d, v_go and r_grav (upfg.cpp).
UpfgMemory upfg_first_memory(double mu_m3_s2, const UpfgVehicle& now, const UpfgTarget& target);

// One pass of Blocks 2-8 at `now` from `memory`.
UpfgCycle upfg_pass(double mu_m3_s2, const UpfgVehicle& now, const UpfgTarget& target, const UpfgMemory& memory);

// A guidance cycle: passes at the same instant until t_go changes by at most
// `relative_tolerance` of itself (at most `max_iterations`; more is a failure, "did not converge
// in 50 iterations"). 1e-4: 0.02 s of a first cycle's 170 s (a guess the next cycles refine),
// 0.1 ms in the last second, 1 mm/s of velocity at cutoff.
UpfgCycle upfg_cycle(double mu_m3_s2, const UpfgVehicle& now, const UpfgTarget& target, const UpfgMemory& memory,
                     int max_iterations = 50, double relative_tolerance = 1e-4);

// The target plane's unit normal (contract, "Closed-loop guidance"): the plane of inclination
// `inclination_rad` through `position`, of the two the one whose direction of motion at
// `position` is nearer `velocity`'s. Empty when no such plane contains the position
// (|latitude| > min(i, pi - i)).
bool target_plane_normal(const Vec3& position_m, const Vec3& velocity_m_s, double inclination_rad, Vec3& normal);

}  // namespace ascent
