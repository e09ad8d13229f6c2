#include "sweep/settings_path.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "base/input_error.h"
#include "loader/field_table.h"
#include "loader/suggest.h"
#include "loader/yaml_scalar.h"
#include "solve/stage_parameter.h"
#include "vehicle/derive_stages.h"

namespace ascent::sweep {
namespace {

using loader::mission_block;

// Which member each environment key binds to; the kinds come from the field table.
struct EnvironmentMember {
  std::string_view key;
  EnvironmentField field;
  double EnvironmentSettings::*member;
};
constexpr EnvironmentMember kEnvironment[] = {
    {"gravitational_parameter", EnvironmentField::gravitational_parameter,
     &EnvironmentSettings::gravitational_parameter_m3_s2},
    {"earth_radius", EnvironmentField::earth_radius, &EnvironmentSettings::earth_radius_m},
    {"sea_level_pressure", EnvironmentField::sea_level_pressure, &EnvironmentSettings::sea_level_pressure_pa},
};

const EnvironmentMember& environment_member(EnvironmentField field) {
  for (const auto& m : kEnvironment) {
    if (m.field == field) return m;
  }
  throw std::logic_error("sweep: an environment field without a key");
}

const loader::FieldSpec& table_field(const loader::BlockSpec& block, std::string_view key) {
  const loader::FieldSpec* field = block.field(key);
  if (field == nullptr) throw std::logic_error("sweep: the field table has no key " + std::string(key));
  return *field;
}

SettingsPath integer_path(std::string text, const loader::FieldSpec& field) {
  SettingsPath p;
  p.text = std::move(text);
  p.is_integer = true;
  p.minimum = field.minimum;
  p.maximum = field.maximum;
  return p;
}

bool is_targets_own(const MissionSettings& mission, std::size_t stage_index, StageField field) {
  for (const TargetSettings& t : mission.targets) {
    for (const TargetVariable& v : t.vary) {
      if (v.parameter.stage_index == stage_index && v.parameter.field == field) return true;
    }
  }
  return false;
}

const loader::BlockSpec& block_of(const loader::BlockSpec& parent, std::string_view key) {
  const loader::FieldSpec& field = table_field(parent, key);
  if (field.block == nullptr) throw std::logic_error("sweep: the field table's " + std::string(key) + " is no block");
  return *field.block;
}

double& pitch_over_member(PitchOverSettings& p, PitchOverField field) {
  switch (field) {
    case PitchOverField::altitude: return *p.altitude_m;
    case PitchOverField::time: return *p.time_s;
    case PitchOverField::flight_path_angle: break;
  }
  return p.flight_path_angle_rad;
}

const std::string kExpectedPath =
    "a number of this mission that a sweep can vary: STAGE_ID.FIELD, STAGE_ID.tilt.FIELD, environment.FIELD, "
    "integrator.tolerance, launch.pitch_over.FIELD, targets.N.FIELD (N from 1) or vehicle.payload";

}  // namespace

std::vector<SettingsPath> sweepable_paths(const MissionSettings& mission) {
  std::vector<SettingsPath> paths;
  const loader::BlockSpec& stage_block = *mission_block().field("stages")->block;
  for (std::size_t i = 0; i < mission.stages.size(); ++i) {
    const StageSettings& stage = mission.stages[i];
    for (const loader::VariedField& v : loader::varied_fields()) {
      if (v.suffix.substr(0, 5) == "tilt." && !stage.tilt) continue;
      if (is_targets_own(mission, i, v.field)) continue;
      if (mission.vehicle && derived_from_vehicle(v.field)) continue;  // vary the vehicle instead
      SettingsPath p;
      p.text = stage.id + "." + std::string(v.suffix);
      p.place = Place::stage_field;
      p.index = i;
      p.stage_field = v.field;
      p.kind = loader::varied_kind(v.field);
      paths.push_back(std::move(p));
    }
    SettingsPath intervals = integer_path(stage.id + ".intervals", table_field(stage_block, "intervals"));
    intervals.place = Place::stage_intervals;
    intervals.index = i;
    paths.push_back(std::move(intervals));
  }

  const loader::BlockSpec& environment_block = *mission_block().field("environment")->block;
  for (const EnvironmentMember& m : kEnvironment) {
    SettingsPath p;
    p.text = "environment." + std::string(m.key);
    p.place = Place::environment;
    p.environment_field = m.field;
    p.kind = table_field(environment_block, m.key).unit;
    paths.push_back(std::move(p));
  }

  if (mission.integrator.method == IntegratorMethod::dopri5) {  // rk4 has no tolerance
    SettingsPath p;
    p.text = "integrator.tolerance";
    p.place = Place::integrator_tolerance;
    p.kind = table_field(block_of(mission_block(), "integrator"), "tolerance").unit;
    paths.push_back(std::move(p));
  }
  if (const auto& pitch_over = mission.launch.pitch_over) {
    const loader::BlockSpec& block = block_of(block_of(mission_block(), "launch"), "pitch_over");
    auto pitch_path = [&](std::string_view key, PitchOverField field) {
      SettingsPath p;
      p.text = "launch.pitch_over." + std::string(key);
      p.place = Place::pitch_over;
      p.pitch_over_field = field;
      p.kind = table_field(block, key).unit;
      paths.push_back(std::move(p));
    };
    if (pitch_over->altitude_m) pitch_path("altitude", PitchOverField::altitude);
    if (pitch_over->time_s) pitch_path("time", PitchOverField::time);
    pitch_path("flight_path_angle", PitchOverField::flight_path_angle);
  }

  const loader::BlockSpec& target_block = *mission_block().field("targets")->block;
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
    SettingsPath iterations = integer_path(prefix + "max_iterations", table_field(target_block, "max_iterations"));
    iterations.place = Place::target;
    iterations.index = k;
    iterations.target_field = TargetField::max_iterations;
    paths.push_back(std::move(iterations));
  }

