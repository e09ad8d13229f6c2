#include "sweep/decimal.h"

#include <algorithm>
#include <charconv>
#include <limits>

#include "units/quantity.h"

namespace ascent::sweep {
namespace {

constexpr std::uint32_t kBase = 1000000000;  // one limb holds nine decimal digits
using Limbs = std::vector<std::uint32_t>;
__extension__ using Wide = unsigned __int128;  // a limb times a 64-bit factor, plus a carry

int compare_magnitudes(const Limbs& a, const Limbs& b) {
  if (a.size() != b.size()) return a.size() < b.size() ? -1 : 1;
  for (std::size_t i = a.size(); i-- > 0;) {
    if (a[i] != b[i]) return a[i] < b[i] ? -1 : 1;
  }
  return 0;
}

Limbs add_magnitudes(const Limbs& a, const Limbs& b) {
  Limbs sum(std::max(a.size(), b.size()) + 1, 0);
  std::uint64_t carry = 0;
  for (std::size_t i = 0; i < sum.size(); ++i) {
    carry += (i < a.size() ? a[i] : 0) + static_cast<std::uint64_t>(i < b.size() ? b[i] : 0);
    sum[i] = static_cast<std::uint32_t>(carry % kBase);
    carry /= kBase;
  }
  return sum;
}

// a - b for |a| >= |b|.
Limbs subtract_magnitudes(const Limbs& a, const Limbs& b) {
  Limbs difference(a.size(), 0);
  std::int64_t borrow = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    std::int64_t d = static_cast<std::int64_t>(a[i]) - borrow - (i < b.size() ? b[i] : 0);
    borrow = d < 0 ? 1 : 0;
    difference[i] = static_cast<std::uint32_t>(d + borrow * kBase);
  }
  return difference;
}

Limbs multiply_magnitude(const Limbs& a, std::uint64_t factor) {
  Limbs product;
  product.reserve(a.size() + 3);
  Wide carry = 0;
  for (std::uint32_t limb : a) {
    carry += static_cast<Wide>(limb) * factor;
    product.push_back(static_cast<std::uint32_t>(carry % kBase));
    carry /= kBase;
  }
  while (carry > 0) {
    product.push_back(static_cast<std::uint32_t>(carry % kBase));
    carry /= kBase;
  }
  return product;
}

// Divides in place; returns the remainder.
std::uint32_t divide_magnitude(Limbs& a, std::uint32_t divisor) {
  std::uint64_t remainder = 0;
  for (std::size_t i = a.size(); i-- > 0;) {
    const std::uint64_t current = remainder * kBase + a[i];
    a[i] = static_cast<std::uint32_t>(current / divisor);
    remainder = current % divisor;
  }
  return static_cast<std::uint32_t>(remainder);
}

// Any double lies within 10^-324 .. 10^309, written with at most 767 significant digits; an
// exponent far outside that can only come from a typo and would make the numbers huge.
constexpr std::int64_t kMaxExponent = 2000;

}  // namespace

std::optional<Decimal> Decimal::parse(std::string_view text, int extra_exponent) {
  if (text.empty() || units::decimal_length(text) != text.size()) return std::nullopt;
  // Beyond the range of a double (1e999, 1e-400) as the loader judges it.
  if (!units::parse_decimal(text, extra_exponent)) return std::nullopt;
  Decimal d;
  std::size_t i = 0;
  if (text[i] == '+' || text[i] == '-') d.negative_ = text[i++] == '-';
  std::string digits;
  std::int64_t exponent = extra_exponent;
  for (; i < text.size() && text[i] != 'e' && text[i] != 'E'; ++i) {
    if (text[i] == '.') continue;
    digits += text[i];
  }
  const std::size_t point = text.find('.');
  if (point != std::string_view::npos) {
    const std::size_t end = std::min(text.find_first_of("eE"), text.size());
    exponent -= static_cast<std::int64_t>(end - point - 1);
  }
  if (i < text.size()) {
    std::int64_t written = 0;
    std::size_t j = i + 1;
    const bool negative = text[j] == '-';
    if (text[j] == '-' || text[j] == '+') ++j;
    for (; j < text.size(); ++j) written = std::min<std::int64_t>(written * 10 + (text[j] - '0'), 10 * kMaxExponent);
    exponent += negative ? -written : written;
  }
  if (exponent > kMaxExponent || exponent < -kMaxExponent) return std::nullopt;
  // Nine digits per limb, from the least significant end.
  for (std::size_t end = digits.size(); end > 0;) {
    const std::size_t begin = end >= 9 ? end - 9 : 0;
    d.limbs_.push_back(static_cast<std::uint32_t>(std::stoul(digits.substr(begin, end - begin))));
    end = begin;
  }
  d.exponent_ = exponent;
  d.trim();
  return d;
}

