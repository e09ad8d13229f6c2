// Every number path a mission can have, as a pattern (`STAGE_ID.tilt.amplitude`,
// `vehicle.VEHICLE_STAGE_ID.isp`, `targets.N.tolerance`): the field table walked without a
// mission, the same walk number_paths() makes over one. It is what `--vary`, `--set`, a target's
// `vary:` and `optimize.vary` accept, so the README's list of what can vary is generated from it
// (`ascent schema --paths`) and cannot leave a path out.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "units/quantity.h"

namespace ascent::loader {

struct PathPattern {
  std::string pattern;           // "STAGE_ID.tilt.amplitude"
  bool integer = false;          // an integer (intervals, max_iterations), else a quantity
  units::Kind kind = units::Kind::dimensionless;  // a quantity's, when fixed by the table
  bool kind_varies = false;      // a quantity whose kind follows another value (a target's tolerance)
  bool three_d = false;          // a key of the 3-D model only
  std::string_view description;  // the field table's
};

// In the table's order, each pattern once.
std::vector<PathPattern> number_path_patterns();

// The patterns as a Markdown table (path, what it measures, description's first sentence).
std::string number_path_patterns_markdown();

}  // namespace ascent::loader
