// The difference of two angles on a circle, the shorter way round, in (-pi, pi]: 359 deg against
// 1 deg is -2 deg, not 358. One rule for a target's residual (solve/trial.cpp) and an expected
// value's miss (check/expectations.cpp), which wrapped each on its own (std::remainder alone
// gives -pi for a half turn; both now give +pi).
#pragma once

#include <cmath>

namespace ascent {

inline double circle_difference_rad(double difference_rad) {
  const double wrapped = std::remainder(difference_rad, 2.0 * M_PI);
  return wrapped == -M_PI ? M_PI : wrapped;
}

}  // namespace ascent
