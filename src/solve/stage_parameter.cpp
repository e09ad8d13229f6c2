#include "solve/stage_parameter.h"

#include <cmath>

#include <fmt/format.h>

#include "settings/staging_mass.h"

namespace ascent {

double get_stage_parameter(const StageSettings& stage, StageField field) {
  const TiltSettings tilt = stage.tilt.value_or(TiltSettings{});
  switch (field) {
    case StageField::duration: return stage.duration_s;
    case StageField::initial_mass: return stage.initial_mass_kg;
    case StageField::mass_flow: return stage.mass_flow_kg_s;
    case StageField::vacuum_thrust: return stage.vacuum_thrust_n;
    case StageField::thrust_ratio: return stage.thrust_ratio;
    case StageField::diameter: return stage.diameter_m;
    case StageField::tilt_amplitude: return tilt.amplitude_rad_s;
    case StageField::tilt_start: return tilt.start_s;
    case StageField::tilt_duration: return tilt.duration_s;
  }
  return std::nan("");
}

void set_stage_parameter(StageSettings& stage, StageField field, double value) {
  switch (field) {
    case StageField::duration: stage.duration_s = value; return;
    case StageField::initial_mass: stage.initial_mass_kg = value; return;
    case StageField::mass_flow: stage.mass_flow_kg_s = value; return;
    case StageField::vacuum_thrust: stage.vacuum_thrust_n = value; return;
    case StageField::thrust_ratio: stage.thrust_ratio = value; return;
    case StageField::diameter: stage.diameter_m = value; return;
    case StageField::tilt_amplitude:
    case StageField::tilt_start:
    case StageField::tilt_duration: break;
  }
  TiltSettings& tilt = stage.tilt ? *stage.tilt : stage.tilt.emplace();
  if (field == StageField::tilt_amplitude) tilt.amplitude_rad_s = value;
  if (field == StageField::tilt_start) tilt.start_s = value;
  if (field == StageField::tilt_duration) tilt.duration_s = value;
}

std::string stage_out_of_range(const StageSettings& stage) {
  auto finite_positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  auto finite_non_negative = [](double x) { return std::isfinite(x) && x >= 0.0; };
  if (!finite_positive(stage.duration_s)) return fmt::format("duration {} s is not positive", stage.duration_s);
  if (!finite_positive(stage.initial_mass_kg))
    return fmt::format("initial mass {} kg is not positive", stage.initial_mass_kg);
  if (!finite_non_negative(stage.mass_flow_kg_s)) return fmt::format("mass flow {} kg/s is negative", stage.mass_flow_kg_s);
  if (!finite_non_negative(stage.vacuum_thrust_n)) return fmt::format("vacuum thrust {} N is negative", stage.vacuum_thrust_n);
  if (!finite_positive(stage.thrust_ratio)) return fmt::format("thrust ratio {} is not positive", stage.thrust_ratio);
  if (!finite_non_negative(stage.diameter_m)) return fmt::format("diameter {} m is negative", stage.diameter_m);
  if (stage.vacuum_thrust_n > 0.0 && !(stage.mass_flow_kg_s > 0.0))
    return fmt::format("vacuum thrust {} N without mass flow", stage.vacuum_thrust_n);
  const double end_mass_kg = stage_end_mass_kg(stage);
  if (!(end_mass_kg > 0.0)) return fmt::format("mass at the end of the stage would be {} kg", end_mass_kg);
  if (stage.tilt) {
    const TiltSettings& tilt = *stage.tilt;
    if (!std::isfinite(tilt.amplitude_rad_s)) return "tilt amplitude is not finite";
    if (!finite_non_negative(tilt.start_s)) return fmt::format("tilt start {} s is negative", tilt.start_s);
    if (!finite_positive(tilt.duration_s)) return fmt::format("tilt duration {} s is not positive", tilt.duration_s);
    if (tilt.start_s + tilt.duration_s > stage.duration_s)
      return fmt::format("tilt window ending at {} s no longer fits the stage's {} s", tilt.start_s + tilt.duration_s,
                         stage.duration_s);
  }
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

}  // namespace ascent
