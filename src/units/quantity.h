// Physical quantities as a mission file writes them: a bare number in SI, or the text
// "<number> <unit>" (the space optional) with one of the contract's units. Exact factors, C
// locale, case-sensitive unit names. Nothing here knows YAML; the loader decides which kind a
// field takes and turns the problems reported here into messages.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ascent::units {

// What a value measures. `dimensionless` takes bare numbers only (thrust_ratio, rel_tolerance).
enum class Kind {
  dimensionless,
  mass,
  length,
  time,
  force,
  angle,
  angular_rate,
  mass_flow,
  speed,
  pressure,
  density,
  gravitational_parameter,
  acceleration,  // the optimiser's max_acceleration: m/s^2, and g (standard gravity)
};

// value in SI = number x 10^decimal_exponent x factor. The power of ten is applied to the decimal
// digits before they are rounded to a double, so "89.52 km" is exactly the double nearest 89520;
// `factor` (1 for SI prefixes) is then one multiplication in double.
struct Unit {
  std::string_view name;
  int decimal_exponent = 0;
  double factor = 1.0;
};

struct KindInfo {
  Kind kind;
  std::string_view noun;     // "an angular rate"
  std::vector<Unit> units;   // the SI unit first; empty for dimensionless
};

// Every kind, in the order of the enum.
const std::vector<KindInfo>& all_kinds();
const KindInfo& info(Kind kind);

// The unit called `name`, or nullptr. Names are unique across kinds but one: `g` is a gram and
// standard gravity (9.80665 m/s^2), both as the contract writes them; where the kind expected is
// known, `preferred` picks its unit of that name, else the first kind's (the gram) is found.
const Unit* find_unit(std::string_view name, std::optional<Kind> preferred = std::nullopt);
// The kind `name` belongs to, if it is a unit at all (`preferred` as for find_unit).
std::optional<Kind> kind_of_unit(std::string_view name, std::optional<Kind> preferred = std::nullopt);

// "rad/s, deg/s": the unit names of a kind, for messages.
std::string unit_list(Kind kind);

// What a field of this kind accepts, for messages:
// an angular rate: a number in rad/s or "<number> <unit>" with unit rad/s, deg/s
std::string expected_text(Kind kind);

// How many leading characters of `text` form a decimal number in the YAML 1.2 core float syntax
// without .inf/.nan: [-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?  (0: no number there).
std::size_t decimal_length(std::string_view text);

// `text` (all of it a decimal number as above) times 10^decimal_exponent, rounded once to double,
// independent of the locale. Empty when the result is beyond the range of a double (1e999, 1e-400).
std::optional<double> parse_decimal(std::string_view text, int decimal_exponent = 0);

// The result of reading "<number> <unit>".
struct QuantityText {
  enum class Problem {
    none,          // `si`, `kind` and `unit` are set
    no_number,     // it does not start with a number ("fast")
    no_unit,       // a number and nothing else ("120", which only a quoted scalar can give)
    unknown_unit,  // a number then something that is no unit ("5 sec"); `unit_text` holds it
    out_of_range,  // number and unit are fine but the value overflows a double; `kind` is set
  };
  Problem problem = Problem::no_number;
  double si = 0.0;
  Kind kind = Kind::dimensionless;
  const Unit* unit = nullptr;
  std::string_view unit_text;
};

// `preferred`: the kind the value is expected to have, which decides what a shared unit name means.
QuantityText read_quantity(std::string_view text, std::optional<Kind> preferred = std::nullopt);

// The regular expression (ECMA 262, anchored) a JSON Schema uses for "<number> <unit>" strings of
// these kinds; the same grammar read_quantity accepts.
std::string quantity_pattern(const std::vector<Kind>& kinds);

}  // namespace ascent::units
