// g0, standard gravity: 9.80665 m/s^2 exactly (3rd CGPM, 1901). One constant for every use: the
// unit `g` and the pound-force (units/), a specific impulse's exhaust speed (vehicle/), the
// US 1976 atmosphere's g0' (physics/), accelerations reported in g (solve/, output/).
#pragma once

namespace ascent {

inline constexpr double kStandardGravity_m_s2 = 9.80665;

}  // namespace ascent
