// The integrate-and-correct pipeline: every target solved in order (the report's self-correcting
// mode), then the final flight from launch with every converged value in place.
#pragma once

#include <cstddef>
#include <limits>
#include <functional>
#include <string>
#include <vector>

#include "settings/mission_settings.h"
#include "solve/summary.h"

namespace ascent {

// One row of the final flight: a stage's start or the end of one of its steps.
struct TrajectoryRow {
  std::size_t stage_index = 0;
  StateRecord state;
  double alpha_rad = 0.0;
  double thrust_n = 0.0;
  double drag_n = 0.0;   // (C_D0 + C_DL alpha^2) q S
  double lift_n = 0.0;   // dC_L/dalpha q S sin(alpha), the Eq. (17) term
  double mach = 0.0;     // NaN where undefined (rho = 0)
  double dynamic_pressure_pa = 0.0;
  // Extras after the contract's columns. The velocity budget so far (physics/loss_budget.h),
  // integrated from launch, so ideal - the four losses = speed at every row, to rounding.
  double ideal_delta_v_m_s = 0.0;  // integral of T_vac / M
  double gravity_loss_m_s = 0.0;   // integral of g sin(psi)
  double drag_loss_m_s = 0.0;      // integral of D / M
  double steering_loss_m_s = 0.0;  // integral of (T / M)(1 - cos alpha)
  double back_pressure_loss_m_s = 0.0;  // integral of (T_vac - T) / M
  // 3-D: the instantaneous impact point (analysis/impact_point.h), NaN when the arc stays up.
  double impact_latitude_rad = std::numeric_limits<double>::quiet_NaN();
  double impact_longitude_rad = std::numeric_limits<double>::quiet_NaN();
  double rotation_loss_m_s = 0.0;  // 3-D: integral of v_rel/|v_rel| . (omega x (omega x r))
  double acceleration_g = 0.0;     // sensed: |thrust + lift + drag| / M over g0 = 9.80665 m/s^2
  // A guided mission's (contract, "Closed-loop guidance"): the time to go (NaN outside guided
  // burns) and the unit thrust axis in ECI.
  double time_to_go_s = std::numeric_limits<double>::quiet_NaN();
  Vec3 body_axis;
};

// A target's trial: `value` flown, giving `residual`. `index` counts trials from 1.
struct TrialEvent {
  std::size_t target_index = 0;
  std::size_t index = 0;
  std::vector<double> values;     // one per `vary` path
  std::vector<double> residuals;  // one per goal; NaN where the trial failed
  double next_value = 0.0;  // the secant's next iterate (after a failed trial, the step back); NaN
                            // for the two guesses, the last trial and Newton
  std::string failure;      // what made the trial fail, where; empty when it flew
};

struct SolveObservers {
  std::function<void(const TrialEvent&)> on_trial;          // the live iteration log
  std::function<void(const TrajectoryRow&)> on_trajectory;  // rows of the final flight only
  // false: the final flight records only each stage's end and the final state (bit for bit the
  // same), without trajectory rows, budget or events: all that a sweep's row needs, and cheaper.
  bool final_flight_details = true;
  // With a capability block: each payload flown, after its targeting (solve/payload_capability.h).
  std::function<void(const CapabilityTrial&)> on_capability_trial;
  // With an optimize block: after each of the solver's iterations (solve/optimize.h).
  std::function<void(const OptimizationProgress&)> on_optimization_progress;
  // With an optimize block: threads that fly a gradient's finite differences (solve --jobs); the
  // result is the same bit for bit for every number.
  unsigned gradient_jobs = 1;
};

Summary solve_mission(const MissionSettings& mission, const SolveObservers& observers = {});

}  // namespace ascent