  if (mission.vehicle) {
    SettingsPath p;
    p.text = "vehicle.payload";
    p.place = Place::vehicle_payload;
    p.kind = units::Kind::mass;
    paths.push_back(std::move(p));
  }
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
  if (mission.vehicle) {
    for (const StageSettings& stage : mission.stages) {
      for (const loader::VariedField& v : loader::varied_fields()) {
        if (derived_from_vehicle(v.field) && text == stage.id + "." + std::string(v.suffix)) {
          throw InputError(InputError::Kind::semantic, "--vary", 0, 0, std::string(text),
                           "a value derived from the vehicle",
                           "vehicle.payload, a stage's duration or tilt, or another value of the mission: in the "
                           "vehicle form the stages' masses, flows, thrusts and diameters come from the vehicle");
        }
      }
    }
  }
  std::string expected = kExpectedPath;
  if (const auto guess = loader::nearest(text, known)) expected += " (did you mean " + *guess + "?)";
  throw InputError(InputError::Kind::shape, "--vary", 0, 0, "",
                   "the path " + loader::quote_for_message(text) + ", which this mission has no number at", expected);
}

double read_value(const MissionSettings& mission, const SettingsPath& path) {
  switch (path.place) {
    case Place::stage_field: return get_stage_parameter(mission.stages[path.index], path.stage_field);
    case Place::stage_intervals: return mission.stages[path.index].intervals;
    case Place::environment: return mission.environment.*environment_member(path.environment_field).member;
    case Place::integrator_tolerance: return mission.integrator.tolerance;
    case Place::pitch_over: {
      PitchOverSettings pitch_over = *mission.launch.pitch_over;
      return pitch_over_member(pitch_over, path.pitch_over_field);
    }
    case Place::target: {
      const TargetSettings& t = mission.targets[path.index];
      switch (path.target_field) {
        case TargetField::goal_value: return t.goals.at(path.item).value;
        case TargetField::tolerance: return t.vary.at(path.item).tolerance;
        case TargetField::goal_tolerance: return t.goals.at(path.item).tolerance;
        case TargetField::max_iterations: return t.max_iterations;
      }
      break;
    }
    case Place::vehicle_payload: return mission.vehicle->payload_kg;
  }
  throw std::logic_error("sweep: a settings path of no known place");
}

void write_value(MissionSettings& mission, const SettingsPath& path, double value) {
  switch (path.place) {
    case Place::stage_field:
      set_stage_parameter(mission.stages[path.index], path.stage_field, value);
      if (mission.vehicle && path.stage_field == StageField::duration) {
        mission.vehicle->motion.at(path.index).duration_s = value;
      }
      return;
    case Place::stage_intervals: mission.stages[path.index].intervals = static_cast<int>(value); return;
    case Place::environment: mission.environment.*environment_member(path.environment_field).member = value; return;
    case Place::integrator_tolerance: mission.integrator.tolerance = value; return;
    case Place::pitch_over: pitch_over_member(*mission.launch.pitch_over, path.pitch_over_field) = value; return;
    case Place::target: {
      TargetSettings& t = mission.targets[path.index];
      switch (path.target_field) {
        case TargetField::goal_value: t.goals.at(path.item).value = value; return;
        case TargetField::tolerance: t.vary.at(path.item).tolerance = value; return;
        case TargetField::goal_tolerance: t.goals.at(path.item).tolerance = value; return;
        case TargetField::max_iterations: t.max_iterations = static_cast<int>(value); return;
      }
      break;
    }
    case Place::vehicle_payload: mission.vehicle->payload_kg = value; return;
  }
  throw std::logic_error("sweep: a settings path of no known place");
}

std::string settings_out_of_range(const MissionSettings& mission) {
  for (const StageSettings& stage : mission.stages) {
    const std::string problem = stage_out_of_range(stage);
    if (!problem.empty()) return stage.id + ": " + problem;
  }
  if (std::string problem = staging_out_of_range(mission.stages); !problem.empty()) return problem;
  const loader::BlockSpec& environment_block = *mission_block().field("environment")->block;
  for (const EnvironmentMember& m : kEnvironment) {
    const double value = mission.environment.*m.member;
    if (!(std::isfinite(value) && value > 0.0)) {
      const auto& units = units::info(table_field(environment_block, m.key).unit).units;
      return fmt::format("environment.{} {} {} is not positive", m.key, value, units.front().name);
    }
  }
  if (!(mission.integrator.tolerance > 0.0)) {
    return fmt::format("integrator.tolerance {} is not positive", mission.integrator.tolerance);
  }
  if (const auto& p = mission.launch.pitch_over) {
    if ((p->altitude_m && !(*p->altitude_m >= 0.0)) || (p->time_s && !(*p->time_s >= 0.0))) {
      return "launch.pitch_over: a negative altitude or time";
    }
    if (!std::isfinite(p->flight_path_angle_rad)) return "launch.pitch_over.flight_path_angle is not finite";
  }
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
  if (mission.vehicle && !(std::isfinite(mission.vehicle->payload_kg) && mission.vehicle->payload_kg >= 0.0)) {
    return fmt::format("vehicle.payload {} kg is negative", mission.vehicle->payload_kg);
  }
  return {};
}

}  // namespace ascent::sweep
