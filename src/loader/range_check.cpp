#include "loader/range_check.h"

#include <cmath>

#include <fmt/format.h>

#include "loader/number_paths.h"
#include "settings/staging_mass.h"

namespace ascent::loader {

namespace {

// "initial mass 0 kg is not positive": the key in words, the value in its SI unit.
std::string value_words(std::string_view prefix, const FieldSpec& field, double value, std::string_view broken) {
  std::string key(field.key);
  for (char& c : key) c = c == '_' ? ' ' : c;
  const auto& units = units::info(field.unit).units;
  const std::string unit = units.empty() ? "" : " " + std::string(units.front().name);
  return fmt::format("{}{} {}{} {}", prefix, key, value, unit, broken);
}

// The first number of a block (and of its sub-blocks: a stage's tilt) outside its bound.
std::string bounds_broken(const BlockSpec& spec, const void* block, const std::string& prefix) {
  for (const FieldSpec& field : spec.fields) {
    if (field.number.get != nullptr && field.bound != Bound::any && field.number.present(block)) {
      const double value = field.number.get(block);
      if (const std::string broken = bound_broken(field, value); !broken.empty()) {
        return value_words(prefix, field, value, broken);
      }
    }
    if (field.type == FieldType::block && field.settings.count != nullptr && field.settings.count(block) == 1) {
      const void* sub = field.settings.item(const_cast<void*>(block), 0);
      if (std::string problem = bounds_broken(*field.block, sub, prefix + std::string(field.key) + " "); !problem.empty()) {
        return problem;
      }
    }
  }
  return {};
}

const BlockSpec& stage_spec() { return *mission_block().field("stages")->block; }

}  // namespace

bool tilt_window_fits(const TiltSettings& tilt, double stage_duration_s) {
  return tilt.start_s + tilt.duration_s <= stage_duration_s * (1.0 + kTiltWindowSlack);
}

std::string bound_broken(const FieldSpec& field, double value) {
  switch (field.bound) {
    case Bound::any: return {};
    case Bound::finite: return std::isfinite(value) ? "" : "is not finite";
    case Bound::non_negative: return std::isfinite(value) && value >= 0.0 ? "" : "is negative";
    case Bound::positive: return std::isfinite(value) && value > 0.0 ? "" : "is not positive";
    case Bound::within: {
      const bool inside = field.exclusive ? value > field.lower && value < field.upper
                                          : value >= field.lower && value <= field.upper;
      return inside ? "" : "is not " + std::string(field.bound_words);
    }
  }
  return {};
}

std::string stage_out_of_range(const StageSettings& stage) {
  if (std::string problem = bounds_broken(stage_spec(), &stage, ""); !problem.empty()) return problem;
  if (stage.vacuum_thrust_n > 0.0 && !(stage.mass_flow_kg_s > 0.0))
    return fmt::format("vacuum thrust {} N without mass flow", stage.vacuum_thrust_n);
  const double end_mass_kg = stage_end_mass_kg(stage);
  if (!(end_mass_kg > 0.0)) return fmt::format("mass at the end of the stage would be {} kg", end_mass_kg);
  if (stage.tilt && !tilt_window_fits(*stage.tilt, stage.duration_s))
    return fmt::format("tilt window ending at {} s no longer fits the stage's {} s", stage.tilt->start_s + stage.tilt->duration_s,
                       stage.duration_s);
  return {};
}

std::string staging_out_of_range(const std::vector<StageSettings>& stages) {
  for (std::size_t i = 1; i < stages.size(); ++i) {
    const double growth_kg = staging_mass_growth_kg(stages, i);
    if (growth_kg > 0.0)
      return fmt::format("{} begins with {:.6g} kg, {:.6g} kg more than {} ends with", stages[i].id, stages[i].initial_mass_kg,
                         growth_kg, stages[i - 1].id);
  }
  return {};
}

std::string settings_out_of_range(const MissionSettings& mission) {
  for (const StageSettings& stage : mission.stages) {
    if (std::string problem = stage_out_of_range(stage); !problem.empty()) return stage.id + ": " + problem;
  }
  if (std::string problem = staging_out_of_range(mission.stages); !problem.empty()) return problem;
  for (const NumberPath& path : number_paths(mission)) {
    if (path.in_stage() || path.field->bound == Bound::any) continue;  // the stages' are checked above
    const double value = path.read(mission);
    if (const std::string broken = bound_broken(*path.field, value); !broken.empty()) {
      const auto& units = units::info(path.field->unit).units;
      return fmt::format("{} {}{} {}", path.text, value, units.empty() ? "" : " " + std::string(units.front().name), broken);
    }
  }
  // A target's numbers are bound by hand (target_binding.cpp): their forms span several keys.
  for (std::size_t k = 0; k < mission.targets.size(); ++k) {
    const TargetSettings& t = mission.targets[k];
    for (const TargetGoal& g : t.goals) {
      if (!std::isfinite(g.value)) return fmt::format("targets.{}: the goal is not finite", k + 1);
      if (!(g.tolerance > 0.0)) return fmt::format("targets.{}.goal_tolerance {} is not positive", k + 1, g.tolerance);
    }
    for (const TargetVariable& v : t.vary) {
      if (!(v.tolerance > 0.0)) return fmt::format("targets.{}.tolerance {} is not positive", k + 1, v.tolerance);
    }
  }
  return {};
}

}  // namespace ascent::loader
