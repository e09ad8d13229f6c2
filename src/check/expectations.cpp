#include "check/expectations.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "base/circle.h"
#include "loader/si_units.h"

namespace ascent {
namespace {

// An angle on a circle (a longitude, a heading, an orbit angle) misses by the shorter way round:
// 359.9 deg against 0.1 deg is 0.2 deg off, not 359.8.
enum class Scale { line, circle };

ValueCheck compare(std::string what, std::string unit, std::optional<double> got, const ExpectedValue& expected,
                   Scale scale = Scale::line) {
  ValueCheck check;
  check.what = std::move(what);
  check.unit = std::move(unit);
  check.expected = expected;
  // |d| <= tolerance or |d| <= rel_tolerance |value| is |d| <= the larger of the two.
  check.allowed = std::max(expected.tolerance.value_or(0.0), expected.rel_tolerance.value_or(0.0) * std::fabs(expected.value));
  check.present = got.has_value();
  check.got = got.value_or(std::numeric_limits<double>::quiet_NaN());
  check.off = scale == Scale::circle ? circle_difference_rad(check.got - expected.value) : check.got - expected.value;
  const double miss = std::fabs(check.off);
  // Written so that a NaN result (absent or non-finite) fails.
  check.passed = miss <= check.allowed;
  if (check.passed) {
    check.miss_ratio = check.allowed > 0.0 ? miss / check.allowed : 0.0;
  } else {
    check.miss_ratio = check.allowed > 0.0 && std::isfinite(miss) ? miss / check.allowed
                                                                   : std::numeric_limits<double>::infinity();
  }
  return check;
}

// A value an expect block may name: its key, its SI unit, where it sits in the expected block and
// in what the solve gives.
template <class Expected, class Got>
struct ExpectedField {
  const char* name;
  const char* unit;
  std::optional<ExpectedValue> Expected::*expected;
  double Got::*got;
  Scale scale = Scale::line;
};

// Each field the expected block names, against `got` (null: not in the summary, a miss).
template <class Expected, class Got, std::size_t N>
void compare_fields(std::vector<ValueCheck>& checks, const std::string& prefix,
                    const ExpectedField<Expected, Got> (&fields)[N], const Expected& expected, const Got* got) {
  for (const auto& field : fields) {
    const std::optional<ExpectedValue>& value = expected.*field.expected;
    if (!value) continue;
    checks.push_back(compare(prefix + field.name, field.unit,
                             got ? std::optional<double>(got->*field.got) : std::nullopt, *value, field.scale));
  }
}

// The values an ExpectedState may name; the 3-D model's are NaN in a planar flight.
using StateField = ExpectedField<ExpectedState, StateRecord>;
constexpr StateField state_fields[] = {
    {"time", "s", &ExpectedState::time, &StateRecord::time_s},
    {"speed", "m/s", &ExpectedState::speed, &StateRecord::speed_m_s},
    {"flight_path_angle", "rad", &ExpectedState::flight_path_angle, &StateRecord::flight_path_angle_rad},
    {"altitude", "m", &ExpectedState::altitude, &StateRecord::altitude_m},
    {"range", "m", &ExpectedState::range, &StateRecord::range_m},
    {"mass", "kg", &ExpectedState::mass, &StateRecord::mass_kg},
    {"latitude", "rad", &ExpectedState::latitude, &StateRecord::latitude_rad},
    {"longitude", "rad", &ExpectedState::longitude, &StateRecord::longitude_rad, Scale::circle},
    {"heading", "rad", &ExpectedState::heading, &StateRecord::heading_rad, Scale::circle},
    {"crossrange", "m", &ExpectedState::crossrange, &StateRecord::crossrange_m},
    {"inertial_speed", "m/s", &ExpectedState::inertial_speed, &StateRecord::inertial_speed_m_s},
};

void compare_state(std::vector<ValueCheck>& checks, const std::string& prefix, const ExpectedState& expected,
                   const StateRecord* got) {
  compare_fields(checks, prefix, state_fields, expected, got);
}

// The injection keys expect.injection may name.
using InjectionField = ExpectedField<ExpectedInjection, Injection>;
constexpr InjectionField injection_fields[] = {
    {"inertial_speed", "m/s", &ExpectedInjection::inertial_speed, &Injection::inertial_speed_m_s},
    {"inertial_flight_path_angle", "rad", &ExpectedInjection::inertial_flight_path_angle,
     &Injection::inertial_flight_path_angle_rad},
    {"inertial_azimuth", "rad", &ExpectedInjection::inertial_azimuth, &Injection::inertial_azimuth_rad, Scale::circle},
    {"inclination", "rad", &ExpectedInjection::inclination, &Injection::inclination_rad},
    {"semi_major_axis", "m", &ExpectedInjection::semi_major_axis, &Injection::semi_major_axis_m},
    {"eccentricity", "", &ExpectedInjection::eccentricity, &Injection::eccentricity},
    {"perigee_altitude", "m", &ExpectedInjection::perigee_altitude, &Injection::perigee_altitude_m},
    {"apogee_altitude", "m", &ExpectedInjection::apogee_altitude, &Injection::apogee_altitude_m},
    {"period", "s", &ExpectedInjection::period, &Injection::period_s},
    {"raan", "rad", &ExpectedInjection::raan, &Injection::raan_rad, Scale::circle},
    {"argument_of_perigee", "rad", &ExpectedInjection::argument_of_perigee, &Injection::argument_of_perigee_rad,
     Scale::circle},
    {"true_anomaly", "rad", &ExpectedInjection::true_anomaly, &Injection::true_anomaly_rad, Scale::circle},
};

// Against the summary's `injection`, the first launch azimuth's.
void compare_injection(std::vector<ValueCheck>& checks, const ExpectedInjection& expected, const Summary& summary) {
  const Injection* got = summary.injections.empty() ? nullptr : &summary.injections.front();
  compare_fields(checks, "injection.", injection_fields, expected, got);
  if (expected.orbit) {
    ValueCheck check;
    check.what = "injection.orbit";
    check.present = got != nullptr;
    check.expected_text = *expected.orbit;
    check.got_text = got ? orbit_kind_name(got->orbit) : "";
    check.passed = got && check.got_text == check.expected_text;
    check.miss_ratio = check.passed ? 0.0 : std::numeric_limits<double>::infinity();
    checks.push_back(check);
  }
}

const StateRecord* stage_end(const Summary& summary, const std::string& id) {
  for (const StageEnd& stage : summary.stages) {
    if (stage.id == id) return &stage.end;
  }
  return nullptr;
}

ExpectationResult check_failure_expected(const ExpectSettings& expect, const Summary& summary) {
  ExpectationResult result;
  const std::string wanted =
      expect.reason_substring.empty() ? "" : fmt::format(" with a reason containing '{}'", expect.reason_substring);
  if (summary.ok()) {
    result.failure = fmt::format("expected the solve to fail{}, but it succeeded", wanted);
  } else if (summary.reason.find(expect.reason_substring) == std::string::npos) {
    result.failure = fmt::format("the solve failed ({}) as expected, but its reason '{}' does not contain '{}'",
                                 termination_name(summary.termination), summary.reason, expect.reason_substring);
  }
  result.passed = result.failure.empty();
  result.failed_as_expected = result.passed;
  result.reason = summary.reason;
  return result;
}

// A tolerance or a miss to `digits` significant digits, in plain notation where it reads better:
// the integer part is never cut ("-1000", not "-1e+03"; "8424", not "8.42e+03"), trailing zeros
// are dropped; below 1e-3, the exponent form.
std::string significant(double x, int digits) {
  if (x == 0.0 || !std::isfinite(x) || std::fabs(x) < 1e-3) return fmt::format("{:.{}g}", x, digits);
  const int integer_digits = static_cast<int>(std::floor(std::log10(std::fabs(x)))) + 1;
  std::string text = fmt::format("{:.{}f}", x, std::max(0, digits - integer_digits));
  if (text.find('.') != std::string::npos) {
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
  }
  return text;
}

}  // namespace

ExpectationResult check_expectations(const ExpectSettings& expect, const Summary& summary,
                                     const MissionSettings& mission) {
  if (expect.expect_failure) return check_failure_expected(expect, summary);

  ExpectationResult result;
  if (!summary.ok()) {
    result.passed = false;
    result.failure = fmt::format("the solve failed ({}): {}", termination_name(summary.termination), summary.reason);
    return result;
  }
  for (std::size_t i = 0; i < expect.targets.size(); ++i) {
    // One value: targets.N; a list (Newton's method): targets.N.1, targets.N.2, ...
    const std::vector<ExpectedValue>& values = expect.targets[i].values;
    for (std::size_t j = 0; j < values.size(); ++j) {
      const bool known = i < mission.targets.size() && j < mission.targets[i].vary.size();
      const std::string unit = known ? si_unit(mission.targets[i].vary[j].parameter.field) : "";
      const bool present = i < summary.targets.size() && j < summary.targets[i].values.size();
      std::optional<double> got;
      if (present) got = summary.targets[i].values[j];
      const bool list = known && mission.targets[i].method == TargetMethod::newton;
      result.checks.push_back(
          compare(list ? fmt::format("targets.{}.{}", i + 1, j + 1) : fmt::format("targets.{}", i + 1), unit, got, values[j]));
    }
  }
  if (expect.injection) compare_injection(result.checks, *expect.injection, summary);
  if (expect.capability) {
    std::optional<double> got;
    if (summary.capability) got = summary.capability->payload_kg;
    result.checks.push_back(compare("capability", "kg", got, *expect.capability));
  }
  if (expect.final) compare_state(result.checks, "final.", *expect.final, summary.final ? &*summary.final : nullptr);
  for (const ExpectedStageState& stage : expect.stages) {
    const std::string id = stage.stage_index < mission.stages.size() ? mission.stages[stage.stage_index].id
                                                                      : fmt::format("#{}", stage.stage_index + 1);
    compare_state(result.checks, "stages." + id + ".", stage.state, stage_end(summary, id));
  }
  for (const ValueCheck& check : result.checks) {
    if (check.passed) continue;
    result.passed = false;
    // The worst miss is the one furthest outside its own tolerance; the first of equals wins.
    if (!result.worst || check.miss_ratio > result.worst->miss_ratio) result.worst = check;
  }
  return result;
}

std::string describe(const ExpectationResult& result) {
  if (!result.failure.empty()) return result.failure;
  if (result.failed_as_expected) return fmt::format("failed as expected: {}", result.reason);
  if (result.passed) {
    if (result.checks.empty()) return "no values to compare";
    return fmt::format("{} value{} within tolerance", result.checks.size(), result.checks.size() == 1 ? "" : "s");
  }
  return describe_check(*result.worst);
}

std::string describe_check(const ValueCheck& check) {
  if (!check.expected_text.empty()) {
    return fmt::format("{}: got {}, expected {}", check.what, check.present ? check.got_text : "nothing (not in the summary)",
                       check.expected_text);
  }
  // Lengths and speeds in km and km/s, as the summary, the report and the missions write them
  // (185.2 km, not 185200 m); the comparison itself was made in SI.
  const auto shown = [&](double si) { return in_report_units(check.unit.c_str(), si).value; };
  const char* report_unit = in_report_units(check.unit.c_str(), 0.0).unit;
  const std::string unit = *report_unit ? std::string(" ") + report_unit : "";
  // Shortest round-trip for got and expected: a miss in the last digits must stay visible.
  // A NaN is a value the flight leaves undefined (a planar flight's heading, a circular orbit's
  // argument of perigee), never a number to compare.
  const std::string got = !check.present            ? "nothing (not in the summary)"
                          : std::isnan(check.got) ? "undefined (NaN)"
                                                  : fmt::format("{}{}", shown(check.got), unit);
  std::string text = fmt::format("{}: got {}, expected {}{} ± {}{}", check.what, got, shown(check.expected.value), unit,
                                 significant(shown(check.allowed), 3), unit);
  if (check.present && std::isfinite(check.got)) {
    text += fmt::format(" (off by {}{})", significant(shown(check.off), 3), unit);
  }
  return text;
}

std::vector<std::string> describe_misses(const ExpectationResult& result) {
  if (!result.failure.empty()) return {result.failure};
  std::vector<std::string> misses;
  if (result.passed) return misses;
  for (const ValueCheck& check : result.checks) {
    if (!check.passed) misses.push_back(describe_check(check));
  }
  return misses;
}

}  // namespace ascent
