#include "report/sample_statistics.h"

#include <algorithm>
#include <cmath>

namespace ascent::report {

double percentile(const std::vector<double>& sorted, double q) {
  const std::size_t n = sorted.size();
  const double h = static_cast<double>(n - 1) * q;
  // numpy clips the lower index into [0, n − 1] and takes the upper one as its successor, also
  // clipped: at q = 1 both are x_{n−1}.
  const double below = std::floor(h);
  const std::size_t i = std::min(static_cast<std::size_t>(std::max(below, 0.0)), n - 1);
  const std::size_t j = std::min(i + 1, n - 1);
  const double t = h - below;
  const double a = sorted[i], b = sorted[j];
  const double difference = b - a;
  // numpy's _lerp: a + (b − a)·t, or from the other end for t ≥ 1/2, which keeps the result
  // monotone in t and exact at t = 1.
  return t >= 0.5 ? b - difference * (1.0 - t) : a + difference * t;
}

namespace {

// log(e^a + e^b) without overflow or underflow.
double log_add(double a, double b) {
  const double high = std::max(a, b), low = std::min(a, b);
  return high + std::log1p(std::exp(low - high));
}

}  // namespace

std::optional<std::size_t> upper_order_statistic_bound(std::size_t n, double p, double confidence) {
  if (n == 0) return std::nullopt;
  // x_k (0-based) bounds the quantile when P(X ≤ k) ≥ confidence for X ~ Binomial(n, p), i.e.
  // when the upper tail P(X ≥ k + 1) = Σ_{j=k+1}^{n} C(n, j) p^j (1 − p)^(n−j) is at most
  // 1 − confidence. The tail is summed from j = n down, each term from the one above it,
  // pmf(j − 1) = pmf(j) · j / (n − j + 1) · (1 − p) / p, in logarithms: p^n underflows a double
  // from n ≈ 550000 on for p = 0.99865.
  const double log_allowed = std::log(1.0 - confidence);
  const double log_odds = std::log1p(-p) - std::log(p);
  double log_pmf = static_cast<double>(n) * std::log(p);  // log P(X = n)
  double log_tail = log_pmf;                               // log P(X ≥ n)
  if (log_tail > log_allowed) return std::nullopt;        // not even x_{n−1} bounds it
  std::size_t k = n - 1;  // bounds: P(X ≥ k + 1) ≤ 1 − confidence
  while (k > 0) {
    const double j = static_cast<double>(k + 1);  // log_tail is log P(X ≥ j); add P(X = k)
    log_pmf += std::log(j) - std::log(static_cast<double>(n) - j + 1.0) + log_odds;
    const double wider = log_add(log_tail, log_pmf);  // log P(X ≥ k)
    if (wider > log_allowed) break;                   // x_{k−1} would not bound it
    log_tail = wider;
    --k;
  }
  return k;
}

SampleStatistics sample_statistics(std::vector<double> values) {
  SampleStatistics s;
  s.n = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  // The mean and the sum of squares about it in two passes: the textbook one-pass formula loses
  // the digits of a small spread around a large value (a final time of 290 ± 1e-6 s).
  double sum = 0.0;
  for (double x : values) sum += x;
  const double mean = sum / static_cast<double>(s.n);
  s.mean = mean;
  if (s.n > 1) {
    double squares = 0.0;
    for (double x : values) squares += (x - mean) * (x - mean);
    s.sd = std::sqrt(squares / static_cast<double>(s.n - 1));
  }
  s.min = values.front();
  s.max = values.back();
  s.p00135 = percentile(values, kLowTail);
  s.p50 = percentile(values, 0.5);
  s.p99865 = percentile(values, kHighTail);
  if (const std::optional<std::size_t> k = upper_order_statistic_bound(s.n, kHighTail, kBoundConfidence)) {
    s.p99865_at_90 = values[*k];
  }
  return s;
}

}  // namespace ascent::report
