#include "units/quantity.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "base/standard_gravity.h"

namespace ascent::units {

namespace {

// Defined factors (exact by definition): the international pound (1959), the international foot,
// the nautical mile; the pound-force is the pound times standard gravity 9.80665 m/s^2.
constexpr double kPound = 0.45359237;
constexpr double kFoot = 0.3048;
constexpr double kPoundForce = 4.4482216152605;
constexpr double kDegree = 3.14159265358979323846 / 180.0;

bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::size_t digits_at(std::string_view text, std::size_t i) {
  std::size_t n = 0;
  while (i + n < text.size() && is_digit(text[i + n])) ++n;
  return n;
}

}  // namespace

const std::vector<KindInfo>& all_kinds() {
  static const std::vector<KindInfo> kinds = {
      {Kind::dimensionless, "a number", {}},
      {Kind::mass, "a mass", {{"kg"}, {"g", -3}, {"t", 3}, {"lb", 0, kPound}}},
      {Kind::length, "a length", {{"m"}, {"km", 3}, {"ft", 0, kFoot}, {"nmi", 0, 1852.0}}},
      {Kind::time, "a time", {{"s"}, {"min", 0, 60.0}}},
      {Kind::force, "a force", {{"N"}, {"kN", 3}, {"lbf", 0, kPoundForce}, {"klbf", 3, kPoundForce}}},
      {Kind::angle, "an angle", {{"rad"}, {"deg", 0, kDegree}}},
      {Kind::angular_rate, "an angular rate", {{"rad/s"}, {"deg/s", 0, kDegree}}},
      {Kind::mass_flow, "a mass flow", {{"kg/s"}, {"lb/s", 0, kPound}}},
      {Kind::speed, "a speed", {{"m/s"}, {"km/s", 3}, {"ft/s", 0, kFoot}}},
      {Kind::pressure, "a pressure", {{"Pa"}, {"kPa", 3}}},
      {Kind::density, "a density", {{"kg/m^3"}}},
      {Kind::gravitational_parameter, "a gravitational parameter", {{"m^3/s^2"}, {"km^3/s^2", 9}}},
      {Kind::acceleration, "an acceleration", {{"m/s^2"}, {"g", 0, kStandardGravity_m_s2}}},
  };
  return kinds;
}

const KindInfo& info(Kind kind) {
  const auto& kinds = all_kinds();
  const auto index = static_cast<std::size_t>(kind);
  if (index >= kinds.size() || kinds[index].kind != kind) throw std::logic_error("units: kind table out of order");
  return kinds[index];
}

namespace {
// The kind that has a unit called `name`: `preferred` if it has one, else the first such kind.
const KindInfo* kind_with_unit(std::string_view name, std::optional<Kind> preferred) {
  const KindInfo* first = nullptr;
  for (const auto& kind : all_kinds()) {
    for (const auto& unit : kind.units) {
      if (unit.name != name) continue;
      if (preferred && kind.kind == *preferred) return &kind;
      if (first == nullptr) first = &kind;
    }
  }
  return first;
}
}  // namespace

const Unit* find_unit(std::string_view name, std::optional<Kind> preferred) {
  const KindInfo* kind = kind_with_unit(name, preferred);
  if (kind == nullptr) return nullptr;
  for (const auto& unit : kind->units) {
    if (unit.name == name) return &unit;
  }
  return nullptr;
}

std::optional<Kind> kind_of_unit(std::string_view name, std::optional<Kind> preferred) {
  const KindInfo* kind = kind_with_unit(name, preferred);
  if (kind == nullptr) return std::nullopt;
  return kind->kind;
}

std::string unit_list(Kind kind) {
  std::string out;
  for (const auto& unit : info(kind).units) {
    if (!out.empty()) out += ", ";
    out += unit.name;
  }
  return out;
}

std::string expected_text(Kind kind) {
  const auto& k = info(kind);
  if (k.units.empty()) return std::string(k.noun);
  return std::string(k.noun) + ": a number in " + std::string(k.units.front().name) +
         " or \"<number> <unit>\" with unit " + unit_list(kind);
}

std::size_t decimal_length(std::string_view text) {
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  const std::size_t integer_digits = digits_at(text, i);
  i += integer_digits;
  std::size_t fraction_digits = 0;
  if (i < text.size() && text[i] == '.') {
    fraction_digits = digits_at(text, i + 1);
    // "5." is a number, "." and ".e3" are not.
    if (integer_digits == 0 && fraction_digits == 0) return 0;
    i += 1 + fraction_digits;
  }
  if (integer_digits == 0 && fraction_digits == 0) return 0;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < text.size() && (text[j] == '+' || text[j] == '-')) ++j;
    const std::size_t exponent_digits = digits_at(text, j);
    if (exponent_digits > 0) i = j + exponent_digits;  // "5e" is the number 5 followed by "e"
  }
  return i;
}

