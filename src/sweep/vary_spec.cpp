#include "sweep/vary_spec.h"

#include <cmath>

#include <fmt/format.h>

#include "base/input_error.h"
#include "loader/yaml_scalar.h"
#include "sweep/draws.h"
#include "units/quantity.h"

namespace ascent::sweep {
namespace {

const std::string kExpectedSpec =
    "a list a,b,c, a range start:stop:step, or (with --samples) normal(mean,sd), uniform(lo,hi) or disperse(P%)";

std::string_view trimmed(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  for (std::size_t begin = 0;;) {
    const std::size_t end = text.find(separator, begin);
    parts.push_back(trimmed(text.substr(begin, end == std::string_view::npos ? std::string_view::npos : end - begin)));
    if (end == std::string_view::npos) return parts;
    begin = end + 1;
  }
}

[[noreturn]] void fail(const SettingsPath& path, std::string found, std::string expected) {
  throw InputError(InputError::Kind::shape, "--vary", 0, 0, path.text, std::move(found), std::move(expected));
}

std::string expected_value(const SettingsPath& path) {
  if (path.is_integer) return fmt::format("an integer from {} to {}", path.minimum, path.maximum);
  return units::expected_text(path.kind);
}

// A value as written: the number exactly, and the factor of its unit (its power of ten folded
// into the number), so SI = number rounded, times factor: what the loader computes for "118 s".
struct WrittenValue {
  Decimal number;
  double factor = 1.0;
  double si() const { return number.to_double() * factor; }
};

WrittenValue written_value(const SettingsPath& path, std::string_view text) {
  const std::size_t n = units::decimal_length(text);
  if (n == 0) fail(path, loader::quote_for_message(text) + " (not a number)", expected_value(path));
  const std::string_view unit_text = trimmed(text.substr(n));
  const units::Unit* unit = nullptr;
  if (!unit_text.empty()) {
    unit = units::find_unit(unit_text);
    const auto kind = units::kind_of_unit(unit_text);
    if (unit == nullptr || path.is_integer || *kind != path.kind) {
      const std::string why = unit == nullptr ? "unknown unit" : "a unit of another kind";
      fail(path, fmt::format("{} ({} {})", loader::quote_for_message(text), why, loader::quote_for_message(unit_text)),
           expected_value(path));
    }
  }
  const auto number = Decimal::parse(text.substr(0, n), unit ? unit->decimal_exponent : 0);
  if (!number) fail(path, loader::quote_for_message(text) + " (beyond the range of a double)", expected_value(path));
  WrittenValue value{*number, unit ? unit->factor : 1.0};
  if (!std::isfinite(value.si())) {
    fail(path, loader::quote_for_message(text) + " (beyond the range of a double)", expected_value(path));
  }
  return value;
}

void require_integer(const SettingsPath& path, const Decimal& number, std::string_view text) {
  if (!path.is_integer) return;
  const double value = number.to_double();
  if (!number.is_integer() || value < static_cast<double>(path.minimum) || value > static_cast<double>(path.maximum)) {
    fail(path, loader::quote_for_message(text), expected_value(path));
  }
}

void parse_list(VarySpec& v) {
  for (std::string_view item : split(v.spec, ',')) {
    if (item.empty()) fail(v.path, loader::quote_for_message(v.spec) + " (an empty list item)", kExpectedSpec);
    const WrittenValue value = written_value(v.path, item);
    require_integer(v.path, value.number, item);
    v.list_values.push_back(value.si());
  }
}

void parse_range(VarySpec& v) {
  const std::vector<std::string_view> parts = split(v.spec, ':');
  if (parts.size() != 3) {
    fail(v.path, loader::quote_for_message(v.spec) + fmt::format(" ({} parts)", parts.size()),
         "a range start:stop:step");
  }
  const WrittenValue start = written_value(v.path, parts[0]);
  const WrittenValue stop = written_value(v.path, parts[1]);
  const WrittenValue step = written_value(v.path, parts[2]);
  if (start.factor != stop.factor || start.factor != step.factor) {
    fail(v.path, loader::quote_for_message(v.spec) + " (units of different factors)",
         "start, stop and step in units that differ at most by a power of ten (118 s:2 min:1 s cannot be "
         "computed in decimal; write 118 s:120 s:1 s)");
  }
  if (step.number.is_zero() || step.number.is_negative()) {
    fail(v.path, loader::quote_for_message(v.spec) + " (a step that is not positive)", "a range with a step above 0");
  }
  const auto count = range_point_count(start.number, stop.number, step.number, kMaxCases);
  if (!count) {
    const bool backwards = stop.number.compare(start.number) < 0;
    fail(v.path, loader::quote_for_message(v.spec) + (backwards ? " (stop before start)" : " (too many points)"),
         backwards ? "a range whose stop is not below its start"
                   : fmt::format("a range of at most {} points, the size limit of a sweep", kMaxCases));
  }
  v.range_start = start.number;
  v.range_step = step.number;
  v.range_factor = start.factor;
  v.range_count = *count;
  if (v.path.is_integer) {
    require_integer(v.path, start.number, parts[0]);
    require_integer(v.path, step.number, parts[2]);
    const Decimal last = start.number + step.number.times(*count - 1);
    require_integer(v.path, last, last.text() + " (the range's last point)");
  }
}

void parse_distribution(VarySpec& v, const MissionSettings& mission, std::string_view name, std::string_view arguments) {
  if (v.path.is_integer) {
    fail(v.path, loader::quote_for_message(v.spec) + " (a distribution, which draws fractions)",
         "a list or a range of integers");
  }
  const std::vector<std::string_view> args = split(arguments, ',');
  const std::size_t wanted = name == "disperse" ? 1 : 2;
  if (args.size() != wanted || args.front().empty()) {
    fail(v.path, loader::quote_for_message(v.spec),
         name == "disperse" ? "disperse(P%) with one percentage" : fmt::format("{}(a,b) with two values", name));
  }
  v.form = SpecForm::distribution;
  if (name == "disperse") {
    std::string_view percent = args.front();
    const bool has_sign = !percent.empty() && percent.back() == '%';
    if (has_sign) percent.remove_suffix(1);
    percent = trimmed(percent);
    const std::size_t n = units::decimal_length(percent);
    const auto p = n > 0 && n == percent.size() && has_sign ? units::parse_decimal(percent) : std::nullopt;
    if (!p || !(*p >= 0.0)) {
      fail(v.path, loader::quote_for_message(v.spec), "disperse(P%) with a percentage of 0 or more, such as 5%");
    }
    // 3 sigma = P percent of the mission's own value.
    v.law = Law::normal;
    v.first = read_value(mission, v.path);
    v.second = std::fabs(v.first) * *p / 300.0;
    return;
  }
  v.law = name == "normal" ? Law::normal : Law::uniform;
  v.first = written_value(v.path, args[0]).si();
  v.second = written_value(v.path, args[1]).si();
  if (v.law == Law::normal && !(v.second >= 0.0)) {
    fail(v.path, loader::quote_for_message(v.spec) + " (a negative standard deviation)", "normal(mean,sd) with sd >= 0");
  }
  if (v.law == Law::uniform && !(v.first <= v.second)) {
    fail(v.path, loader::quote_for_message(v.spec) + " (lo above hi)", "uniform(lo,hi) with lo <= hi");
  }
}

}  // namespace

std::uint64_t VarySpec::point_count() const {
  return form == SpecForm::range ? range_count : form == SpecForm::list ? list_values.size() : 1;
}

double VarySpec::point(std::uint64_t i) const {
  if (form == SpecForm::list) return list_values[i];
  return (range_start + range_step.times(i)).to_double() * range_factor;
}

double VarySpec::draw(std::uint64_t seed, std::uint64_t case_number, std::uint64_t column) const {
  if (law == Law::uniform) return first + (second - first) * uniform_draw(seed, case_number, column);
  return first + second * normal_draw(seed, case_number, column);
}

VarySpec parse_list_or_range(SettingsPath path, std::string_view spec) {
  VarySpec v;
  v.path = std::move(path);
  v.spec = std::string(trimmed(spec));
  if (v.spec.empty()) fail(v.path, "nothing", "a list a,b,c or a range start:stop:step");
  v.form = v.spec.find(':') != std::string::npos ? SpecForm::range : SpecForm::list;
  if (v.form == SpecForm::range) {
    parse_range(v);
  } else {
    parse_list(v);
  }
  return v;
}

VarySpec parse_vary(const MissionSettings& mission, std::string_view text) {
  const auto equals = text.find('=');
  if (equals == std::string_view::npos || equals == 0) {
    throw InputError(InputError::Kind::shape, "--vary", 0, 0, "",
                     loader::quote_for_message(text) + (equals == 0 ? " (no path before \"=\")" : " (no \"=\")"),
                     "PATH=SPEC, such as burn1.duration=118s:122s:1s");
  }
  VarySpec v;
  v.path = resolve_settings_path(mission, text.substr(0, equals));
  v.spec = std::string(trimmed(text.substr(equals + 1)));
  if (v.spec.empty()) fail(v.path, "nothing after \"=\"", kExpectedSpec);

  const auto open = v.spec.find('(');
  if (open != std::string::npos) {
    const std::string name(trimmed(std::string_view(v.spec).substr(0, open)));
    if (v.spec.back() != ')' || (name != "normal" && name != "uniform" && name != "disperse")) {
      fail(v.path, loader::quote_for_message(v.spec) + " (no distribution ascent knows)", kExpectedSpec);
    }
    parse_distribution(v, mission, name, std::string_view(v.spec).substr(open + 1, v.spec.size() - open - 2));
  } else if (v.spec.find(':') != std::string::npos) {
    v.form = SpecForm::range;
    parse_range(v);
  } else {
    v.form = SpecForm::list;
    parse_list(v);
  }
  return v;
}

}  // namespace ascent::sweep
