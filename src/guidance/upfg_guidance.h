// UPFG run over a guided flight: the cycles in order, each from the memory the last one left,
// and the steering held in its last form in the final seconds, when the linear-tangent law's
// turning rate is the quotient of two vanishing integrals (Q - S J / L ~ t_go^4) and amplifies
// every rounding of r_go (the Shuttle froze its steering the same way before main engine
// cutoff). The time to go is recomputed at every cycle until the last second, then counts down
// with the clock: a pass at t_go of a few hundredths of a second is ill-conditioned as a whole
// (33 iterations, 0.3 km of apogee in the two-burn unit test). Pure: the caller owns the flight,
// this owns only what guidance remembers.
#pragma once

#include <string>

#include "guidance/upfg.h"

namespace ascent {

class UpfgGuidance {
 public:
  // Steering is held once the time to go falls below `hold_s`, cycles end below `final_s`.
  UpfgGuidance(double mu_m3_s2, const UpfgTarget& target, double hold_s = 4.0, double final_s = 1.0)
      : mu_(mu_m3_s2), target_(target), hold_s_(hold_s), final_s_(final_s) {}

  // Whether a cycle due at time t runs: always the first, then while the time to go is above
  // final_s.
  bool runs_cycle(double t) const { return cycles_ == 0 || time_to_go(t) >= final_s_; }

  // A cycle at `now`: false with failure() set when UPFG fails (the first cycle converges from
  // scratch; later ones from the last cycle's memory).
  bool update(const UpfgVehicle& now);

  const std::string& failure() const { return failure_; }
  int cycles() const { return cycles_; }
  int last_iterations() const { return last_iterations_; }
  bool started() const { return memory_.started; }
  // The thrust direction at time t (the linear-tangent form of the last cycle that steered).
  Vec3 direction(double t) const { return steering_.direction(t); }
  // The time to go at time t: the last cycle's, less the time since it.
  double time_to_go(double t) const { return time_to_go_s_ - (t - cycle_time_s_); }
  // The launch time at which the time to go reaches zero, by the last cycle.
  double steering_time_to_go_end() const { return cycle_time_s_ + time_to_go_s_; }
  // |v_go| at the last cycle.
  double velocity_to_go_m_s() const { return norm(velocity_to_go_); }
  const UpfgSteering& steering() const { return steering_; }
  const UpfgTarget& target() const { return target_; }

 private:
  double mu_;
  UpfgTarget target_;
  double hold_s_;
  double final_s_;
  UpfgMemory memory_;
  UpfgSteering steering_;
  double time_to_go_s_ = 0.0;
  double cycle_time_s_ = 0.0;
  Vec3 velocity_to_go_;
  int cycles_ = 0;
  int last_iterations_ = 0;
  std::string failure_;
};

}  // namespace ascent
