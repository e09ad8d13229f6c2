#include "solve/optimization_point.h"

#include <stdexcept>

#include "loader/range_check.h"

namespace ascent {

OptimizationPoint::OptimizationPoint(const MissionSettings& mission) {
  for (const OptimizeVariable& v : mission.optimize.value().vary) {
    std::optional<loader::NumberPath> path = loader::find_number_path(mission, v.path);
    if (!path) throw std::logic_error("optimize: a variable's path does not resolve: " + v.path);
    Variable variable{*path, mission_value_of(*path, v.start)};
    moves_plan_ = moves_plan_ || !variable.value;
    variables_.push_back(std::move(variable));
  }
}

std::string OptimizationPoint::write(MissionSettings& mission, const std::vector<double>& values) const {
  std::vector<MissionValue> through_set_values;
  for (std::size_t j = 0; j < variables_.size(); ++j) {
    if (variables_[j].value) {
      MissionValue v = *variables_[j].value;
      v.value = values[j];
      through_set_values.push_back(v);
    } else {
      variables_[j].path.write(mission, values[j]);
    }
  }
  if (moves_plan_) {
    if (std::string problem = loader::settings_out_of_range(mission); !problem.empty()) return problem;
  }
  return set_values(mission, through_set_values, RangeChecks::trial);
}

std::optional<MissionSettings> OptimizationPoint::mission_at(const MissionSettings& mission,
                                                             const std::vector<double>& values,
                                                             std::string& problem) const {
  MissionSettings m = mission;
  problem = write(m, values);
  if (!problem.empty()) return std::nullopt;
  return m;
}

std::optional<MissionSettings> mission_at_result(const MissionSettings& mission, const OptimizationResult& result) {
  if (!mission.optimize || result.variables.size() != mission.optimize->vary.size()) {
    throw std::logic_error("optimize: a result that is not this mission's");
  }
  std::vector<double> values;
  for (const OptimizationVariable& v : result.variables) values.push_back(v.value);
  std::string problem;
  return OptimizationPoint(mission).mission_at(mission, values, problem);
}

}  // namespace ascent
