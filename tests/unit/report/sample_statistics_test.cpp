// `ascent stats`' numbers for one column (report/sample_statistics.h), against values worked by
// hand. Where they come from:
//  * the percentile: numpy's default ("linear") definition, h = (n − 1)·q, on the sample
//    {3, 1, 4, 1, 5} (sorted 1, 1, 3, 4, 5), each case worked out in its comment; numpy 1.24's
//    np.quantile gives the same doubles (checked once by hand: np.quantile(a, 0.99865) = 4.9946);
//  * the order-statistic bound: x_k bounds the p-quantile with confidence c when
//    P(Binomial(n, p) ≤ k) ≥ c (Hanson & Beard, NASA/TP-2010-216447). For p = 1/2 the binomial
//    sums are sixteenths and such, below; for p = 0.99865 the largest value serves when
//    1 − p^n ≥ 0.9, i.e. n ≥ ln 0.1 / ln 0.99865 = 1704.4, so from n = 1705 on (the figure issue 21
//    quotes), and the second largest when p^n·(1 + n(1 − p)/p) ≤ 0.1: 0.100089 at n = 2879,
//    0.099982 at n = 2880.
// Tolerances: exact where the arithmetic is (sums of small integers, one subtraction); 4 ulps
// (EXPECT_DOUBLE_EQ) where h = (n − 1)·q is itself rounded.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "report/sample_statistics.h"

