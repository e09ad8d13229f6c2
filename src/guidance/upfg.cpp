// UPFG's Blocks 2-8 (see upfg.h for the sources). Block numbers name the block diagrams'.
#include "guidance/upfg.h"

#include <algorithm>
#include <cmath>

#include "guidance/conic_extrapolation.h"

namespace ascent {

namespace {

Vec3 central_gravity(double mu, const Vec3& r) {
  const double rn = norm(r);
  return (-mu / (rn * rn * rn)) * r;
}

bool finite(double x) { return std::isfinite(x); }

UpfgCycle failed(std::string why, const UpfgMemory& memory) {
  UpfgCycle c;
  c.ok = false;
  c.failure = std::move(why);
  c.memory = memory;
  return c;
}

}  // namespace

ThrustIntegrals thrust_integrals(const std::vector<double>& tau, const std::vector<double>& ve,
                                 const std::vector<double>& tb) {
  // Block 4, constant-thrust mode, burn by burn: each burn's integrals over its own time
  // (0..tb_i) shifted to start at t_go,i-1, the sum of the earlier burns' times.
  ThrustIntegrals s;
  double tgo_before = 0.0;
  for (std::size_t i = 0; i < tb.size(); ++i) {
    const double t = tb[i];
    const double Li = ve[i] * std::log(tau[i] / (tau[i] - t));  // the rocket equation
    double Ji = tau[i] * Li - ve[i] * t;                         // int_0^tb a t
    double Si = -Ji + t * Li;                                    // int_0^tb (tb - t) a
    double Qi = Si * (tau[i] + tgo_before) - 0.5 * ve[i] * t * t;
    double Pi = Qi * (tau[i] + tgo_before) - 0.5 * ve[i] * t * t * (t / 3.0 + tgo_before);
    // The shift to the burn's start and the earlier burns' share over this one's time.
    Ji += Li * tgo_before;
    Si += s.L * t;
    Qi += s.J * t;
    Pi += s.H * t;
    s.L += Li;
    s.J += Ji;
    s.S += Si;
    s.Q += Qi;
    s.P += Pi;
    tgo_before += t;
    s.H = s.J * tgo_before - s.Q;
  }
  return s;
}

UpfgMemory upfg_first_memory(double mu, const UpfgVehicle& now, const UpfgTarget& target) {
  // A first guess the cycle's passes refine: t_go as if |v_d - v| were gained at the present
  // thrust acceleration, r_d that far downrange at the speed now, r_grav the free fall over it.
  UpfgMemory m;
  m.time_s = now.time_s;
  m.position_m = now.position_m;
  m.velocity_m_s = now.velocity_m_s;
  const Vec3 up = unit(now.position_m - dot(now.position_m, target.normal) * target.normal);
  const Vec3 downrange = cross(target.normal, up);
  const Vec3 vd0 = target.speed_m_s * (std::sin(target.flight_path_angle_rad) * up +
                                       std::cos(target.flight_path_angle_rad) * downrange);
  const double tgo = now.thrust_acceleration_m_s2 > 0.0 ? norm(vd0 - now.velocity_m_s) / now.thrust_acceleration_m_s2 : 0.0;
  const double angle = dot(now.velocity_m_s, downrange) * tgo / norm(now.position_m);
  m.desired_position_m = target.radius_m * (std::cos(angle) * up + std::sin(angle) * downrange);
  const Vec3 ix = unit(m.desired_position_m);
  const Vec3 iz = cross(target.normal, ix);
  const Vec3 vd = target.speed_m_s * (std::sin(target.flight_path_angle_rad) * ix +
                                      std::cos(target.flight_path_angle_rad) * iz);
  m.velocity_to_go_m_s = vd - now.velocity_m_s;
  m.gravity_position_m = (0.5 * tgo * tgo) * central_gravity(mu, now.position_m);
  m.time_to_go_s = tgo;
  m.started = false;  // no cycle yet: the guess of t_go only scales r_grav
  return m;
}

UpfgCycle upfg_pass(double mu, const UpfgVehicle& now, const UpfgTarget& target, const UpfgMemory& memory) {
  const Vec3& r = now.position_m;
  const Vec3& v = now.velocity_m_s;
  if (now.burns.empty()) return failed("no guided burn left", memory);
  if (!(now.thrust_acceleration_m_s2 > 0.0)) return failed("no thrust sensed", memory);

  // Block 2: v_go less the velocity the thrust gave since the last cycle (the sensed change,
  // here the change of v less gravity's share, by the trapezoid rule: navigation is exact).
  Vec3 vgo = memory.velocity_to_go_m_s;
  const double dt = now.time_s - memory.time_s;
  if (dt != 0.0) {
    const Vec3 gravity_share =
        (0.5 * dt) * (central_gravity(mu, memory.position_m) + central_gravity(mu, r));
    vgo = vgo - (v - memory.velocity_m_s - gravity_share);
  }
  const double vgo_n = norm(vgo);

  // Block 3: the time to go. Every burn but the last of the plan fires to its end; the last fires
  // for what is left of |v_go| (Tsiolkovsky); burns past what |v_go| needs are left out.
  std::vector<double> tau, ve, tb;
  double L_before = 0.0;
  for (std::size_t i = 0; i < now.burns.size(); ++i) {
    const UpfgBurn& b = now.burns[i];
    const double a0 = i == 0 ? now.thrust_acceleration_m_s2 : b.thrust_n / b.initial_mass_kg;
    const double tau_i = b.exhaust_velocity_m_s / a0;
    const double t_i = std::max(0.0, b.burn_time_s);
    const double L_full = t_i < tau_i ? b.exhaust_velocity_m_s * std::log(tau_i / (tau_i - t_i)) : INFINITY;
    tau.push_back(tau_i);
    ve.push_back(b.exhaust_velocity_m_s);
    if (L_before + L_full >= vgo_n || i + 1 == now.burns.size()) {
      const double L_last = vgo_n - L_before;
      tb.push_back(tau_i * (1.0 - std::exp(-L_last / b.exhaust_velocity_m_s)));
      break;
    }
    tb.push_back(t_i);
    L_before += L_full;
  }
  double tgo = 0.0;
  for (const double t : tb) tgo += t;
  if (!(tgo > 0.0) || !finite(tgo)) return failed("time to go not positive", memory);

  // Block 4: the thrust integrals.
  const ThrustIntegrals k = thrust_integrals(tau, ve, tb);

  // Block 5: the turning rate. r_grav scaled from the last cycle's t_go, r_go with its downrange
  // component free (chosen so that lambda . r_go = S), then the linear-tangent law's lambda_dot.
  const Vec3 lambda = unit(vgo);
  Vec3 rgrav = memory.gravity_position_m;
  if (memory.time_to_go_s > 0.0) {
    const double ratio = tgo / memory.time_to_go_s;
    rgrav = (ratio * ratio) * rgrav;
  }
  const Vec3& rd = memory.desired_position_m;
  // r_bias enters before the downrange component is replaced, so that lambda . r_go = S holds
  // exactly and lambda_dot is normal to lambda (the linear-tangent law's first-order form).
  Vec3 rgo = rd - (r + tgo * v + rgrav) + memory.bias_position_m;
  const Vec3 iz = unit(cross(target.normal, rd));  // downrange at r_d
  const Vec3 rgo_xy = rgo - dot(iz, rgo) * iz;
  const double lambda_iz = dot(lambda, iz);
  if (std::abs(lambda_iz) < 1e-9) return failed("velocity to go normal to the downrange direction", memory);
  const double rgo_z = (k.S - dot(lambda, rgo_xy)) / lambda_iz;
  rgo = rgo_xy + rgo_z * iz;
  const double lambda_de = k.Q - k.S * k.J / k.L;
  if (!(std::abs(lambda_de) > 0.0)) return failed("thrust integrals degenerate (Q = S J / L)", memory);
  const Vec3 lambda_dot = (rgo - k.S * lambda) / lambda_de;
  const Vec3 i_f = unit(lambda - (k.J / k.L) * lambda_dot);
  const double phi = std::acos(std::clamp(dot(i_f, lambda), -1.0, 1.0));
  const double phi_dot = -phi * k.L / k.J;
  const Vec3 vthrust = (k.L - 0.5 * k.L * phi * phi - k.J * phi * phi_dot - 0.5 * k.H * phi_dot * phi_dot) * lambda;
  const Vec3 rthrust = (k.S - 0.5 * k.S * phi * phi - k.Q * phi * phi_dot - 0.5 * k.P * phi_dot * phi_dot) * lambda -
                       (k.S * phi + k.Q * phi_dot) * unit(lambda_dot);
  const Vec3 vbias = vgo - vthrust;
  const Vec3 rbias = rgo - rthrust;

  // Block 7: gravity over the burn, from the conic through the burn's equivalent coasting state.
  const Vec3 rc1 = r - 0.1 * rthrust - (tgo / 30.0) * vthrust;
  const Vec3 vc1 = v + (1.2 / tgo) * rthrust - 0.1 * vthrust;
  const std::optional<ConicState> c2 = propagate_conic(mu, rc1, vc1, tgo);
  if (!c2) return failed("conic extrapolation did not converge", memory);
  const Vec3 vgrav = c2->velocity_m_s - vc1;
  const Vec3 rgrav_new = c2->position_m - rc1 - tgo * vc1;

  // Block 8: the cutoff state corrected onto the target: r_d the predicted position brought into
  // the plane at the target radius, v_d from the target's speed and angle there.
  Vec3 rp = r + tgo * v + rgrav_new + rthrust;
  rp = rp - dot(rp, target.normal) * target.normal;
  const Vec3 ix = unit(rp);
  const Vec3 rd_new = target.radius_m * ix;
  const Vec3 iz_new = cross(target.normal, ix);
  const Vec3 vd = target.speed_m_s *
                  (std::sin(target.flight_path_angle_rad) * ix + std::cos(target.flight_path_angle_rad) * iz_new);
  const Vec3 vgo_new = vd - v - vgrav + vbias;

  UpfgCycle c;
  c.memory.started = true;
  c.memory.time_s = now.time_s;
  c.memory.time_to_go_s = tgo;
  c.memory.position_m = r;
  c.memory.velocity_m_s = v;
  c.memory.desired_position_m = rd_new;
  c.memory.velocity_to_go_m_s = vgo_new;
  c.memory.gravity_position_m = rgrav_new;
  c.memory.bias_position_m = rbias;
  c.steering.lambda = lambda - (k.J / k.L) * lambda_dot;
  c.steering.lambda_dot = lambda_dot;
  c.steering.time_s = now.time_s;
  c.steering.time_to_go_s = tgo;
  c.steering.velocity_to_go_m_s = vgo;
  c.steering.burns_used = tb.size();
  c.iterations = 1;
  c.ok = is_finite(c.steering.lambda) && is_finite(lambda_dot) && is_finite(vgo_new) && is_finite(rd_new);
  if (!c.ok) return failed("non-finite steering", memory);
  return c;
}

UpfgCycle upfg_cycle(double mu, const UpfgVehicle& now, const UpfgTarget& target, const UpfgMemory& memory,
                     int max_iterations, double relative_tolerance) {
  UpfgMemory m = memory;
  double previous_tgo = memory.started ? memory.time_to_go_s : -1.0;
  for (int i = 1; i <= max_iterations; ++i) {
    UpfgCycle c = upfg_pass(mu, now, target, m);
    if (!c.ok) return c;
    c.iterations = i;
    if (previous_tgo >= 0.0 &&
        std::abs(c.steering.time_to_go_s - previous_tgo) <= relative_tolerance * c.steering.time_to_go_s)
      return c;
    previous_tgo = c.steering.time_to_go_s;
    m = c.memory;
  }
  return failed("did not converge in " + std::to_string(max_iterations) + " iterations", memory);
}

bool target_plane_normal(const Vec3& r, const Vec3& v, double inclination_rad, Vec3& normal) {
  // In the local frame at r (u up, e east, n north; z = cos(lat) n + sin(lat) u) a normal in the
  // plane of u's complement is h = b e + c n with h . z = c cos(lat) = cos i.
  const Vec3 u = unit(r);
  const Vec3 z{0.0, 0.0, 1.0};
  Vec3 e = cross(z, u);
  if (norm(e) < 1e-12) return false;  // over a pole: every plane through it is polar
  e = unit(e);
  const Vec3 n = cross(u, e);
  const double cos_lat = dot(z, n);
  const double c = std::cos(inclination_rad) / cos_lat;
  if (!(std::abs(c) <= 1.0)) return false;
  const double b = std::sqrt(1.0 - c * c);
  // Direction of motion h x u = c e - b n (e x u = -n, n x u = e): heading sin = c, cos = -b.
  const Vec3 h1 = b * e + c * n, h2 = -b * e + c * n;
  const Vec3 d1 = cross(h1, u), d2 = cross(h2, u);
  normal = dot(d1, v) >= dot(d2, v) ? h1 : h2;
  return true;
}

}  // namespace ascent
