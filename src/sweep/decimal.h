// Exact decimal numbers, for the points of a sweep range: the contract computes start + i * step
// "in decimal and rounded once to double", so 0.1:0.3:0.1 gives the doubles nearest 0.1, 0.2 and
// 0.3 (what `--set` of those texts gives), not 0.1 + 0.1 accumulated in binary.
// A Decimal is sign x magnitude x 10^exponent, the magnitude an unbounded integer.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ascent::sweep {

class Decimal {
 public:
  Decimal() = default;

  // `text` in the YAML 1.2 core float syntax without .inf/.nan (units::decimal_length), times
  // 10^extra_exponent (a unit's power of ten). Empty if it is not such a number, or if its
  // exponent is beyond any double's reach (|exponent| > 100000).
  static std::optional<Decimal> parse(std::string_view text, int extra_exponent = 0);

  Decimal operator+(const Decimal& other) const;
  Decimal operator-(const Decimal& other) const;
  Decimal times(std::uint64_t factor) const;  // exact

  bool is_zero() const { return limbs_.empty(); }
  bool is_negative() const { return negative_ && !is_zero(); }
  bool is_integer() const;  // no fractional part
  // -1, 0, 1 as this compares with `other`.
  int compare(const Decimal& other) const;

  // The double nearest the exact value (round half to even), as from_chars reads it; +-inf or 0
  // beyond the range of a double.
  double to_double() const;
  // The exact value as "[-]DIGITSeEXPONENT", e.g. "-125e-3".
  std::string text() const;

 private:
  // The magnitude in base 10^9, least significant limb first, no high zero limbs.
  std::vector<std::uint32_t> limbs_;
  std::int64_t exponent_ = 0;
  bool negative_ = false;

  Decimal scaled_to(std::int64_t exponent) const;  // same value, exponent lowered to `exponent`
  void trim();
};

// The number of points of the range start:stop:step, n = floor((stop - start)/step + 1e-9) + 1,
// computed exactly; empty when step is not positive or stop lies before start (n < 1), and when
// n would exceed `limit`.
std::optional<std::uint64_t> range_point_count(const Decimal& start, const Decimal& stop, const Decimal& step,
                                               std::uint64_t limit);

}  // namespace ascent::sweep
