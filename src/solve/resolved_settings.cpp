#include "solve/resolved_settings.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "loader/field_table.h"
#include "loader/si_units.h"
#include "solve/optimization_point.h"
#include "solve/payload_capability.h"
#include "solve/set_values.h"
#include "vehicle/derive_stages.h"

namespace ascent {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kSuffix = "-resolved";

// `name` with the suffix, cut first so that a long name stays within the table's limit: the file
// must load.
std::string resolved_name(const std::string& name) {
  const std::size_t limit = loader::mission_block().field("name")->max_length;
  return name.substr(0, limit > 0 ? limit - kSuffix.size() : name.size()) + std::string(kSuffix);
}

std::string with_unit(double value, const char* unit) {
  return *unit ? fmt::format("{} {}", value, unit) : fmt::format("{}", value);
}

// "burn1.tilt.amplitude = -0.0080680934 rad/s for flight_path_angle = 0 rad at the end of coast2".
std::string target_text(const MissionSettings& mission, const TargetSettings& target, const std::vector<double>& values) {
  std::string varied, goals;
  for (std::size_t j = 0; j < target.vary.size(); ++j) {
    varied += fmt::format("{}{} = {}", j ? ", " : "", target.vary[j].path,
                          with_unit(values[j], si_unit(target.vary[j].parameter.field)));
  }
  for (std::size_t i = 0; i < target.goals.size(); ++i) {
    const TargetGoal& g = target.goals[i];
    goals += fmt::format("{}{} = {}", i ? ", " : "", goal_name(g.kind), with_unit(g.value, si_unit(g.kind)));
  }
  return fmt::format("{} for {} at the end of {}", varied, goals, mission.stages.at(target.at_stage_index).id);
}

std::string capability_text(const CapabilitySettings& settings, const CapabilityResult& found) {
  const char* unit = settings.condition == CapabilityCondition::perigee_altitude ? "m" : "m/s";
  return fmt::format("vehicle.payload = {} kg, the largest found (to {} kg) with a {} of at least {}", found.payload_kg,
                     settings.tolerance_kg, capability_condition_words(settings.condition),
                     with_unit(settings.minimum, unit));
}

// "optimised: maximize final_mass = 7529.59 kg over 2 values"; a goal objective names its stage.
std::string optimize_text(const MissionSettings& mission, const OptimizeSettings& settings,
                          const OptimizationResult& result) {
  const OptimizeObjective& o = settings.objective;
  std::string objective = o.kind == ObjectiveKind::goal
                              ? fmt::format("{} at {}", loader::goal_spec(o.goal).key, mission.stages.at(o.at_stage_index).id)
                              : std::string(loader::name_of(loader::objective_choices(), o.kind));
  const char* unit = o.kind == ObjectiveKind::goal ? si_unit(o.goal) : o.kind == ObjectiveKind::final_time ? "s" : "kg";
  return fmt::format("optimised: {} {} = {} over {} value{}", o.maximize ? "maximize" : "minimize", objective,
                     with_unit(result.objective_value, unit), settings.vary.size(), settings.vary.size() == 1 ? "" : "s");
}

std::string relative_to(const std::string& file, const fs::path& folder) {
  if (file.empty()) return file;
  const fs::path relative = fs::path(file).lexically_relative(fs::absolute(folder).lexically_normal());
  return relative.empty() ? file : relative.generic_string();
}

}  // namespace

MissionSettings resolved_settings(const MissionSettings& mission, const Summary& summary, const fs::path& folder) {
  if (!summary.ok() || summary.targets.size() != mission.targets.size() ||
      mission.capability.has_value() != summary.capability.has_value()) {
    throw std::logic_error("resolved_settings: the summary is not an ok solve of this mission");
  }
  MissionSettings m = mission;
  std::vector<std::string> solved;

  // The capability search flies its final targeting at the payload found, from the stages the
  // mission's plan derives for it (solve/payload_capability.cpp), so the same is done here first.
  if (m.capability) {
    m = with_payload(std::move(m), summary.capability->payload_kg);
    solved.push_back(capability_text(*m.capability, *summary.capability));
    m.capability.reset();
    if (m.expect) m.expect->capability.reset();
  }

  // In target order, as the solve applies them (solve/trial.h): in the vehicle form each target
  // starts from the plan as written with the durations earlier targets converged on (a burn
  // without a duration burns the propellant left), and a duration it converged to derives the
  // later stages again.
  for (std::size_t k = 0; k < m.targets.size(); ++k) {
    const TargetSettings& target = m.targets[k];
    const TargetResult& result = summary.targets[k];
    if (!result.converged || result.values.size() != target.vary.size()) {
      throw std::logic_error("resolved_settings: a target without converged values");
    }
    std::vector<MissionValue> values;
    for (std::size_t j = 0; j < target.vary.size(); ++j) {
      values.push_back(MissionValue::stage(target.vary[j].parameter, result.values[j]));
    }
    if (const std::string problem = set_values(m, values, RangeChecks::none); !problem.empty()) {
      throw std::logic_error("resolved_settings: converged values that do not fly: " + problem);  // they flew
    }
    solved.push_back(target_text(m, target, result.values));
  }
  m.targets.clear();
  if (m.expect) m.expect->targets.clear();
  // The optimum is written as the optimiser flew it (solve/optimization_point.h); the block itself
  // goes, as the targets do, so the file flies the optimum without searching.
  if (m.optimize) {
    if (!summary.optimization) throw std::logic_error("resolved_settings: an optimize mission without its optimum");
    std::optional<MissionSettings> optimum = mission_at_result(m, *summary.optimization);
    if (!optimum) throw std::logic_error("resolved_settings: an optimum that does not fly");  // it flew
    m = std::move(*optimum);
    solved.push_back(optimize_text(m, *m.optimize, *summary.optimization));
    m.optimize.reset();
  }

  std::string joined;
  for (const std::string& s : solved) joined += (joined.empty() ? "" : "; ") + s;
  m.description = fmt::format("{} resolved: {}", mission.name, joined.empty() ? "nothing to solve, no targets" : joined);
  m.name = resolved_name(mission.name);

  m.environment.atmosphere_table_file = relative_to(m.environment.atmosphere_table_file, folder);
  m.environment.aerodynamics_table_file = relative_to(m.environment.aerodynamics_table_file, folder);
  return m;
}

}  // namespace ascent
