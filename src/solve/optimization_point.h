// A point of an optimisation: the mission with the decision variables written in. The optimiser
// flies every point it tries through this, and the resolved mission is written through it too,
// so the optimum re-flown from mission-resolved.yaml is the very flight the optimiser measured.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "loader/number_paths.h"
#include "settings/mission_settings.h"
#include "solve/set_values.h"
#include "solve/summary.h"

namespace ascent {

class OptimizationPoint {
 public:
  // `mission` has an optimize block whose paths the loader resolved; throws std::logic_error if a
  // path no longer resolves.
  explicit OptimizationPoint(const MissionSettings& mission);

  // Writes `values` (one per `vary` item, SI) into `mission` (a copy of the one given above):
  // a stage's or the vehicle's value through set_values() (the vehicle form derived again, each
  // value range-checked as a target's trial is), anything else (a launch azimuth) directly.
  // Empty, or why these values cannot fly.
  std::string write(MissionSettings& mission, const std::vector<double>& values) const;

  // The mission at `values`, or nullopt with `problem` set.
  std::optional<MissionSettings> mission_at(const MissionSettings& mission, const std::vector<double>& values,
                                            std::string& problem) const;

 private:
  struct Variable {
    loader::NumberPath path;
    std::optional<MissionValue> value;  // a stage's or the vehicle's: written by set_values()
  };
  std::vector<Variable> variables_;
  bool moves_plan_ = false;
};

// `mission` (with its optimize block) at the point `result` reports, written through
// OptimizationPoint: the flight the summary shows; nullopt when its values cannot fly (a start out
// of range). Throws std::logic_error when the result is not this mission's.
std::optional<MissionSettings> mission_at_result(const MissionSettings& mission, const OptimizationResult& result);

}  // namespace ascent
