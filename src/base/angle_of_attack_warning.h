// An angle-of-attack warning as the results record it: analysis/angle_of_attack_watch.h finds
// them, the solve keeps them in its summary, the outputs and the command line print them.
#pragma once

#include <string>

namespace ascent {

// The final flight flew at an angle of attack outside the range where the aerodynamic fits hold
// while q mattered (analysis/angle_of_attack_watch.h): a warning, not a failure.
struct AngleOfAttackWarning {
  std::string stage;
  double start_time_s = 0.0;  // the episode's first and last mesh points beyond the limit
  double end_time_s = 0.0;
  double time_s = 0.0;        // where |alpha| was largest in it
  double alpha_rad = 0.0;     // there
  double dynamic_pressure_pa = 0.0;  // there
};

}  // namespace ascent
