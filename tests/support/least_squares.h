// The least-squares slope the numeric tests read convergence from: the observed order of a
// method (error against the number of steps) or how an error follows a tolerance. Shared by the
// unit and regression tests so that every order the suite asserts is fitted the same way.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace ascent::testing {

// The slope of the least-squares line through (x[i], y[i]).
inline double fitted_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// The observed order: the slope of -log(error) against log(N), N the steps (or intervals).
inline double fitted_order(const std::vector<int>& steps, const std::vector<double>& errors) {
  std::vector<double> x, y;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    x.push_back(std::log(static_cast<double>(steps[i])));
    y.push_back(-std::log(errors[i]));
  }
  return fitted_slope(x, y);
}

}  // namespace ascent::testing
