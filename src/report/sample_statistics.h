// Statistics of one sample of numbers, as `ascent stats` reports them for each sweep column:
// pure functions, no I/O. The two definitions that matter to a reader comparing with another
// tool are fixed here: the percentile is numpy's default ("linear", Hyndman & Fan's definition 7),
// and the tolerance bound is the distribution-free one of order statistics (Hanson & Beard,
// NASA/TP-2010-216447, the "99.865 % with 90 % confidence" of Monte Carlo requirements).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace ascent::report {

// The q-quantile (0 <= q <= 1) of `sorted` (ascending, not empty): x_0 <= ... <= x_{n-1}
// interpolated linearly at h = (n - 1)·q, as numpy.quantile's default method computes it
// (the interpolation written from the upper neighbour when the fraction is at least 1/2, so the
// result is the same double as numpy's).
double percentile(const std::vector<double>& sorted, double q);

// The 0-based index k of the smallest order statistic x_k of n draws that is at or above the
// population's p-quantile with probability at least `confidence`, or nullopt when even the
// largest (k = n − 1) is not: P(x_k ≥ ξ_p) = P(Binomial(n, p) ≤ k), so k is the smallest with
// that binomial CDF ≥ confidence. For p = 0.99865 and confidence 0.9 the largest value serves
// from n = 1705 on (1 − p^n ≥ 0.9 ⇔ n ≥ ln 0.1 / ln p = 1704.4).
std::optional<std::size_t> upper_order_statistic_bound(std::size_t n, double p, double confidence);

// The contract's numbers for one column; every one is empty when the sample is (n = 0), `sd`
// also when n = 1, and `p99865_at_90` when n is too small (see above).
struct SampleStatistics {
  std::size_t n = 0;
  std::optional<double> mean, sd, min, p00135, p50, p99865, max, p99865_at_90;
};

// The contract's percentiles: 0.135 %, 50 % and 99.865 % (the ±3σ points of a normal
// distribution); the bound at 90 % confidence.
inline constexpr double kLowTail = 0.00135;
inline constexpr double kHighTail = 0.99865;
inline constexpr double kBoundConfidence = 0.9;

// `values` in any order, each finite.
SampleStatistics sample_statistics(std::vector<double> values);

}  // namespace ascent::report