namespace ascent::report {
namespace {

const std::vector<double> kSorted{1, 1, 3, 4, 5};

TEST(Percentile, InterpolatesLinearlyAtNMinusOneTimesQ) {
  EXPECT_EQ(percentile(kSorted, 0.0), 1.0);   // h = 0
  EXPECT_EQ(percentile(kSorted, 0.5), 3.0);   // h = 2: x_2
  EXPECT_EQ(percentile(kSorted, 1.0), 5.0);   // h = 4: x_4, no neighbour above
  EXPECT_DOUBLE_EQ(percentile(kSorted, 0.3), 1.4);   // h = 1.2: 1 + 0.2·(3 − 1)
  EXPECT_DOUBLE_EQ(percentile(kSorted, 0.6), 3.4);   // h = 2.4: 3 + 0.4·(4 − 3)
  EXPECT_DOUBLE_EQ(percentile(kSorted, 0.875), 4.5);  // h = 3.5: halfway from 4 to 5
}

TEST(Percentile, TheContractsTailsOfFivePoints) {
  // h = 4·0.00135 = 0.0054, between two equal values: 1 exactly.
  EXPECT_EQ(percentile(kSorted, kLowTail), 1.0);
  // h = 4·0.99865 = 3.9946: 4 + 0.9946·(5 − 4), written from above as numpy does: 5 − 0.0054.
  EXPECT_DOUBLE_EQ(percentile(kSorted, kHighTail), 4.9946);
}

TEST(Percentile, OneValueIsEveryPercentile) {
  EXPECT_EQ(percentile({7.5}, 0.0), 7.5);
  EXPECT_EQ(percentile({7.5}, kHighTail), 7.5);
  EXPECT_EQ(percentile({7.5}, 1.0), 7.5);
}

TEST(OrderStatisticBound, MedianOfAFairCoinBySixteenths) {
  // p = 1/2, c = 0.9. n = 3: P(X ≥ 3) = 1/8 = 0.125 > 0.1: not even the largest serves.
  EXPECT_FALSE(upper_order_statistic_bound(3, 0.5, 0.9));
  // n = 4: P(X ≥ 4) = 1/16 ≤ 0.1, P(X ≥ 3) = 5/16 > 0.1: the largest, x_3.
  EXPECT_EQ(upper_order_statistic_bound(4, 0.5, 0.9), std::size_t{3});
  // n = 7: P(X ≥ 7) = 1/128, P(X ≥ 6) = 8/128 = 0.0625, P(X ≥ 5) = 29/128 = 0.227: x_5.
  EXPECT_EQ(upper_order_statistic_bound(7, 0.5, 0.9), std::size_t{5});
  EXPECT_FALSE(upper_order_statistic_bound(0, 0.5, 0.9));
}

TEST(OrderStatisticBound, TheLargestOf1705RunsBoundsThe99865thPercentileAt90Percent) {
  EXPECT_FALSE(upper_order_statistic_bound(1704, kHighTail, kBoundConfidence));  // 1 − p^1704 = 0.89996
  EXPECT_EQ(upper_order_statistic_bound(1705, kHighTail, kBoundConfidence), std::size_t{1704});  // 0.90009
  EXPECT_EQ(upper_order_statistic_bound(2879, kHighTail, kBoundConfidence), std::size_t{2878});  // still the largest
  EXPECT_EQ(upper_order_statistic_bound(2880, kHighTail, kBoundConfidence), std::size_t{2878});  // the second largest
}

TEST(OrderStatisticBound, AMillionRunsDoNotUnderflow) {
  // p^n underflows a double here (n·ln p = −1351), so the sum runs in logarithms. The number of
  // values below ξ_p has mean n·p = 998650 and sd 36.7, and the bound sits about 1.28 sd (the
  // normal's 90 % point) above it: 998697, which scipy.stats.binom.ppf(0.9, 1e6, 0.99865) gives too.
  EXPECT_EQ(upper_order_statistic_bound(1000000, kHighTail, kBoundConfidence), std::size_t{998697});
}

TEST(SampleStatistics, FivePointsWorkedByHand) {
  const SampleStatistics s = sample_statistics({3, 1, 4, 1, 5});
  EXPECT_EQ(s.n, 5u);
  EXPECT_DOUBLE_EQ(*s.mean, 2.8);  // 14 / 5
  // Deviations −1.8, −1.8, 0.2, 1.2, 2.2: squares sum to 12.8, over n − 1 = 4: 3.2.
  EXPECT_DOUBLE_EQ(*s.sd, std::sqrt(3.2));
  EXPECT_EQ(*s.min, 1.0);
  EXPECT_EQ(*s.max, 5.0);
  EXPECT_EQ(*s.p00135, 1.0);
  EXPECT_EQ(*s.p50, 3.0);
  EXPECT_DOUBLE_EQ(*s.p99865, 4.9946);
  EXPECT_FALSE(s.p99865_at_90);  // five runs bound nothing at 99.865 %
}

TEST(SampleStatistics, The1705thValueIsTheBoundFrom1705Runs) {
  // 1, 2, ..., n in reverse order: the bound is the largest, n, once n reaches 1705.
  for (std::size_t n : {1704u, 1705u}) {
    std::vector<double> values;
    for (std::size_t i = n; i >= 1; --i) values.push_back(static_cast<double>(i));
    const SampleStatistics s = sample_statistics(values);
    EXPECT_DOUBLE_EQ(*s.mean, (static_cast<double>(n) + 1) / 2);
    // h = (n − 1)·0.99865 between the values h + 1 and h + 2: the percentile is h + 1.
    EXPECT_NEAR(*s.p99865, static_cast<double>(n - 1) * kHighTail + 1.0, 1e-9);
    if (n == 1704) {
      EXPECT_FALSE(s.p99865_at_90);
    } else {
      EXPECT_EQ(s.p99865_at_90, 1705.0);
    }
  }
}

TEST(SampleStatistics, UndefinedWhereTheSampleIsTooSmall) {
  const SampleStatistics none = sample_statistics({});
  EXPECT_EQ(none.n, 0u);
  EXPECT_FALSE(none.mean || none.sd || none.min || none.p50 || none.max || none.p99865_at_90);
  const SampleStatistics one = sample_statistics({2.5});
  EXPECT_EQ(*one.mean, 2.5);
  EXPECT_FALSE(one.sd);  // n − 1 = 0
  EXPECT_EQ(*one.p99865, 2.5);
}

TEST(SampleStatistics, ASmallSpreadAroundALargeValueKeepsItsDigits) {
  // 1e9 ± 1: the one-pass Σx² − n·mean² would lose the spread to cancellation. Exactly:
  // mean 1e9, deviations −1, 0, 1, sd = sqrt(2 / 2) = 1.
  const SampleStatistics s = sample_statistics({1e9 - 1, 1e9, 1e9 + 1});
  EXPECT_EQ(*s.mean, 1e9);
  EXPECT_EQ(*s.sd, 1.0);
}

}  // namespace
}  // namespace ascent::report
