#include "loader/value_checks.h"

#include <cmath>

#include <fmt/format.h>

#include "loader/range_check.h"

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

namespace ascent::loader {

void require_bounds(const BlockReader& r, const BlockSpec& spec, const void* block) {
  for (const FieldSpec& field : spec.fields) {
    if (field.number.get == nullptr || field.bound == Bound::any || !field.number.present(block)) continue;
    const double value = field.number.get(block);
    switch (field.bound) {
      case Bound::positive: require_positive(r, field.key, value, field.unit); break;
      case Bound::non_negative: require_not_negative(r, field.key, value, field.unit); break;
      case Bound::finite:
        // The walker lets only finite numbers through; a derived value may still be one.
        if (!std::isfinite(value)) fail_key(r, field.key, shown(r, field.key, value, field.unit), "a finite number");
        break;
      case Bound::within:
        if (!bound_broken(field, value).empty()) fail_key(r, field.key, shown(r, field.key, value, field.unit), std::string(field.bound_words));
        break;
      case Bound::any: break;
    }
  }
}

}  // namespace ascent::loader
