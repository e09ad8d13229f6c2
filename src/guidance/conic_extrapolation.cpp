// Universal-variable Kepler propagation (see conic_extrapolation.h for the equations' source).
#include "guidance/conic_extrapolation.h"

#include <cmath>

namespace ascent {

double stumpff_c(double z) {
  if (z > 1e-6) return (1.0 - std::cos(std::sqrt(z))) / z;
  if (z < -1e-6) return (std::cosh(std::sqrt(-z)) - 1.0) / (-z);
  // 1/2 - z/24 + z^2/720: the series, exact to rounding for |z| <= 1e-6.
  return 0.5 - z / 24.0 + z * z / 720.0;
}

double stumpff_s(double z) {
  if (z > 1e-6) {
    const double s = std::sqrt(z);
    return (s - std::sin(s)) / (s * s * s);
  }
  if (z < -1e-6) {
    const double s = std::sqrt(-z);
    return (std::sinh(s) - s) / (s * s * s);
  }
  return 1.0 / 6.0 - z / 120.0 + z * z / 5040.0;
}

std::optional<ConicState> propagate_conic(double mu, const Vec3& r0, const Vec3& v0, double dt) {
  const double r0n = norm(r0);
  if (!(r0n > 0.0) || !(mu > 0.0)) return std::nullopt;
  if (dt == 0.0) return ConicState{r0, v0};
  const double sqrt_mu = std::sqrt(mu);
  const double rv = dot(r0, v0) / sqrt_mu;  // r0 . v0 / sqrt(mu)
  const double alpha = 2.0 / r0n - dot(v0, v0) / mu;  // 1/a (BMW Eq. 4.4-7's reciprocal)

  // The first guess of x: sqrt(mu) dt alpha on an ellipse (BMW Eq. 4.5-1), sqrt(mu) dt / r0 else.
  double x = alpha > 1e-12 ? sqrt_mu * dt * alpha : sqrt_mu * dt / r0n;
  double r = r0n;
  bool converged = false;
  for (int i = 0; i < 50; ++i) {
    const double z = alpha * x * x;
    const double c = stumpff_c(z), s = stumpff_s(z);
    // Kepler's equation in x (BMW Eq. 4.4-14) and its derivative, r (Eq. 4.4-17).
    const double t = (rv * x * x * c + (1.0 - r0n * alpha) * x * x * x * s + r0n * x) / sqrt_mu;
    r = x * x * c + rv * x * (1.0 - z * s) + r0n * (1.0 - z * c);
    const double step = sqrt_mu * (dt - t) / r;
    x += step;
    if (std::abs(step) <= 1e-12 * std::max(1.0, std::abs(x))) {
      converged = true;
      break;
    }
  }
  if (!converged || !std::isfinite(x)) return std::nullopt;
  const double z = alpha * x * x;
  const double c = stumpff_c(z), s = stumpff_s(z);
  // f and g and their rates (BMW Eq. 4.5-9 ... 4.5-13).
  const double f = 1.0 - x * x * c / r0n;
  const double g = dt - x * x * x * s / sqrt_mu;
  const Vec3 position = f * r0 + g * v0;
  const double rn = norm(position);
  const double f_dot = sqrt_mu / (r0n * rn) * x * (z * s - 1.0);
  const double g_dot = 1.0 - x * x * c / rn;
  return ConicState{position, f_dot * r0 + g_dot * v0};
}

}  // namespace ascent
