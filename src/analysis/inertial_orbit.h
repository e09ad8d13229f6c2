// The two-body orbit through a flown ECI state (flight: rotating_earth): the injection the 3-D
// model measures, rather than the post-hoc Eq. (25)-(26) correction of analysis/injection.h.
// Frame as the contract's: z the rotation axis (north); local frame u = r/|r|, e = unit(z x u),
// n = u x e.
#pragma once

#include "base/injection_record.h"
#include "base/vec3.h"

namespace ascent {

// Below these, the node line (sin i) or the perigee direction (e) is taken not to exist, and the
// angles measured from it are NaN (the contract's null rules).
inline constexpr double kNodeLineMinSinInclination = 1e-9;
inline constexpr double kPerigeeMinEccentricity = 1e-9;
// Below this |r x v| / (|r| |v|) (the sine of the angle between r and v) the state is radial and
// has no orbit plane: r x v is then rounding, and the plane it would give is noise (a vertical
// flight's i = 162.83 deg from h of 1e-13 of |r||v|). The contract's 3-D section.
inline constexpr double kPlaneMinSinRadial = 1e-9;

// Every element of `Injection` from the inertial state (r, v), `flown` true. The size and shape
// (a, perigee, apogee, period, kind) come from analysis/orbit_elements.h's orbit_from_state, so
// the two flight models agree on them; the eccentricity is |e_vec| of the eccentricity vector
// (see the .cpp for why). `launch_azimuth_rad` and `rotation_speed_m_s` are the caller's: 0 and
// NaN here. NaN where undefined: raan and the argument of perigee when sin i < 1e-9, the argument
// of perigee and the true anomaly when e < 1e-9; inclination, raan, argument of perigee and true
// anomaly when |r x v| < 1e-9 |r||v| (a radial state); the inertial azimuth when v has no horizontal part or
// r lies on the axis.
Injection injection_from_eci(double mu_m3_s2, double earth_radius_m, const Vec3& r, const Vec3& v);

}  // namespace ascent
