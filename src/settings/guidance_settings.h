// Closed-loop guidance as the mission states it (contract, "Closed-loop guidance"): which law,
// the first burn it steers (that burn and every later one), the orbit at cutoff and how often
// the steering is recomputed. Plain data, SI.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace ascent {

enum class GuidanceLaw { upfg };

struct GuidanceTargetSettings {
  double perigee_altitude_m = 0.0;
  double apogee_altitude_m = 0.0;
  std::optional<double> inclination_rad;  // absent: the plane of the velocity at guidance start
};

struct GuidanceSettings {
  GuidanceLaw law = GuidanceLaw::upfg;
  std::string from;            // the id of the first guided stage of motion
  std::size_t from_index = 0;  // its index
  GuidanceTargetSettings target;
  double cycle_s = 1.0;
};

}  // namespace ascent
