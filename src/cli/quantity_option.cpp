#include "cli/quantity_option.h"

#include <fmt/format.h>

#include "base/input_error.h"

namespace ascent {

double quantity_option(const std::string& text, units::Kind kind, const std::string& name) {
  // A bare number is read as "<number> <SI unit>", so both follow the same grammar.
  units::QuantityText q = units::read_quantity(text);
  const auto& si = units::info(kind).units;
  if (q.problem == units::QuantityText::Problem::no_unit && !si.empty()) {
    q = units::read_quantity(text + " " + std::string(si.front().name));
  }
  if (q.problem == units::QuantityText::Problem::none && q.kind == kind) return q.si;
  std::string found = fmt::format("\"{}\"", text);
  if (q.problem == units::QuantityText::Problem::none) found += fmt::format(" ({})", units::info(q.kind).noun);
  const std::string bare = si.empty() ? "" : fmt::format(" (a bare number is in {})", si.front().name);
  throw InputError(InputError::Kind::shape, name, 0, 0, "", found, units::expected_text(kind) + bare);
}

}  // namespace ascent
