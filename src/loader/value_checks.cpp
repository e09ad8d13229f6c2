#include "loader/value_checks.h"

#include <cmath>

#include <fmt/format.h>

namespace ascent::loader {

using units::Kind;

std::string amount(double value, Kind kind) {
  const std::string number = std::fabs(value) >= 1e6 && std::fabs(value) < 1e15 ? fmt::format("{:.0f}", value)
                                                                                 : fmt::format("{:.6g}", value);
  const auto& units = units::info(kind).units;
  return units.empty() ? number : number + " " + std::string(units.front().name);
}

std::string shown(const BlockReader& r, std::string_view key, double value, Kind kind) {
  if (const Checked* m = r.member(key)) return m->written;
  return amount(value, kind) + " (the default)";
}

void fail_key(const BlockReader& r, std::string_view key, std::string found, std::string expected) {
  fail_semantic(r.place_of(key), r.path_of(key), std::move(found), std::move(expected));
}

void require_positive(const BlockReader& r, std::string_view key, double value, Kind kind) {
  if (value > 0.0) return;
  fail_key(r, key, shown(r, key, value, kind), std::string(units::info(kind).noun) + " greater than 0");
}

void require_not_negative(const BlockReader& r, std::string_view key, double value, Kind kind) {
  if (value >= 0.0) return;
  fail_key(r, key, shown(r, key, value, kind), std::string(units::info(kind).noun) + " of 0 or more");
}

}  // namespace ascent::loader
