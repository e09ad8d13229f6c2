// One `--vary PATH=SPEC` of `ascent sweep`, parsed against the mission it varies:
//   a list      a,b,c                   each value "<number>" (SI) or "<number> <unit>" of the path's kind
//   a range     start:stop:step         points start + i step computed in decimal, rounded once to
//                                       double; n = floor((stop - start)/step + 1e-9) + 1
//   with --samples, a distribution:
//               normal(mean,sd)  uniform(lo,hi)  disperse(P%)  (normal around the mission's own
//                                                              value with 3 sigma = P percent)
// Lists and ranges are the axes of the grid; a distribution is drawn per case (sweep/draws.h).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "settings/mission_settings.h"
#include "sweep/decimal.h"
#include "sweep/settings_path.h"

namespace ascent::sweep {

// The contract's limit on a sweep's size, cases in all.
constexpr std::uint64_t kMaxCases = 1000000000;

enum class SpecForm { list, range, distribution };
enum class Law { normal, uniform };

class VarySpec {
 public:
  SettingsPath path;
  std::string spec;  // as typed, for messages
  SpecForm form = SpecForm::list;

  // Lists and ranges: the number of points, and point i (0-based), SI.
  std::uint64_t point_count() const;
  double point(std::uint64_t i) const;

  // Distributions: normal(first = mean, second = sd), uniform(first = lo, second = hi), SI;
  // disperse is stored as the normal it stands for.
  Law law = Law::normal;
  double first = 0.0;
  double second = 0.0;
  // The value of case `case_number` in column `column` (from 1) drawn with `seed`.
  double draw(std::uint64_t seed, std::uint64_t case_number, std::uint64_t column) const;

  // Internal to parsing: the list's values, or the range's exact start and step with the unit
  // factor that multiplies them once they are rounded.
  std::vector<double> list_values;
  Decimal range_start, range_step;
  double range_factor = 1.0;
  std::uint64_t range_count = 0;
};

// Parses "PATH=SPEC"; throws InputError (file "--vary", exit 2) for a path the mission has no
// number at, a target's own vary, a SPEC that is no list, range or distribution, a value of
// the wrong kind, an integer field given a fraction or a value beyond its limits, and a range
// of more than kMaxCases points.
VarySpec parse_vary(const MissionSettings& mission, std::string_view text);

// A list or a range SPEC for a value no mission holds (a command's option, as `ascent apogee
// --speed` takes one): `path` gives only its kind and its name in messages. Throws InputError
// (file "--vary") as parse_vary does; distributions are not lists or ranges.
VarySpec parse_list_or_range(SettingsPath path, std::string_view spec);

}  // namespace ascent::sweep
