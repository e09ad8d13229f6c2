#include "sweep/settings_path.h"

#include <stdexcept>

#include <fmt/format.h>

#include "base/input_error.h"
#include "loader/field_table.h"
#include "loader/suggest.h"
#include "loader/yaml_scalar.h"
#include "vehicle/derive_stages.h"

namespace ascent::sweep {
namespace {

using loader::mission_block;

// The stage value a stage path names ("tilt.amplitude", "attitude.pitch.2"), if a target may vary it.
std::optional<StageParameter> stage_parameter_of(const loader::NumberPath& p) {
  if (!p.in_stage()) return std::nullopt;
  auto parameter = loader::varied_parameter_of(p.suffix());
  if (parameter) parameter->stage_index = p.stage_index();
  return parameter;
}

bool is_targets_own(const MissionSettings& mission, const loader::NumberPath& p) {
  const auto parameter = stage_parameter_of(p);
  if (!parameter) return false;
  for (const TargetSettings& t : mission.targets) {
    for (const TargetVariable& v : t.vary) {
      if (v.parameter.stage_index == parameter->stage_index && v.parameter.field == parameter->field &&
          v.parameter.node == parameter->node) {
        return true;
      }
    }
  }
  return false;
}

// The optimiser adjusts its variables in every case, so a swept value there would be overwritten.
bool is_optimized(const MissionSettings& mission, const loader::NumberPath& p) {
  if (!mission.optimize) return false;
  for (const OptimizeVariable& v : mission.optimize->vary) {
    if (v.path == p.text) return true;
  }
  return false;
}

// In the vehicle form a stage's masses, flows, thrusts and diameter come from the vehicle.
bool derived_in_vehicle_form(const MissionSettings& mission, const loader::NumberPath& p) {
  const auto parameter = stage_parameter_of(p);
  return mission.vehicle && parameter && derived_from_vehicle(parameter->field);
}

bool sweepable(const MissionSettings& mission, const loader::NumberPath& p) {
  if (is_targets_own(mission, p) || is_optimized(mission, p) || derived_in_vehicle_form(mission, p)) return false;
  if (p.text == "integrator.tolerance") return mission.integrator.method == IntegratorMethod::dopri5;  // rk4 has none
  return p.field->key != "ignition_mass";  // a check on the bookkeeping, which nothing flies with
}

SettingsPath number_path(loader::NumberPath p) {
  SettingsPath s;
  s.text = p.text;
  s.kind = p.field->unit;
  s.is_integer = p.field->type == loader::FieldType::integer;
  s.minimum = p.field->minimum;
  s.maximum = p.field->maximum;
  s.number = std::move(p);
  return s;
}

const loader::FieldSpec& target_field(std::string_view key) {
  return *mission_block().field("targets")->block->field(key);
}

void add_target_paths(const MissionSettings& mission, std::vector<SettingsPath>& paths) {
  for (std::size_t k = 0; k < mission.targets.size(); ++k) {
    const TargetSettings& t = mission.targets[k];
    const std::string prefix = fmt::format("targets.{}.", k + 1);
    auto target_path = [&](std::string key, TargetField field, units::Kind kind, std::size_t item) {
      SettingsPath p;
      p.text = prefix + key;
      p.place = Place::target;
      p.index = k;
      p.target_field = field;
      p.kind = kind;
      p.item = item;
      paths.push_back(std::move(p));
    };
    // Each goal's value; its tolerance as goal_tolerance (one goal) or goal_tolerance.KEY (a
    // mapping, Newton's method); the step tolerance of the secant method's one value.
    const bool secant = t.method == TargetMethod::secant;
    for (std::size_t i = 0; i < t.goals.size(); ++i) {
      const loader::GoalSpec& goal = loader::goal_spec(t.goals[i].kind);
      target_path(std::string(goal.key), TargetField::goal_value, goal.unit, i);
    }
    if (secant) target_path("tolerance", TargetField::tolerance, loader::varied_kind(t.vary.front().parameter.field), 0);
    for (std::size_t i = 0; i < t.goals.size(); ++i) {
      const loader::GoalSpec& goal = loader::goal_spec(t.goals[i].kind);
      target_path(secant ? std::string("goal_tolerance") : "goal_tolerance." + std::string(goal.key),
                  TargetField::goal_tolerance, goal.unit, i);
    }
    target_path("max_iterations", TargetField::max_iterations, units::Kind::dimensionless, 0);
    SettingsPath& iterations = paths.back();
    iterations.is_integer = true;
    iterations.minimum = target_field("max_iterations").minimum;
    iterations.maximum = target_field("max_iterations").maximum;
  }
}

}  // namespace

std::string target_path_patterns_markdown() {
  return "| `targets.N.GOAL` | the goal's kind (sweeps only) | The value target N solves its goal GOAL for, such as "
         "`targets.1.flight_path_angle`. |\n"
         "| `targets.N.tolerance` | the kind of the target's `vary` (sweeps only) | The secant method's step "
         "tolerance. |\n"
         "| `targets.N.goal_tolerance` | the goal's kind (sweeps only) | How close the goal must come; "
         "`targets.N.goal_tolerance.GOAL` for one goal of several (Newton's method). |\n"
         "| `targets.N.max_iterations` | an integer (sweeps only) | The most trials target N may fly. |\n";
}

namespace {

const std::string kExpectedPath =
    "a number of this mission that a sweep can vary: STAGE_ID.FIELD, STAGE_ID.tilt.FIELD, "
    "STAGE_ID.attitude.pitch.N, STAGE_ID.attitude.heading.N, environment.FIELD, integrator.tolerance, launch.pitch_over.FIELD, launch_site.FIELD, targets.N.FIELD (N from 1), vehicle.payload "
    "or vehicle.STAGE_ID.FIELD";

}  // namespace

std::vector<SettingsPath> sweepable_paths(const MissionSettings& mission) {
  std::vector<SettingsPath> stage_paths, other_paths;
  for (loader::NumberPath& p : loader::number_paths(mission)) {
    if (!sweepable(mission, p)) continue;
    (p.in_stage() ? stage_paths : other_paths).push_back(number_path(std::move(p)));
  }
  std::vector<SettingsPath> paths = std::move(stage_paths);
  for (SettingsPath& p : other_paths) paths.push_back(std::move(p));
  add_target_paths(mission, paths);
  return paths;
}

SettingsPath resolve_settings_path(const MissionSettings& mission, std::string_view text) {
  const std::vector<SettingsPath> paths = sweepable_paths(mission);
  std::vector<std::string> known;
  for (const SettingsPath& p : paths) {
    if (p.text == text) return p;
    known.push_back(p.text);
  }
  for (std::size_t k = 0; k < mission.targets.size(); ++k) {
    bool own = false;
    for (const TargetVariable& v : mission.targets[k].vary) own = own || v.path == text;
    if (own) {
      throw InputError(InputError::Kind::semantic, "--vary", 0, 0, std::string(text),
                       fmt::format("the value targets.{} solves for", k + 1),
                       "a value no target varies: each case's target would overwrite it");
    }
  }
  if (const auto p = loader::find_number_path(mission, text); p && is_optimized(mission, *p)) {
    throw InputError(InputError::Kind::semantic, "--vary", 0, 0, std::string(text), "a value optimize varies",
                     "a value optimize does not vary: each case's optimisation would overwrite it (its start, min "
                     "and max are optimize.vary's)");
  }
  if (const auto p = loader::find_number_path(mission, text); p && derived_in_vehicle_form(mission, *p)) {
    throw InputError(InputError::Kind::semantic, "--vary", 0, 0, std::string(text), "a value derived from the vehicle",
                     "vehicle.payload, a stage's duration or tilt, or another value of the mission: in the "
                     "vehicle form the stages' masses, flows, thrusts and diameters come from the vehicle");
  }
  std::string expected = kExpectedPath;
  if (const auto guess = loader::nearest(text, known)) expected += " (did you mean " + *guess + "?)";
  throw InputError(InputError::Kind::shape, "--vary", 0, 0, "",
                   "the path " + loader::quote_for_message(text) + ", which this mission has no number at", expected);
}

double read_value(const MissionSettings& mission, const SettingsPath& path) {
  if (path.place == Place::number) return path.number.read(mission);
  const TargetSettings& t = mission.targets[path.index];
  switch (path.target_field) {
    case TargetField::goal_value: return t.goals.at(path.item).value;
    case TargetField::tolerance: return t.vary.at(path.item).tolerance;
    case TargetField::goal_tolerance: return t.goals.at(path.item).tolerance;
    case TargetField::max_iterations: return t.max_iterations;
  }
  throw std::logic_error("sweep: a target field of no known kind");
}

std::optional<MissionValue> mission_value(const SettingsPath& path, double value) {
  if (path.place != Place::number) return std::nullopt;
  return mission_value_of(path.number, value);
}

void write_value(MissionSettings& mission, const SettingsPath& path, double value) {
  if (path.place == Place::number) return path.number.write(mission, value);
  TargetSettings& t = mission.targets[path.index];
  switch (path.target_field) {
    case TargetField::goal_value: t.goals.at(path.item).value = value; return;
    case TargetField::tolerance: t.vary.at(path.item).tolerance = value; return;
    case TargetField::goal_tolerance: t.goals.at(path.item).tolerance = value; return;
    case TargetField::max_iterations: t.max_iterations = static_cast<int>(value); return;
  }
  throw std::logic_error("sweep: a target field of no known kind");
}


}  // namespace ascent::sweep
