// The 3-D flight over a rotating spherical Earth (flight: rotating_earth), as pure functions of
// the state, the stage and the launch: the frames, the steering, the forces and the equations
// of motion of the contract's section "3-D flight over a rotating Earth".
//
//   ECI: origin the Earth's centre, z the rotation axis (north), x through longitude 0 at t = 0,
//   so the Earth-fixed frame is ECI at launch and turns by omega t. Local frame at r:
//   u = r/|r|, e = unit(z x u), n = u x e.
//   r' = v;  v' = -mu r/|r|^3 (+ J2) + (T b - D v_rel/|v_rel| + L w) / M,
//   v_rel = v - omega x r - w (w: environment.wind, physics/wind.h); T of Eq. (6) at p(h), h = |r| - R; D = (C_D0 + C_DL a^2) q S;
//   L = dC_L/da q S sin|a|; |a| = atan2(|b x v_rel|, b . v_rel); w the unit vector normal to v_rel
//   in the plane of b and v_rel, toward b.
//
// Steering (the body axis b): an `attitude` table, b = cos(theta)(sin(beta) e + cos(beta) n) +
// sin(theta) u; else, in the vertical rise, b = u; else the tilt of Eq. (18) in the launch plane
// (normal p = u0 x h0): with v_p = v_rel - (v_rel . p) p, b = cos(a) v_p/|v_p| - sin(a) p x v_p/|v_p|,
// so a negative tilt turns the axis downrange as in the planar model.
#pragma once

#include <limits>

#include "base/state_record.h"
#include "base/vec3.h"
#include "physics/eci_state.h"
#include "physics/forces.h"
#include "physics/state.h"
#include "physics/wind.h"
#include "settings/mission_settings.h"

namespace ascent {

// The pad and the launch plane, fixed in ECI at t = 0.
struct LaunchFrame {
  Vec3 up;            // u0
  Vec3 east;          // e0
  Vec3 north;         // n0
  Vec3 downrange;     // h0 = sin(a0) e0 + cos(a0) n0
  Vec3 plane_normal;  // p = u0 x h0
  Vec3 position_m;    // r0 = R u0
  double azimuth_rad = 0.0;  // a0: the heading of a stage's attitude without a heading table
};

LaunchFrame launch_frame(double latitude_rad, double longitude_rad, double azimuth_rad, double earth_radius_m);

struct LocalFrame {
  Vec3 up, east, north;
};

// u, e, n at position r. Over a pole (z x u = 0) east is taken along y, so the frame stays one.
LocalFrame local_frame(const Vec3& r);

inline Vec3 earth_rate(const EnvironmentSettings& environment) { return {0.0, 0.0, environment.rotation_rate_rad_s}; }

// v - omega x r: the velocity relative to the ground, turning with the Earth.
inline Vec3 ground_velocity(const EnvironmentSettings& environment, const EciState& x) {
  return x.velocity_m_s - cross(earth_rate(environment), x.position_m);
}

// v_rel = v - omega x r - w: the velocity relative to the air, which turns with the Earth and
// moves with the wind w (physics/wind.h) over it. This one function is the contract's v_rel
// everywhere the 3-D model reads it, so a wind acts on all of them alike: the aerodynamics (q,
// Mach, alpha, drag and lift), the steering (the tilt and the gravity turn fly along v_rel's
// part in the launch plane), the flight loops' view (speed, psi, so the Mach events) and the
// outputs (speed, flight_path_angle, heading), the pitch-over (it sets v_rel), the launch
// branch (v_rel = 0) and the loss budget (taken along v_rel). Without a wind (none blowing,
// physics/wind.h) it is v - omega x r bit for bit, the flight of a mission without one.
inline Vec3 air_velocity(const EnvironmentSettings& environment, const EciState& x) {
  if (!environment.wind) return ground_velocity(environment, x);
  return ground_velocity(environment, x) - wind_velocity_m_s(environment, x.position_m);
}

// At rest on the pad: r0 = R u0, v0 = omega x r0, the vertical rise ahead.
EciState eci_launch_state(const EnvironmentSettings& environment, const LaunchFrame& frame);

// The launch-plane tilt and the attitude tables' angles at a stage time.
double attitude_angle_rad(const std::vector<AttitudeNode>& table, double stage_time_s);

// Everything acting on the vehicle at one instant, the 3-D counterpart of ForceSample.
struct EciForceSample {
  double mass_kg = 0.0;
  double alpha_rad = 0.0;  // |alpha| signed as (b x v_rel) . p: the planar model's alpha
  double thrust_n = 0.0;
  double drag_n = 0.0;
  double lift_n = 0.0;     // dC_L/dalpha q S sin|alpha|
  double mach = 0.0;       // NaN where rho = 0
  double dynamic_pressure_pa = 0.0;
  Vec3 body_axis;          // b
  Vec3 specific_force;     // (T b - D v_rel/|v_rel| + L w) / M: what an accelerometer senses
  bool launch_branch = false;  // v_rel = 0: no aerodynamic force
};

// `vertical` is whether the vertical rise holds at this instant (the flight loop decides:
// EciState::vertical_rise and the stage's vertical_until_s, flight/rotating_flight.h).
EciForceSample eci_forces(const StageModel& stage, const EnvironmentSettings& environment, const LaunchFrame& frame,
                          double stage_time_s, const EciState& x, bool vertical);

// -mu r/|r|^3, with the J2 term when environment.j2 is not 0.
Vec3 gravity_m_s2(const EnvironmentSettings& environment, const Vec3& r);

// d/dt of the state given the forces: r' = v, v' = g + specific force, the rise flag constant.
inline EciState eci_state_derivative(const EnvironmentSettings& environment, const EciState& x,
                                     const EciForceSample& f) {
  return {x.velocity_m_s, gravity_m_s2(environment, x.position_m) + f.specific_force, 0.0};
}

// Whether the vertical rise holds at stage time t: the state's flag, and not yet past the stage's
// end of the rise (inclusive, so a step that ends exactly there still rises: the flight loop then
// clears the flag for the steps after it).
inline bool rises_vertically(const StageModel& stage, double stage_time_s, const EciState& x) {
  return x.rising() && stage_time_s <= stage.vertical_until_s;
}

inline EciState eci_equations_of_motion(const StageModel& stage, const EnvironmentSettings& environment,
                                        const LaunchFrame& frame, double stage_time_s, const EciState& x) {
  return eci_state_derivative(
      environment, x, eci_forces(stage, environment, frame, stage_time_s, x, rises_vertically(stage, stage_time_s, x)));
}

// The planar view the flight loops test (altitude, air-relative speed and flight-path angle; range
// left 0, as it needs the time): speed = |v_rel|, psi = atan2(u . v_rel, |u x v_rel|), pi/2 at
// v_rel = 0, h = |r| - R.
State eci_planar_view(const EnvironmentSettings& environment, const EciState& x);

// The 3-D state as the results record it, at `time_s` from launch: lat/lon Earth-fixed, range the
// great-circle distance from the pad, crossrange r . p, mass left to the caller.
void fill_eci_record(const EnvironmentSettings& environment, const LaunchFrame& frame, double time_s,
                     const EciState& x, StateRecord& record);

// The launch.pitch_over kick: v_rel turned within the launch plane to the angle gamma above the
// local horizontal, its size kept, r unchanged; the vertical rise ends.
void eci_pitch_over(const EnvironmentSettings& environment, const LaunchFrame& frame, double angle_rad, EciState& x);

}  // namespace ascent
