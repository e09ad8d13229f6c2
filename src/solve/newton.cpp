#include "solve/newton.h"

#include <cmath>
#include <utility>

namespace ascent {

bool solve_linear_system(std::vector<std::vector<double>> a, std::vector<double> b, std::vector<double>& x) {
  const std::size_t n = b.size();
  // Scale each column by its largest entry: the variables have different units (rad/s, s, kg).
  std::vector<double> column_scale(n, 0.0);
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) column_scale[j] = std::fmax(column_scale[j], std::fabs(a[i][j]));
    if (!(column_scale[j] > 0.0) || !std::isfinite(column_scale[j])) return false;
    for (std::size_t i = 0; i < n; ++i) a[i][j] /= column_scale[j];
  }
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t pivot = k;
    for (std::size_t i = k + 1; i < n; ++i)
      if (std::fabs(a[i][k]) > std::fabs(a[pivot][k])) pivot = i;
    if (!(std::fabs(a[pivot][k]) > 1e-12)) return false;
    std::swap(a[k], a[pivot]);
    std::swap(b[k], b[pivot]);
    for (std::size_t i = k + 1; i < n; ++i) {
      const double factor = a[i][k] / a[k][k];
      for (std::size_t j = k; j < n; ++j) a[i][j] -= factor * a[k][j];
      b[i] -= factor * b[k];
    }
  }
  x.assign(n, 0.0);
  for (std::size_t k = n; k-- > 0;) {
    double sum = b[k];
    for (std::size_t j = k + 1; j < n; ++j) sum -= a[k][j] * x[j];
    x[k] = sum / a[k][k];
  }
  for (std::size_t j = 0; j < n; ++j) x[j] /= column_scale[j];
  return true;
}

void broyden_update(std::vector<std::vector<double>>& jacobian, const std::vector<double>& dx,
                    const std::vector<double>& df, const std::vector<double>& scale) {
  const std::size_t n = dx.size();
  std::vector<double> weighted(n);  // D^-2 dx
  double denominator = 0.0;         // dx^T D^-2 dx
  for (std::size_t j = 0; j < n; ++j) {
    weighted[j] = dx[j] / (scale[j] * scale[j]);
    denominator += dx[j] * weighted[j];
  }
  if (!(denominator > 0.0)) return;  // no step: nothing learned
  for (std::size_t i = 0; i < n; ++i) {
    double predicted = 0.0;
    for (std::size_t j = 0; j < n; ++j) predicted += jacobian[i][j] * dx[j];
    const double miss = (df[i] - predicted) / denominator;
    for (std::size_t j = 0; j < n; ++j) jacobian[i][j] += miss * weighted[j];
  }
}

}  // namespace ascent
