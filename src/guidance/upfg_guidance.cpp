#include "guidance/upfg_guidance.h"

namespace ascent {

bool UpfgGuidance::update(const UpfgVehicle& now) {
  const UpfgMemory from = memory_.started ? memory_ : upfg_first_memory(mu_, now, target_);
  const UpfgCycle c = upfg_cycle(mu_, now, target_, from);
  if (!c.ok) {
    failure_ = c.failure;
    return false;
  }
  memory_ = c.memory;
  const bool hold = cycles_ > 0 && c.steering.time_to_go_s < hold_s_;
  if (!hold) steering_ = c.steering;
  time_to_go_s_ = c.steering.time_to_go_s;
  cycle_time_s_ = now.time_s;
  velocity_to_go_ = c.steering.velocity_to_go_m_s;
  last_iterations_ = c.iterations;
  ++cycles_;
  return true;
}

}  // namespace ascent
