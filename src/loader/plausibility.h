// Values that load but that no launch vehicle has: a bare number is SI, so a forgotten unit
// (`vacuum_thrust: 60` is 60 N, not 60 klbf) flies a 277 855 s burn and fails as a ground impact
// far from the cause. These are warnings, not errors (the contract allows any positive thrust):
// each names the key to look at. Thresholds, each far outside what real stages do:
//  * a burn longer than an hour (kMaxPlausibleBurn_s): single burns of chemical launch stages
//    last minutes (Saturn V's S-II about 6.5 min, the Shuttle's main engines about 8.5 min, the
//    longest upper-stage burns, Delta IV's RL10B-2, under 20 min);
//  * a thrust-to-weight ratio at ignition, T_vac / (M0 g0), below 0.1 or above 20: the weakest
//    upper stages ignite at about 0.2 to 0.3 (Ariane 5's ESC-A, Delta IV's DCSS with their
//    payloads), first stages at 1.2 to 2, solid motors at a few; 20 is an acceleration of 20 g at
//    ignition, which no launch stage reaches even at burnout.
#pragma once

#include <string>
#include <vector>

#include "settings/mission_settings.h"

namespace ascent::loader {

inline constexpr double kMaxPlausibleBurn_s = 3600.0;
inline constexpr double kMinPlausibleThrustToWeight = 0.1;
inline constexpr double kMaxPlausibleThrustToWeight = 20.0;

// One sentence per implausible value, naming its key ("burn1.duration: ..."), in stage order;
// empty for a plausible mission.
std::vector<std::string> implausible_values(const MissionSettings& mission);

}  // namespace ascent::loader
