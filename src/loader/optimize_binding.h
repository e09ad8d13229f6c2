// Binding the optimize block: the objective, the decision variables (any number of the mission
// by its path, number_paths.h) and the constraints, each checked where only binding can: a path
// the mission has and an optimiser may vary, values of its number's kind and within its range,
// bounds in order, a constraint's stage and tolerance. The checks that need the flight model
// (a goal it can measure) are semantic_checks.cpp's, shared with the targets.
#pragma once

#include <optional>

#include "loader/block_reader.h"
#include "loader/target_binding.h"
#include "settings/mission_settings.h"

namespace ascent::loader {

// The optimize block, if any; `m` has its stages, vehicle and launch site bound.
std::optional<OptimizeSettings> bind_optimize(const BlockReader& root, const MissionSettings& m,
                                              const StageNamed& stage_named);

}  // namespace ascent::loader
