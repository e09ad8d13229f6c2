// Binding a target and its expected values. A target takes one of two forms:
//   the report's secant method:  vary: PATH,           guesses: [x1, x2], tolerance: T, one goal
//   Newton's method:             vary: [PATH, ...],    start: [x, ...],   tolerance: [T, ...] (or
//                                one T of every path's kind), as many goals as paths
// and the checks only these forms need (a goal per path, lists as long as `vary`, each value of
// its own path's kind), each failing as a semantic error at the value to change.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "loader/block_reader.h"
#include "settings/mission_settings.h"

namespace ascent::loader {

// The index of stage `id`, which `reference` names (shown as `written`); fails when none has it.
using StageNamed = std::function<std::size_t(const Checked& reference, const std::string& written,
                                             const std::string& id, const std::string& what)>;

TargetSettings bind_target(const BlockReader& target, const MissionSettings& m, const StageNamed& stage_named);

// expect.targets[index], which belongs to `target`: one value (secant) or a list of one per path.
ExpectedTarget bind_expected_target(const BlockReader& expected, const TargetSettings& target);

}  // namespace ascent::loader
