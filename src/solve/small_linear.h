// Dense linear algebra of the optimiser's small systems (the feasibility phase's m x m normal
// equations, the multipliers' least squares): a handful of rows, so Gaussian elimination with
// partial pivoting (Golub & Van Loan, Matrix Computations, 4th ed., Algorithm 3.4.1) is exact
// enough and needs no library.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace ascent {

// Solves A x = b, A row-major n x n; nullopt when A is singular to working precision.
std::optional<std::vector<double>> solve_dense(std::vector<double> a, std::vector<double> b);

// The least-squares solution of min |A^T y + g| over y, A row-major m x n (m rows, each a
// gradient over n components), through the normal equations (A A^T + ridge I) y = -A g with a
// ridge of 1e-12 of the largest diagonal, so that dependent rows share their multiplier.
std::vector<double> least_squares_multipliers(const std::vector<double>& a, std::size_t m, std::size_t n,
                                              const std::vector<double>& g);

}  // namespace ascent
