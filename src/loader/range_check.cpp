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

bool within_bound(const FieldSpec& field, double value) {
  switch (field.bound) {
    case Bound::any: return true;
    case Bound::finite: return std::isfinite(value);
    case Bound::non_negative: return std::isfinite(value) && value >= 0.0;
    case Bound::positive: return std::isfinite(value) && value > 0.0;
    case Bound::within: return field.exclusive ? value > field.lower && value < field.upper
                                               : value >= field.lower && value <= field.upper;
  }
  return true;
}

// A number outside its bound, and the key of the sub-block it is in ("tilt"), if any.
struct Broken {
  const FieldSpec* field = nullptr;
  double value = 0.0;
  std::string_view in_block;
};

// The first number of a block, and of its sub-blocks and lists (a stage's tilt, the vehicle's
// stages), outside its bound, skipping the mission's stages when `skip_stages`. No text is made:
// this runs for every trial and every sweep case, and finds nothing almost always.
Broken first_broken(const BlockSpec& spec, const void* block, std::string_view in_block = {}, bool skip_stages = false) {
  for (const FieldSpec& field : spec.fields) {
    if (field.number.get != nullptr) {
      if (field.bound == Bound::any || !field.number.present(block)) continue;
      const double value = field.number.get(block);
      if (!within_bound(field, value)) return {&field, value, in_block};
      continue;
    }
    if (field.settings.count == nullptr || (skip_stages && field.key == "stages")) continue;
    const std::size_t n = field.settings.count(block);
    for (std::size_t i = 0; i < n; ++i) {
      if (Broken b = first_broken(*field.block, field.settings.item(const_cast<void*>(block), i), field.key); b.field) return b;
    }
  }
  return {};
}

const BlockSpec& stage_spec() {
  static const BlockSpec& spec = *mission_block().field("stages")->block;
  return spec;
}

}  // namespace

bool tilt_window_fits(const TiltSettings& tilt, double stage_duration_s) {
  return tilt.start_s + tilt.duration_s <= stage_duration_s * (1.0 + kTiltWindowSlack);
}

std::string bound_broken(const FieldSpec& field, double value) {
  if (within_bound(field, value)) return {};
  switch (field.bound) {
    case Bound::finite: return "is not finite";
    case Bound::non_negative: return "is negative";
    case Bound::positive: return "is not positive";
    case Bound::within: return "is not " + std::string(field.bound_words);
    case Bound::any: break;
  }
  return {};
}

std::string stage_out_of_range(const StageSettings& stage) {
  if (const Broken b = first_broken(stage_spec(), &stage); b.field) {
    return value_words(b.in_block.empty() ? "" : std::string(b.in_block) + " ", *b.field, b.value, bound_broken(*b.field, b.value));
  }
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

std::string model_bound_words(const MissionSettings& mission, std::string_view path) {
  if (path == "launch_site.latitude" && mission.flight.model == FlightModel::rotating_earth)
    return "a latitude between -90 deg and 90 deg, both excluded";
  if (path == "launch_site.azimuth") return "an azimuth from -360 deg to 360 deg";
  return {};
}

std::string model_bound_broken(const MissionSettings& mission, std::string_view path, double value) {
  const std::string words = model_bound_words(mission, path);
  if (words.empty()) return {};
  // 1e-15 forgives the rounding of 360 deg to radians, as the table's bounds do.
  const bool holds = path == "launch_site.latitude" ? std::fabs(value) < M_PI / 2
                                                    : std::fabs(value) <= 2 * M_PI * (1 + 1e-15);
  return holds ? std::string() : "is not " + words;
}

std::string settings_out_of_range(const MissionSettings& mission) {
  for (const StageSettings& stage : mission.stages) {
    if (std::string problem = stage_out_of_range(stage); !problem.empty()) return stage.id + ": " + problem;
  }
  if (std::string problem = staging_out_of_range(mission.stages); !problem.empty()) return problem;
  // The stages' numbers are checked above; the rest are found without text, and only one out of
  // its bound is named, by its path.
  if (first_broken(mission_block(), &mission, {}, true).field) {
    for (const NumberPath& path : number_paths(mission)) {
      if (path.in_stage()) continue;
      const double value = path.read(mission);
      if (const std::string broken = bound_broken(*path.field, value); !broken.empty()) {
        const auto& units = units::info(path.field->unit).units;
        return fmt::format("{} {}{} {}", path.text, value, units.empty() ? "" : " " + std::string(units.front().name), broken);
      }
    }
  }
  // The table's latitude bound admits the poles, where Eq. (25)-(26) still hold; the 3-D model's
  // local frame (east, north) does not exist there.
  if (mission.launch_site) {
    const double latitude_rad = mission.launch_site->latitude_rad;
    if (const std::string broken = model_bound_broken(mission, "launch_site.latitude", latitude_rad); !broken.empty())
      return fmt::format("launch_site.latitude {} rad {}", latitude_rad, broken);
    for (const double azimuth_rad : mission.launch_site->azimuths_rad) {
      if (const std::string broken = model_bound_broken(mission, "launch_site.azimuth", azimuth_rad); !broken.empty())
        return fmt::format("launch_site.azimuth {} rad {}", azimuth_rad, broken);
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
