// `ascent check`'s judgement, pure: a Summary against the mission's ExpectSettings. No I/O, no
// solving; the CLI runs the solve and prints the verdict.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "settings/mission_settings.h"
#include "solve/summary.h"

namespace ascent {

// One expected number compared with what the solve produced, SI.
struct ValueCheck {
  std::string what;  // the expect path: "targets.1", "final.speed", "stages.burn1.altitude"
  std::string unit;  // SI unit of got and expected; empty when dimensionless
  bool present = false;      // the summary holds the value (a stage not flown does not)
  double got = 0.0;
  ExpectedValue expected;
  double off = 0.0;          // got - value; for an angle on a circle the shorter way round
  double allowed = 0.0;      // the larger of tolerance and rel_tolerance * |value|
  bool passed = false;       // |got - value| <= allowed
  double miss_ratio = 0.0;   // |got - value| / allowed; +inf when allowed is 0 or got is absent
  // A value that is a word (injection.orbit): compared for equality, `got` and `expected` unused.
  std::string got_text;
  std::string expected_text;  // non-empty for such a value
};

struct ExpectationResult {
  bool passed = true;
  std::vector<ValueCheck> checks;   // every value compared, in the order of the expect block
  std::optional<ValueCheck> worst;  // the value that missed by most tolerances, if any missed
  // A verdict not about one value: a failure nobody expected, an expected failure that did not
  // come, or one whose reason does not match. Empty otherwise.
  std::string failure;
  // `status: failed` was expected and happened; then `reason` is the summary's.
  bool failed_as_expected = false;
  std::string reason;
};

ExpectationResult check_expectations(const ExpectSettings& expect, const Summary& summary,
                                     const MissionSettings& mission);

// What follows PASS or FAIL on the check line, e.g.
//   final.speed: got 8.4231 km/s, expected 8.424 km/s ± 0.0008424 km/s (off by -0.0009 km/s)
std::string describe(const ExpectationResult& result);

// One compared value as the check line writes its worst miss, e.g.
//   final.speed: got 8.4231 km/s, expected 8.424 km/s ± 0.0008424 km/s (off by -0.0009 km/s)
std::string describe_check(const ValueCheck& check);

// Every value that missed, each as describe_check() writes it, in the order of the expect block;
// a verdict not about one value (result.failure) alone. Empty when the result passed.
std::vector<std::string> describe_misses(const ExpectationResult& result);

}  // namespace ascent
