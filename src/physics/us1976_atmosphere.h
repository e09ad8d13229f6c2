// The U.S. Standard Atmosphere 1976, 0-86 km, as a pure function of geometric altitude.
//
// The model (NOAA/NASA/USAF, "U.S. Standard Atmosphere, 1976", sections 1.2-1.3):
//  * geopotential altitude H = r0 z / (r0 + z), r0 = 6356.766 km (the standard's own Earth
//    radius, not EnvironmentSettings::earth_radius_m, which only sets gravity in the flight);
//  * seven layers in H with a linear molecular-scale temperature T_M = T_b + L_b (H - H_b):
//      H_b km   0    11   20   32   47   51   71   (84.852 top)
//      L_b K/km -6.5 0    +1.0 +2.8 0    -2.8 -2.0
//    T_M(0) = 288.15 K, P(0) = 101325 Pa; each base T_b and P_b is computed by running the layer
//    below up to its top (so P is continuous to rounding), giving the standard's 216.65 K ...
//    186.946 K and 22632.06 Pa ... 0.3733836 Pa;
//  * hydrostatic pressure: P = P_b (T_b / T_M)^(g0' M0 / (R* L_b)), or P_b exp(-g0' M0 (H - H_b)
//    / (R* T_b)) where L_b = 0, with g0' M0 / R* = 9.80665 * 28.9644 / 8314.32 = 0.0341632 K/m;
//  * rho = P M0 / (R* T_M), c = sqrt(gamma R* T_M / M0), gamma = 1.4: density and the speed of
//    sound use T_M (M0 = 28.9644 kg/kmol throughout, the standard's convention below 86 km);
//  * temperature_k is the kinetic temperature T = T_M M / M0: equal to T_M below 80 km; from 80
//    to 86 km the standard's Table 8 ratio M/M0 (1 at 80 km down to 0.999579 at 86 km, every
//    0.5 km) interpolated linearly in z, so T(86 km) = 186.867 K against T_M = 186.946 K.
//
// Outside 0-86 km (not the 1976 standard; documented choices):
//  * Above the top of the seventh layer, H > 84.852 km (z > 85.99995 km, "86 km"): an isothermal
//    extension at T_M = 186.946 K, P = P_7 exp(-g0' M0 (H - 84.852 km) / (R* 186.946 K)), and
//    M/M0 held at 0.999579. P, rho, c and T are continuous at 86 km (no event needed there) and
//    never reach zero. Against the 1976 standard's own upper-atmosphere values: rho(90 km) =
//    3.417e-6 kg/m^3 (standard 3.416e-6), rho(100 km) = 5.80e-7 (5.60e-7), rho(120 km) = 1.70e-8
//    (2.22e-8), rho(150 km) = 8.8e-11 (2.08e-9). Above ~110 km this under-estimates increasingly
//    (the real thermosphere heats up), but there even orbital speed gives a dynamic pressure of a
//    few Pa at most, against tens of kPa at max-q: the choice moves drag only far below anything
//    a trajectory resolves. c stays 274.1 m/s, so the Mach number stays defined (unlike rally6's
//    vacuum above 140 km).
//  * Below z = 0 the first layer (lapse -6.5 K/km) is extrapolated downwards, as the 1976 standard
//    itself does to -5 km; the formula stays finite for any z > -r0.
#pragma once

#include <vector>

#include "base/standard_gravity.h"
#include "physics/atmosphere_profile.h"

namespace ascent {

namespace us1976 {
inline constexpr double kEarthRadiusM = 6356766.0;             // r0
inline constexpr double kMolarMassKg_kmol = 28.9644;           // M0
inline constexpr double kGasConstantJ_kmolK = 8.31432e3;       // R*
inline constexpr double kTopGeopotentialAltitudeM = 84852.0;   // the top of the seventh layer
}  // namespace us1976

// H = r0 z / (r0 + z), both in m.
double us1976_geopotential_altitude_m(double geometric_altitude_m);

// T_M, the temperature that sets rho and c (isothermal 186.946 K above 86 km).
double us1976_molecular_temperature_k(double geometric_altitude_m);

// Pressure, density, speed of sound (from T_M) and kinetic temperature at geometric altitude z.
AtmosphereProfile us1976_profile(double geometric_altitude_m);

// The same as an AtmosphereSample, for the dispatch in physics/atmosphere.cpp.
AtmosphereSample us1976_atmosphere(double geometric_altitude_m);

// The geometric altitudes of the layer bases above 0 (H_b = 11, 20, 32, 47, 51, 71 km and the
// 84.852 km top of the seventh layer), ascending: where the temperature gradient jumps, so that
// rho and c kink. Integrators end their steps there (physics/atmosphere.h atmosphere_edges_m).
std::vector<double> us1976_layer_edges_m();

}  // namespace ascent
