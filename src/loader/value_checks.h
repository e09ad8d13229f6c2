// The checks every block's values share, for the semantic phase (semantic_checks.cpp, and the
// vehicle form's checks in vehicle_binding.cpp): bounds on a value, failing at it with a message
// that shows it as written (or says which default or derivation it took) and the bound it broke.
#pragma once

#include <string>
#include <string_view>

#include "loader/block_reader.h"
#include "units/quantity.h"

namespace ascent::loader {

// A computed value for a message, in SI: six significant digits, and no exponent for the large
// numbers masses and forces are (1160414 N reads better than 1.16041e+06 N).
std::string amount(double value, units::Kind kind);

// How a message shows the value at `key`: as written, or the default it took.
std::string shown(const BlockReader& r, std::string_view key, double value, units::Kind kind);

[[noreturn]] void fail_key(const BlockReader& r, std::string_view key, std::string found, std::string expected);

void require_positive(const BlockReader& r, std::string_view key, double value, units::Kind kind);
void require_not_negative(const BlockReader& r, std::string_view key, double value, units::Kind kind);

// Every number of `block` (the settings struct `spec` binds) within its table bound, in the
// table's order: the loader's side of the one range check (loader/range_check.h).
void require_bounds(const BlockReader& r, const BlockSpec& spec, const void* block);

}  // namespace ascent::loader
