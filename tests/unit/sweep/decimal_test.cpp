// Exact decimal arithmetic for sweep ranges (sweep/decimal.h).
// Reference values: the contract ("Sweeps": points start + i step computed in decimal and
// rounded once to double; n = floor((stop - start)/step + 1e-9) + 1). The double a point must
// equal is the one from_chars gives for its decimal text, which is what the loader gives for
// `--set PATH=TEXT`; counts are worked out by hand from the formula. Tolerances: none, every
// comparison is exact (== on doubles, since "rounded once" is an exact property).
#include <gtest/gtest.h>

#include <charconv>
#include <string>

#include "sweep/decimal.h"

namespace {

using ascent::sweep::Decimal;
using ascent::sweep::range_point_count;

Decimal dec(const std::string& text, int extra_exponent = 0) {
  const auto d = Decimal::parse(text, extra_exponent);
  if (!d) throw std::invalid_argument("not a decimal: " + text);
  return *d;
}

double nearest(const std::string& text) {
  double value = 0.0;
  std::from_chars(text.data(), text.data() + text.size(), value);
  return value;
}

TEST(Decimal, PointsAreRoundedOnceNotAccumulatedInBinary) {
  // 0.1 + 2 * 0.1 in binary is 0.30000000000000004; in decimal it is 0.3.
  const Decimal start = dec("0.1"), step = dec("0.1");
  EXPECT_EQ((start + step.times(2)).to_double(), 0.3);
  EXPECT_NE(0.1 + 2 * 0.1, 0.3);  // the trap the decimal arithmetic avoids
  EXPECT_EQ((start + step.times(1)).to_double(), 0.2);
  // A point far along a fine range: 118 + 3999 * 0.001 = 121.999.
  EXPECT_EQ((dec("118") + dec("0.001").times(3999)).to_double(), nearest("121.999"));
}

TEST(Decimal, ParsesTheLoaderNumberSyntaxWithAUnitsPowerOfTen) {
  EXPECT_EQ(dec("89.52", 3).to_double(), 89520.0);  // "89.52 km"
  EXPECT_EQ(dec("-1.5e-3").to_double(), -0.0015);
  EXPECT_EQ(dec("+.5").to_double(), 0.5);
  EXPECT_EQ(dec("5.").to_double(), 5.0);
  EXPECT_EQ(dec("1e2", -2).to_double(), 1.0);
  EXPECT_EQ(dec("0.000").text(), "0e0");
  EXPECT_EQ(dec("12.500").text(), "125e-1");  // trailing zeros folded into the exponent
  EXPECT_FALSE(Decimal::parse("1e999"));      // beyond a double, as the loader says
  EXPECT_FALSE(Decimal::parse("1e-400"));
  EXPECT_FALSE(Decimal::parse("1.2.3"));
  EXPECT_FALSE(Decimal::parse("abc"));
  EXPECT_FALSE(Decimal::parse(""));
}

TEST(Decimal, AddsAndSubtractsAcrossSignsAndScales) {
  EXPECT_EQ((dec("-0.01") + dec("0.001").times(4)).to_double(), -0.006);
  EXPECT_EQ((dec("1e20") - dec("1e-20")).text(), "9999999999999999999999999999999999999999e-20");
  EXPECT_EQ((dec("3") - dec("3")).text(), "0e0");
  EXPECT_EQ(dec("2").compare(dec("10")), -1);
  EXPECT_EQ(dec("-2").compare(dec("-10")), 1);
  EXPECT_EQ(dec("1.0").compare(dec("1")), 0);
  EXPECT_TRUE(dec("40").is_integer());
  EXPECT_FALSE(dec("40.5").is_integer());
  // More limbs than one: 123456789012345678901234567890 * 1000000007 (its trailing 0 folded).
  EXPECT_EQ(dec("123456789012345678901234567890").times(1000000007).text(),
            "12345678987654320198765432019864197523e1");
}

TEST(Decimal, CountsRangePointsByTheContractsFormula) {
  const std::uint64_t limit = 1000000000;
  EXPECT_EQ(*range_point_count(dec("118"), dec("122"), dec("1"), limit), 5u);
  EXPECT_EQ(*range_point_count(dec("0"), dec("0.3"), dec("0.1"), limit), 4u);  // exact: 3 + 1
  EXPECT_EQ(*range_point_count(dec("5"), dec("5"), dec("1"), limit), 1u);
  EXPECT_EQ(*range_point_count(dec("0"), dec("1"), dec("0.3"), limit), 4u);    // 0, 0.3, 0.6, 0.9
  // The 1e-9 slack: a stop a hair short of the last point still includes it...
  EXPECT_EQ(*range_point_count(dec("0"), dec("0.9999999995"), dec("1"), limit), 2u);
  // ...and one short by more than 1e-9 steps does not.
  EXPECT_EQ(*range_point_count(dec("0"), dec("0.999999998"), dec("1"), limit), 1u);
  EXPECT_FALSE(range_point_count(dec("2"), dec("1"), dec("1"), limit));    // stop before start
  EXPECT_FALSE(range_point_count(dec("0"), dec("1"), dec("0"), limit));    // zero step
  EXPECT_FALSE(range_point_count(dec("0"), dec("1"), dec("-1"), limit));   // negative step
  EXPECT_EQ(*range_point_count(dec("1"), dec("1000000000"), dec("1"), limit), limit);
  EXPECT_FALSE(range_point_count(dec("0"), dec("1000000000"), dec("1"), limit));  // limit + 1 points
}

}  // namespace
