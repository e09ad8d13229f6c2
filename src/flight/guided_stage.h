// Closed-loop guidance inside a flight (contract, "Closed-loop guidance"): the UPFG of
// guidance/upfg_guidance.h fed from the flown state, its steering written into the stage's
// model for the right-hand side. The flight loop (flight/fly_with_events.h) asks it at each cycle
// boundary and lands the cutoff where the time to go reaches zero.
//  * Navigation is exact: r and v are the integrated state; the thrust acceleration is the
//    sensed one, |specific force| of physics/rotating_earth.h at that instant, so a flown thrust
//    that differs from the stated (thrust_scale, isp_scale) is measured, not known.
//  * The burns ahead are the stages as stated (PlannedGuidance::stated); the one under way has
//    its stated duration less the time it has burnt, and its exhaust speed as sensed (below).
//  * The target: perigee radius r_p, speed sqrt(mu (2/r_p - 2/(r_p + r_a))) horizontal (vis-viva,
//    inserted at perigee); the plane from the first cycle's state (guidance/upfg.h,
//    target_plane_normal) or, without an inclination, unit(r x v) there.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "flight/flight_outcome.h"
#include "flight/flight_plan.h"
#include "guidance/upfg.h"
#include "guidance/upfg_guidance.h"
#include "physics/eci_state.h"
#include "physics/rotating_earth.h"

namespace ascent {

class GuidedStages {
 public:
  explicit GuidedStages(const FlightPlan& plan) : plan_(plan) {}

  bool active() const { return guidance_.has_value(); }

  // A cycle at stage time t of stage i (launch time `time_s`), writing the steering into `model`.
  // false: guidance failed (outcome().failure says why).
  // `force`: a cycle even in the last second (at a burn-out, for the velocity still to go).
  bool cycle(std::size_t i, double t, double time_s, const EciState& x, StageModel& model, bool force = false) {
    const PlannedGuidance& g = *plan_.guidance;
    const double mu = plan_.environment.gravitational_parameter_m3_s2;
    if (!guidance_) {
      UpfgTarget target;
      target.radius_m = g.perigee_radius_m;
      target.speed_m_s = std::sqrt(mu * (2.0 / g.perigee_radius_m - 2.0 / (g.perigee_radius_m + g.apogee_radius_m)));
      target.flight_path_angle_rad = 0.0;
      if (g.has_inclination) {
        if (!target_plane_normal(x.position_m, x.velocity_m_s, g.inclination_rad, target.normal)) {
          const double latitude = std::asin(x.position_m.z / norm(x.position_m)) * 180.0 / M_PI;
          char buffer[96];
          std::snprintf(buffer, sizeof buffer, "target plane unreachable at latitude %.1f\u00b0", latitude);
          outcome_.failure = buffer;
          return false;
        }
      } else {
        target.normal = unit(cross(x.position_m, x.velocity_m_s));
      }
      guidance_.emplace(mu, target);
      outcome_.target_inclination_rad = std::acos(std::clamp(target.normal.z, -1.0, 1.0));
      outcome_.flown = true;
    }
    UpfgVehicle now;
    now.time_s = time_s;
    now.position_m = x.position_m;
    now.velocity_m_s = x.velocity_m_s;
    // Sensed with the axis flown now (before the first cycle: along the velocity, as the stage
    // before left it); in vacuum |T b / M| does not depend on the axis at all.
    const EciForceSample f = eci_forces(model, plan_.environment, plan_.frame, t, x, false);
    now.thrust_acceleration_m_s2 = norm(f.specific_force);
    for (std::size_t k = i; k < g.end; ++k) {
      UpfgBurn b = g.stated[k - g.first];
      if (k == i) b.burn_time_s -= t;
      now.burns.push_back(b);
    }
    // The exhaust speed of the burn under way as sensed: a constant thrust and flow give
    // 1/a_T(t) = (tau - t)/v_e, so two samples of the same burn give v_e = dt / d(1/a_T). What is
    // flown (isp_scale) is then measured as the thrust is; the stated value until two samples.
    if (sensed_stage_ == i && time_s > sensed_time_s_) {
      const double ve = (time_s - sensed_time_s_) / (1.0 / sensed_acceleration_ - 1.0 / now.thrust_acceleration_m_s2);
      const double stated = now.burns.front().exhaust_velocity_m_s;
      if (ve > 0.5 * stated && ve < 2.0 * stated) now.burns.front().exhaust_velocity_m_s = ve;
    }
    sensed_stage_ = i;
    sensed_time_s_ = time_s;
    sensed_acceleration_ = now.thrust_acceleration_m_s2;
    if (!force && !guidance_->runs_cycle(time_s)) return true;
    if (!guidance_->update(now)) {
      outcome_.failure = guidance_->failure();
      if (guidance_->cycles() == 0) outcome_.failure = "at its first cycle: " + outcome_.failure;
      return false;
    }
    steer(i, model);
    outcome_.cycles = guidance_->cycles();
    outcome_.velocity_to_go_m_s = guidance_->velocity_to_go_m_s();
    return true;
  }

  // The steering of the last cycle written into stage i's model (a stage entered between cycles).
  void steer(std::size_t i, StageModel& model) const {
    const UpfgSteering& s = guidance_->steering();
    const double stage_start_s = stage_start_s_of(i);
    model.guided = true;
    model.guided_lambda[0] = s.lambda.x;
    model.guided_lambda[1] = s.lambda.y;
    model.guided_lambda[2] = s.lambda.z;
    model.guided_lambda_dot[0] = s.lambda_dot.x;
    model.guided_lambda_dot[1] = s.lambda_dot.y;
    model.guided_lambda_dot[2] = s.lambda_dot.z;
    model.guided_time_s = s.time_s - stage_start_s;
  }

  // Launch time of the cutoff: the last cycle's time plus its time to go.
  double cutoff_time_s() const { return guidance_->steering_time_to_go_end(); }
  // Not below 0: the cutoff lands at the instant the countdown reaches 0, to rounding.
  double time_to_go_s(double time_s) const {
    return guidance_ ? std::max(0.0, guidance_->time_to_go(time_s)) : std::nan("");
  }

  // Where stage i started, from launch, as flown (a guided flight's stages start where the one
  // before ended: set by the flight loop).
  void set_stage_start(std::size_t i, double time_s) {
    if (starts_.size() <= i) starts_.resize(i + 1, 0.0);
    starts_[i] = time_s;
  }
  double stage_start_s_of(std::size_t i) const { return i < starts_.size() ? starts_[i] : 0.0; }

  GuidanceOutcome& outcome() { return outcome_; }
  const GuidanceOutcome& outcome() const { return outcome_; }

 private:
  const FlightPlan& plan_;
  std::optional<UpfgGuidance> guidance_;
  GuidanceOutcome outcome_;
  std::vector<double> starts_;
  std::size_t sensed_stage_ = static_cast<std::size_t>(-1);  // the last sample of a_T: its stage,
  double sensed_time_s_ = 0.0;                                // time and value
  double sensed_acceleration_ = 0.0;
};

}  // namespace ascent
