// The injection state of a solved flight, seen from an inertial frame, and the orbit it enters:
// Eq. (25)-(26) (analysis/earth_rotation.h) applied to the final stationary-Earth state, then
// the two-body elements of the inertial state (analysis/orbit_elements.h). This replaces the
// report's hand work after a run: Eq. (25)-(26) by hand, Fig. 3 read for the apogee.
#pragma once

#include "analysis/earth_rotation.h"
#include "base/injection_record.h"
#include "base/state_record.h"

namespace ascent {

// Where the rotation correction is taken and how the Earth is modelled.
struct InjectionSite {
  double latitude_rad = 0.0;          // L0
  double rotation_altitude_m = 0.0;   // y1: v0 = omega_E (R + y1) cos L0
  double gravitational_parameter_m3_s2 = 0.0;
  double earth_radius_m = 0.0;
  double rotation_rate_rad_s = kEarthRotationRate_rad_s;  // omega_E: environment.rotation_rate
};

// `final` is the stationary-Earth state at injection (speed v', flight-path angle psi, altitude);
// `launch_azimuth_rad` is a0. The orbit is the one through the inertial state at R + altitude.
Injection injection_at(const InjectionSite& site, const StateRecord& final, double launch_azimuth_rad);

}  // namespace ascent
