// Two-body (conic) propagation of a coasting state: UPFG's "conic state extrapolation" (Block 7
// of the UPFG block diagrams, Brand, Brown & Higgins, Space Shuttle GN&C Equation Document 24,
// 1973), solved here by the universal-variable form of Kepler's equation (Bate, Mueller & White,
// Fundamentals of Astrodynamics, 1971, Sec. 4.4-4.5, Eq. 4.4-14, 4.5-9 ... 4.5-13 for f and g).
// Pure: no file, no settings, only mu.
#pragma once

#include <optional>

#include "base/vec3.h"

namespace ascent {

struct ConicState {
  Vec3 position_m;
  Vec3 velocity_m_s;
};

// The state `dt_s` after (r0, v0) under -mu r/|r|^3 alone (dt may be negative). Empty when
// Newton's method on the universal anomaly does not converge in 50 iterations or the state is
// degenerate (r0 = 0).
std::optional<ConicState> propagate_conic(double mu_m3_s2, const Vec3& r0_m, const Vec3& v0_m_s, double dt_s);

// Stumpff's functions C(z) = (1 - cos sqrt z)/z and S(z) = (sqrt z - sin sqrt z)/sqrt(z)^3 (BMW
// Eq. 4.3-10, 4.3-11), continued to z <= 0 with cosh/sinh and by their series near 0.
double stumpff_c(double z);
double stumpff_s(double z);

}  // namespace ascent
