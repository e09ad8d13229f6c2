#include "physics/rotating_earth.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "physics/aerodynamics.h"
#include "physics/atmosphere.h"
#include "physics/propulsion.h"
#include "physics/tilt.h"

namespace ascent {
namespace {

// v_p/|v_p|, v_rel's direction within the launch plane; zero when v_rel has no part in it.
Vec3 in_plane_direction(const LaunchFrame& frame, const Vec3& v_rel) {
  const Vec3 in_plane = v_rel - dot(v_rel, frame.plane_normal) * frame.plane_normal;
  const double size = norm(in_plane);
  return size > 0.0 ? in_plane / size : Vec3{0.0, 0.0, 0.0};
}

// The body axis by the steering rule in force (see the header).
Vec3 body_axis(const StageModel& stage, const LaunchFrame& frame, double t, const Vec3& r, const Vec3& up,
               const Vec3& v_rel, bool vertical) {
  if (stage.guided) {
    const double dt = t - stage.guided_time_s;
    return unit(Vec3{stage.guided_lambda[0] + dt * stage.guided_lambda_dot[0],
                     stage.guided_lambda[1] + dt * stage.guided_lambda_dot[1],
                     stage.guided_lambda[2] + dt * stage.guided_lambda_dot[2]});
  }
  if (stage.has_attitude) {
    const LocalFrame local = local_frame(r);
    const double theta = attitude_angle_rad(stage.attitude.pitch, t);
    const double beta = stage.attitude.heading.empty() ? frame.azimuth_rad : attitude_angle_rad(stage.attitude.heading, t);
    return std::cos(theta) * (std::sin(beta) * local.east + std::cos(beta) * local.north) + std::sin(theta) * local.up;
  }
  if (vertical) return up;
  const Vec3 along = in_plane_direction(frame, v_rel);
  if (!(norm(along) > 0.0)) return up;  // no velocity in the launch plane to steer by
  const double alpha = stage.has_tilt ? tilt_alpha_rad(stage.tilt, t) : 0.0;
  if (alpha == 0.0) return along;
  return std::cos(alpha) * along - std::sin(alpha) * cross(frame.plane_normal, along);
}

}  // namespace

LocalFrame local_frame(const Vec3& r) {
  LocalFrame f;
  f.up = unit(r);
  const Vec3 z_cross_up{-f.up.y, f.up.x, 0.0};
  const double size = norm(z_cross_up);
  f.east = size > 0.0 ? z_cross_up / size : Vec3{0.0, 1.0, 0.0};
  f.north = cross(f.up, f.east);
  return f;
}

namespace {

// R u for the unit vector u, with |R u| == R exactly as norm() rounds it, so that the pad's
// altitude |r| - R is 0, not the one ulp of R (9e-13 km) that R u alone gave (issue 23, item 11).
// sqrt rounds to R for a window of sums |r|^2 about 1.5 ulps of R^2 wide, so the search steps
// the largest component by ulps (0, -1, 1, ... 4) and the other two by half an ulp of R^2 in
// their squares at a time (0, -1, 1, ... 8 steps; an ulp of a small component would be lost in
// the sum's rounding near a pole), and keeps the first point on the sphere. It moves the pad by
// nanometres; a 200 000-pad grid on three radii needs at most 137 tries
// (tests/unit/physics/pad_altitude_test.cpp). Should none hit, R u stays.
Vec3 on_sphere(const Vec3& u, double radius) {
  const Vec3 r0 = radius * u;
  if (norm(r0) == radius) return r0;
  double Vec3::*axes[] = {&Vec3::x, &Vec3::y, &Vec3::z};
  std::sort(std::begin(axes), std::end(axes),
            [&](double Vec3::*a, double Vec3::*b) { return std::fabs(r0.*a) > std::fabs(r0.*b); });
  const double square = radius * radius;
  const double half_ulp_of_square = (std::nextafter(square, HUGE_VAL) - square) / 2.0;
  const auto fine = [&](double c) { return c != 0.0 ? half_ulp_of_square / (2.0 * std::fabs(c)) : 0.0; };
  const double step1 = fine(r0.*axes[1]);
  const double step2 = fine(r0.*axes[2]);
  const auto offset = [](int n) { return n % 2 != 0 ? -(n + 1) / 2 : n / 2; };  // 0, -1, 1, -2, 2, ...
  for (int a = 0; a < 9; ++a) {
    double major = r0.*axes[0];
    for (int k = offset(a); k != 0; k += k > 0 ? -1 : 1) major = std::nextafter(major, k > 0 ? HUGE_VAL : -HUGE_VAL);
    for (int b = 0; b < 17; ++b) {
      for (int c = 0; c < 17; ++c) {
        Vec3 r = r0;
        r.*axes[0] = major;
        r.*axes[1] = r0.*axes[1] + offset(b) * step1;
        r.*axes[2] = r0.*axes[2] + offset(c) * step2;
        if (norm(r) == radius) return r;
      }
    }
  }
  return r0;
}

}  // namespace

LaunchFrame launch_frame(double latitude_rad, double longitude_rad, double azimuth_rad, double earth_radius_m) {
  const Vec3 up{std::cos(latitude_rad) * std::cos(longitude_rad), std::cos(latitude_rad) * std::sin(longitude_rad),
                std::sin(latitude_rad)};
  const LocalFrame local = local_frame(up);
  LaunchFrame frame;
  frame.up = local.up;
  frame.east = local.east;
  frame.north = local.north;
  frame.downrange = std::sin(azimuth_rad) * local.east + std::cos(azimuth_rad) * local.north;
  frame.plane_normal = cross(local.up, frame.downrange);
  frame.position_m = on_sphere(local.up, earth_radius_m);
  frame.azimuth_rad = azimuth_rad;
  return frame;
}

EciState eci_launch_state(const EnvironmentSettings& environment, const LaunchFrame& frame) {
  return {frame.position_m, cross(earth_rate(environment), frame.position_m), 1.0};
}

double attitude_angle_rad(const std::vector<AttitudeNode>& table, double stage_time_s) {
  if (!(stage_time_s > table.front().time_s)) return table.front().angle_rad;
  for (std::size_t i = 1; i < table.size(); ++i) {
    if (stage_time_s < table[i].time_s) {
      const AttitudeNode& a = table[i - 1];
      const AttitudeNode& b = table[i];
      return a.angle_rad + (b.angle_rad - a.angle_rad) * ((stage_time_s - a.time_s) / (b.time_s - a.time_s));
    }
  }
  return table.back().angle_rad;
}

Vec3 gravity_m_s2(const EnvironmentSettings& environment, const Vec3& r) {
  const double mu = environment.gravitational_parameter_m3_s2;
  const double r2 = dot(r, r);
  const double radius = std::sqrt(r2);
  Vec3 g = (-mu / (r2 * radius)) * r;
  if (environment.j2 != 0.0) {
    // The zonal term of an oblate Earth, with R the equatorial radius (Vallado, Eq. 8-31).
    const double R = environment.earth_radius_m;
    const double k = -1.5 * environment.j2 * mu * R * R / (r2 * r2 * radius);
    const double z2 = 5.0 * r.z * r.z / r2;
    g = g + Vec3{k * r.x * (1.0 - z2), k * r.y * (1.0 - z2), k * r.z * (3.0 - z2)};
  }
  return g;
}

EciForceSample eci_forces(const StageModel& stage, const EnvironmentSettings& environment, const LaunchFrame& frame,
                          double stage_time_s, const EciState& x, bool vertical) {
  EciForceSample f;
  f.mass_kg = mass_kg(stage.initial_mass_kg, stage.mass_flow_kg_s, stage_time_s);
  const Vec3& r = x.position_m;
  const double radius = norm(r);
  const Vec3 up = r / radius;
  const Vec3 v_rel = air_velocity(environment, x);
  const double speed = norm(v_rel);
  const AtmosphereSample air = atmosphere(environment, radius - environment.earth_radius_m);
  f.body_axis = body_axis(stage, frame, stage_time_s, r, up, v_rel, vertical);

  if (speed == 0.0) {
    // On the pad (the launch branch): no aerodynamic force, thrust as the planar model takes it.
    f.launch_branch = true;
    f.thrust_n = stage.listing_launch_thrust
                     ? launch_thrust_n(stage.vacuum_thrust_n, stage.thrust_ratio)
                     : thrust_n(stage.vacuum_thrust_n, stage.thrust_ratio, air.pressure_pa, environment.sea_level_pressure_pa);
    f.mach = air.density_kg_m3 > 0.0 ? 0.0 : std::nan("");
    f.specific_force = (f.thrust_n / f.mass_kg) * f.body_axis;
    return f;
  }

  f.thrust_n = thrust_n(stage.vacuum_thrust_n, stage.thrust_ratio, air.pressure_pa, environment.sea_level_pressure_pa);
  const Vec3 along = v_rel / speed;
  const Vec3 axis_cross_flow = cross(f.body_axis, along);
  const double sin_alpha = norm(axis_cross_flow);
  const double cos_alpha = dot(f.body_axis, along);
  const double alpha = std::atan2(sin_alpha, cos_alpha);
  // The sign of (b x v_rel) . p, taken as (b x v_p) . p: the two are equal (v_rel - v_p is along p,
  // and (b x p) . p = 0), but outside a tilt window b = v_p/|v_p| and v_rel leaves the launch plane
  // (Coriolis, the turning air), so b x v_rel is normal to p and its p part is rounding: the sign
  // flickered from step to step, a +-|alpha| sawtooth of the sideslip (issue 23). With b equal to
  // v_p's direction bit for bit, b x v_p is exactly 0 and |alpha| is reported as it is.
  f.alpha_rad = dot(cross(f.body_axis, in_plane_direction(frame, v_rel)), frame.plane_normal) < 0.0 ? -alpha : alpha;
  Vec3 force = f.thrust_n * f.body_axis;
  if (!(air.density_kg_m3 > 0.0)) {
    f.mach = std::nan("");
  } else {
    f.mach = speed / air.speed_of_sound_m_s;
    f.dynamic_pressure_pa = air.density_kg_m3 * speed * speed / 2.0;
    const AeroCoefficients c = aero_coefficients(environment, f.mach);
    const double q_s = f.dynamic_pressure_pa * stage.reference_area_m2;
    f.drag_n = (c.zero_lift_drag + c.induced_drag * alpha * alpha) * q_s;
    force = force - f.drag_n * along;
    if (sin_alpha > 0.0) {
      f.lift_n = c.lift_slope_per_rad * q_s * std::sin(alpha);
      force = force + f.lift_n * unit(f.body_axis - cos_alpha * along);
    }
  }
  f.specific_force = force / f.mass_kg;
  return f;
}

State eci_planar_view(const EnvironmentSettings& environment, const EciState& x) {
  const double radius = norm(x.position_m);
  const Vec3 v_rel = air_velocity(environment, x);
  State s;
  s.speed_m_s = norm(v_rel);
  s.altitude_m = radius - environment.earth_radius_m;
  if (s.speed_m_s == 0.0) {
    s.flight_path_angle_rad = M_PI / 2.0;
  } else {
    const Vec3 up = x.position_m / radius;
    s.flight_path_angle_rad = std::atan2(dot(up, v_rel), norm(cross(up, v_rel)));
  }
  return s;
}

void fill_eci_record(const EnvironmentSettings& environment, const LaunchFrame& frame, double time_s,
                     const EciState& x, StateRecord& record) {
  const State view = eci_planar_view(environment, x);
  const Vec3& r = x.position_m;
  const Vec3& v = x.velocity_m_s;
  const LocalFrame local = local_frame(r);
  record.speed_m_s = view.speed_m_s;
  record.flight_path_angle_rad = view.flight_path_angle_rad;
  record.altitude_m = view.altitude_m;
  record.position_m = r;
  record.velocity_m_s = v;
  record.inertial_speed_m_s = norm(v);
  record.inertial_flight_path_angle_rad =
      record.inertial_speed_m_s == 0.0 ? M_PI / 2.0 : std::atan2(dot(local.up, v), norm(cross(local.up, v)));
  // Earth-fixed: ECI turned back by the angle the Earth has turned since launch.
  const double turned = environment.rotation_rate_rad_s * time_s;
  const Vec3 fixed{std::cos(turned) * r.x + std::sin(turned) * r.y, -std::sin(turned) * r.x + std::cos(turned) * r.y, r.z};
  record.latitude_rad = std::atan2(fixed.z, std::hypot(fixed.x, fixed.y));
  record.longitude_rad = std::atan2(fixed.y, fixed.x);
  const Vec3 below = unit(fixed);
  record.range_m = environment.earth_radius_m * std::atan2(norm(cross(frame.up, below)), dot(frame.up, below));
  record.crossrange_m = dot(r, frame.plane_normal);
  const Vec3 v_rel = air_velocity(environment, x);
  const double east = dot(v_rel, local.east);
  const double north = dot(v_rel, local.north);
  const double horizontal = std::hypot(east, north);
  // A vertical v_rel has no heading; 1e-9 of the speed forgives the rounding of a vertical rise.
  if (!(horizontal > 1e-9 * view.speed_m_s)) {
    record.heading_rad = std::nan("");
  } else {
    const double heading = std::atan2(east, north);
    record.heading_rad = heading < 0.0 ? heading + 2.0 * M_PI : heading;
  }
}

void eci_pitch_over(const EnvironmentSettings& environment, const LaunchFrame& frame, double angle_rad, EciState& x) {
  const double speed = norm(air_velocity(environment, x));
  const Vec3 up = unit(x.position_m);
  const Vec3 downrange = unit(cross(frame.plane_normal, up));
  const Vec3 v_rel = speed * (std::cos(angle_rad) * downrange + std::sin(angle_rad) * up);
  // v = v_rel + omega x r + w: the kick sets the air-relative velocity, wind included, so the
  // gravity turn after it starts at psi = gamma in the launch plane as without a wind.
  x.velocity_m_s = v_rel + cross(earth_rate(environment), x.position_m);
  if (flies_wind(environment)) x.velocity_m_s = x.velocity_m_s + wind_velocity_m_s(environment, x.position_m);
  x.vertical_rise = 0.0;
}

}  // namespace ascent