void Decimal::trim() {
  while (!limbs_.empty() && limbs_.back() == 0) limbs_.pop_back();
  if (limbs_.empty()) {
    exponent_ = 0;
    negative_ = false;
    return;
  }
  // Trailing decimal zeros go into the exponent, so equal values have one representation.
  for (;;) {
    Limbs quotient = limbs_;
    if (divide_magnitude(quotient, 10) != 0) break;
    while (!quotient.empty() && quotient.back() == 0) quotient.pop_back();
    limbs_ = std::move(quotient);
    ++exponent_;
  }
}

Decimal Decimal::scaled_to(std::int64_t exponent) const {
  Decimal d = *this;
  if (is_zero()) return d;
  for (std::int64_t shift = exponent_ - exponent; shift > 0;) {
    const std::int64_t step = std::min<std::int64_t>(shift, 9);
    std::uint64_t factor = 1;
    for (std::int64_t k = 0; k < step; ++k) factor *= 10;
    d.limbs_ = multiply_magnitude(d.limbs_, factor);
    shift -= step;
  }
  d.exponent_ = exponent;
  return d;
}

Decimal Decimal::operator+(const Decimal& other) const {
  if (is_zero()) return other;
  if (other.is_zero()) return *this;
  const std::int64_t exponent = std::min(exponent_, other.exponent_);
  const Decimal a = scaled_to(exponent);
  const Decimal b = other.scaled_to(exponent);
  Decimal sum;
  sum.exponent_ = exponent;
  if (a.negative_ == b.negative_) {
    sum.limbs_ = add_magnitudes(a.limbs_, b.limbs_);
    sum.negative_ = a.negative_;
  } else if (compare_magnitudes(a.limbs_, b.limbs_) >= 0) {
    sum.limbs_ = subtract_magnitudes(a.limbs_, b.limbs_);
    sum.negative_ = a.negative_;
  } else {
    sum.limbs_ = subtract_magnitudes(b.limbs_, a.limbs_);
    sum.negative_ = b.negative_;
  }
  sum.trim();
  return sum;
}

Decimal Decimal::operator-(const Decimal& other) const {
  Decimal negated = other;
  negated.negative_ = !other.negative_;
  return *this + negated;
}

Decimal Decimal::times(std::uint64_t factor) const {
  Decimal d = *this;
  d.limbs_ = multiply_magnitude(limbs_, factor);
  d.trim();
  return d;
}

bool Decimal::is_integer() const { return exponent_ >= 0; }  // trimmed: no trailing zeros

int Decimal::compare(const Decimal& other) const {
  const Decimal difference = *this - other;
  return difference.is_zero() ? 0 : difference.negative_ ? -1 : 1;
}

std::string Decimal::text() const {
  if (is_zero()) return "0e0";
  std::string digits = std::to_string(limbs_.back());
  for (std::size_t i = limbs_.size() - 1; i-- > 0;) {
    const std::string limb = std::to_string(limbs_[i]);
    digits += std::string(9 - limb.size(), '0') + limb;
  }
  return (negative_ ? "-" : "") + digits + "e" + std::to_string(exponent_);
}

double Decimal::to_double() const {
  const std::string written = text();
  double value = 0.0;
  const auto result = std::from_chars(written.data(), written.data() + written.size(), value);
  if (result.ec == std::errc::result_out_of_range) {
    // Too large (more digits than the exponent takes back) or too small for a double.
    const auto digits = static_cast<std::int64_t>(written.find('e') - (negative_ ? 1 : 0));
    value = digits + exponent_ > 0 ? std::numeric_limits<double>::infinity() : 0.0;
    if (negative_) value = -value;
  }
  return value;
}

std::optional<std::uint64_t> range_point_count(const Decimal& start, const Decimal& stop, const Decimal& step,
                                               std::uint64_t limit) {
  if (step.is_zero() || step.is_negative()) return std::nullopt;
  // floor((stop - start)/step + 1e-9) = floor(x / y) with x = (stop - start) 10^9 + step and
  // y = step 10^9, both exact; the largest k with k y <= x, found by bisection.
  const Decimal x = (stop - start).times(1000000000) + step;
  const Decimal y = step.times(1000000000);
  if (x.is_negative()) return std::nullopt;
  if (y.times(limit).compare(x) <= 0) return std::nullopt;  // k >= limit: more than `limit` points
  std::uint64_t low = 0, high = limit;  // y low <= x < y high
  while (high - low > 1) {
    const std::uint64_t middle = low + (high - low) / 2;
    (y.times(middle).compare(x) <= 0 ? low : high) = middle;
  }
  return low + 1;
}

}  // namespace ascent::sweep
