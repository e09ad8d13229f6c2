#include "loader/yaml_scalar.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <utility>

#include "base/json_writer.h"
#include "units/quantity.h"

namespace ascent::loader {

namespace {

bool one_of(std::string_view text, std::initializer_list<std::string_view> words) {
  for (auto word : words) {
    if (text == word) return true;
  }
  return false;
}

bool all_digits(std::string_view text, int base) {
  if (text.empty()) return false;
  for (char c : text) {
    const bool ok = base == 8    ? (c >= '0' && c <= '7')
                    : base == 10 ? (c >= '0' && c <= '9')
                                 : ((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'));
    if (!ok) return false;
  }
  return true;
}

// 0o17, 0x1F: unsigned in the core schema.
void resolve_based_integer(Scalar& s, std::string_view digits, int base) {
  s.type = Scalar::Type::integer;
  std::uint64_t value = 0;
  const auto result = std::from_chars(digits.data(), digits.data() + digits.size(), value, base);
  if (result.ec == std::errc() && value <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
    s.integer = static_cast<std::int64_t>(value);
    s.number = static_cast<double>(value);
    return;
  }
  double approximate = 0.0;  // beyond 64 bits only its size matters
  for (char c : digits) {
    const int d = c <= '9' ? c - '0' : (c | 0x20) - 'a' + 10;
    approximate = approximate * base + d;
  }
  s.number = approximate;
  s.out_of_range = !std::isfinite(approximate);
}

void resolve_decimal(Scalar& s, bool integer_syntax) {
  s.type = integer_syntax ? Scalar::Type::integer : Scalar::Type::floating;
  if (const auto value = units::parse_decimal(s.text)) {
    s.number = *value;
  } else {
    s.out_of_range = true;
  }
  if (integer_syntax) {
    std::string_view digits = s.text;
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    std::int64_t value = 0;
    const auto result = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (result.ec == std::errc() && result.ptr == digits.data() + digits.size()) s.integer = value;
  }
}

bool yaml_1_1_boolean(std::string_view text) {
  return one_of(text, {"y", "Y", "yes", "Yes", "YES", "n", "N", "no", "No", "NO", "on", "On", "ON", "off", "Off", "OFF"});
}

}  // namespace

Scalar resolve_scalar(std::string text, bool plain) {
  Scalar s;
  s.text = std::move(text);
  s.plain = plain;
  if (!plain) return s;
  const std::string_view t = s.text;
  if (one_of(t, {"", "~", "null", "Null", "NULL"})) {
    s.type = Scalar::Type::null_value;
  } else if (one_of(t, {"true", "True", "TRUE", "false", "False", "FALSE"})) {
    s.type = Scalar::Type::boolean;
    s.boolean = t.front() == 't' || t.front() == 'T';
  } else if (t.size() > 2 && t.substr(0, 2) == "0o" && all_digits(t.substr(2), 8)) {
    resolve_based_integer(s, t.substr(2), 8);
  } else if (t.size() > 2 && t.substr(0, 2) == "0x" && all_digits(t.substr(2), 16)) {
    resolve_based_integer(s, t.substr(2), 16);
  } else if (all_digits((t.front() == '-' || t.front() == '+') ? t.substr(1) : t, 10)) {
    resolve_decimal(s, true);
  } else if (units::decimal_length(t) == t.size()) {
    resolve_decimal(s, false);
  } else if (one_of(t, {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"})) {
    s.type = Scalar::Type::floating;
    s.number = std::numeric_limits<double>::infinity();
  } else if (one_of(t, {"-.inf", "-.Inf", "-.INF"})) {
    s.type = Scalar::Type::floating;
    s.number = -std::numeric_limits<double>::infinity();
  } else if (one_of(t, {".nan", ".NaN", ".NAN"})) {
    s.type = Scalar::Type::floating;
    s.number = std::numeric_limits<double>::quiet_NaN();
  }
  return s;
}

namespace {

// The first characters of a long text and whether it was cut: messages stay one short line.
std::pair<std::string_view, bool> shorten(std::string_view text) {
  constexpr std::size_t kShown = 60;  // characters
  std::size_t end = 0;
  std::size_t characters = 0;
  while (end < text.size() && characters < kShown) {
    ++end;
    while (end < text.size() && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) ++end;
    ++characters;
  }
  return {text.substr(0, end), end < text.size()};
}

}  // namespace

std::string quote_for_message(std::string_view text) {
  const auto [shown, cut] = shorten(text);
  return json_quote(shown) + (cut ? "..." : "");
}

std::string describe(const Scalar& s, std::string_view note) {
  const auto with = [&](std::string shown, std::string_view default_note) {
    const std::string_view n = note.empty() ? default_note : note;
    return n.empty() ? shown : shown + " (" + std::string(n) + ")";
  };
  switch (s.type) {
    case Scalar::Type::null_value:
      return with("no value", "");
    case Scalar::Type::boolean:
      return with(s.text, "a boolean");
    case Scalar::Type::integer:
    case Scalar::Type::floating: {
      const auto [shown, cut] = shorten(s.text);
      const std::string_view default_note = s.out_of_range               ? "beyond the range of a double"
                                            : !std::isfinite(s.number) ? "not a finite number"
                                                                       : "";
      return with(std::string(shown) + (cut ? "..." : ""), default_note);
    }
    case Scalar::Type::string:
      break;
  }
  if (note.empty() && s.plain && yaml_1_1_boolean(s.text)) {
    return quote_for_message(s.text) + " (a string: YAML 1.2 reads " + s.text + " as a string, not a boolean)";
  }
  return with(quote_for_message(s.text), "");
}

}  // namespace ascent::loader