std::optional<double> parse_decimal(std::string_view text, int decimal_exponent) {
  if (text.empty() || decimal_length(text) != text.size()) throw std::logic_error("parse_decimal: not a decimal number");
  if (text.front() == '+') text.remove_prefix(1);  // from_chars takes no '+'
  std::string scaled(text);
  if (decimal_exponent != 0) {
    // Fold the unit's power of ten into the exponent, so the digits are rounded only once.
    std::string_view mantissa = text;
    long long exponent = 0;
    const auto e = text.find_first_of("eE");
    if (e != std::string_view::npos) {
      mantissa = text.substr(0, e);
      std::string_view digits = text.substr(e + 1);
      const bool negative = !digits.empty() && digits.front() == '-';
      if (!digits.empty() && (digits.front() == '-' || digits.front() == '+')) digits.remove_prefix(1);
      // Saturate: an exponent of more than nine digits is out of range whatever follows.
      for (char c : digits) exponent = std::min<long long>(exponent * 10 + (c - '0'), 1000000000LL);
      if (negative) exponent = -exponent;
    }
    scaled = std::string(mantissa) + "e" + std::to_string(exponent + decimal_exponent);
  }
  double value = 0.0;
  const auto result = std::from_chars(scaled.data(), scaled.data() + scaled.size(), value);
  if (result.ec == std::errc::result_out_of_range) return std::nullopt;
  if (result.ec != std::errc() || result.ptr != scaled.data() + scaled.size()) {
    throw std::logic_error("parse_decimal: from_chars rejected " + scaled);
  }
  return value;
}

QuantityText read_quantity(std::string_view text, std::optional<Kind> preferred) {
  QuantityText out;
  const std::size_t n = decimal_length(text);
  if (n == 0) return out;
  std::string_view unit_text = text.substr(n);
  if (!unit_text.empty() && unit_text.front() == ' ') unit_text.remove_prefix(1);
  if (unit_text.empty()) {
    out.problem = QuantityText::Problem::no_unit;
    return out;
  }
  out.unit_text = unit_text;
  const Unit* unit = find_unit(unit_text, preferred);
  if (unit == nullptr) {
    out.problem = QuantityText::Problem::unknown_unit;
    return out;
  }
  out.unit = unit;
  out.kind = *kind_of_unit(unit_text, preferred);
  const auto number = parse_decimal(text.substr(0, n), unit->decimal_exponent);
  if (!number || !std::isfinite(*number * unit->factor)) {
    out.problem = QuantityText::Problem::out_of_range;
    return out;
  }
  out.si = *number * unit->factor;
  out.problem = QuantityText::Problem::none;
  return out;
}

std::string quantity_pattern(const std::vector<Kind>& kinds) {
  std::string alternatives;
  std::vector<std::string_view> named;  // `g` once, though two kinds have it
  for (Kind kind : kinds) {
    for (const auto& unit : info(kind).units) {
      if (std::find(named.begin(), named.end(), unit.name) != named.end()) continue;
      named.push_back(unit.name);
      if (!alternatives.empty()) alternatives += '|';
      for (char c : unit.name) {
        if (c == '^') alternatives += '\\';  // the only regex metacharacter in a unit name
        alternatives += c;
      }
    }
  }
  return "^[-+]?(\\.[0-9]+|[0-9]+(\\.[0-9]*)?)([eE][-+]?[0-9]+)? ?(" + alternatives + ")$";
}

}  // namespace ascent::units
