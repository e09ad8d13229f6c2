#include "solve/small_linear.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace ascent {

std::optional<std::vector<double>> solve_dense(std::vector<double> a, std::vector<double> b) {
  const std::size_t n = b.size();
  double largest = 0.0;
  for (double v : a) largest = std::max(largest, std::fabs(v));
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t pivot = k;
    for (std::size_t i = k + 1; i < n; ++i)
      if (std::fabs(a[i * n + k]) > std::fabs(a[pivot * n + k])) pivot = i;
    if (!(std::fabs(a[pivot * n + k]) > 1e-300 + 1e-15 * largest)) return std::nullopt;
    if (pivot != k) {
      for (std::size_t j = 0; j < n; ++j) std::swap(a[k * n + j], a[pivot * n + j]);
      std::swap(b[k], b[pivot]);
    }
    for (std::size_t i = k + 1; i < n; ++i) {
      const double f = a[i * n + k] / a[k * n + k];
      for (std::size_t j = k; j < n; ++j) a[i * n + j] -= f * a[k * n + j];
      b[i] -= f * b[k];
    }
  }
  std::vector<double> x(n);
  for (std::size_t k = n; k-- > 0;) {
    double s = b[k];
    for (std::size_t j = k + 1; j < n; ++j) s -= a[k * n + j] * x[j];
    x[k] = s / a[k * n + k];
  }
  return x;
}

std::vector<double> least_squares_multipliers(const std::vector<double>& a, std::size_t m, std::size_t n,
                                              const std::vector<double>& g) {
  if (m == 0) return {};
  std::vector<double> normal(m * m, 0.0), rhs(m, 0.0);
  double diagonal = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t k = 0; k < m; ++k) {
      double s = 0.0;
      for (std::size_t j = 0; j < n; ++j) s += a[i * n + j] * a[k * n + j];
      normal[i * m + k] = s;
    }
    for (std::size_t j = 0; j < n; ++j) rhs[i] -= a[i * n + j] * g[j];
    diagonal = std::max(diagonal, normal[i * m + i]);
  }
  for (std::size_t i = 0; i < m; ++i) normal[i * m + i] += 1e-12 * diagonal + 1e-300;
  return solve_dense(normal, rhs).value_or(std::vector<double>(m, 0.0));
}

}  // namespace ascent
