#include "vehicle/derive_stages.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace ascent {

namespace {

// A burn of a given duration may use the propellant left to within rounding, and then uses all
// of it: a resolved mission writes a full burn's duration, remaining / mdot, and reads it back as
// a burn of that length.
constexpr double kPropellantRoundingRel = 1e-9;

class Derivation {
 public:
  Derivation(const VehicleSettings& vehicle, const std::vector<StageSettings>& motion_stages)
      : vehicle_(vehicle), remaining_kg_(vehicle.stages.size()), dropped_at_(vehicle.stages.size()),
        burnt_in_(vehicle.stages.size()) {
    for (std::size_t k = 0; k < vehicle.stages.size(); ++k) remaining_kg_[k] = vehicle.stages[k].propellant_mass_kg;
    out_.stages = motion_stages;
    out_.dropped.resize(motion_stages.size());
  }

  DerivedVehicle run() {
    if (vehicle_.motion.size() != out_.stages.size()) {
      throw std::logic_error("derive_vehicle: one plan per stage of motion is needed");
    }
    for (std::size_t i = 0; i < out_.stages.size() && !out_.problem; ++i) motion_stage(i);
    for (std::size_t k = 0; k < vehicle_.stages.size() && !out_.problem; ++k) {
      if (!burnt_in_[k]) {
        problem(0, "id", fmt::format("no stage of motion burns {}", vehicle_.stages[k].id),
                fmt::format("every vehicle stage burnt by a stage of motion with vehicle_stage: {} (a stage that never "
                            "burns is dead weight; leave it out of the vehicle)",
                            vehicle_.stages[k].id),
                k);
      }
    }
    return std::move(out_);
  }

 private:
  const VehicleStageSettings& stage(std::size_t k) const { return vehicle_.stages[k]; }

  void problem(std::size_t i, std::string key, std::string note, std::string expected,
               std::optional<std::size_t> vehicle_index = std::nullopt) {
    out_.problem = VehicleProblem{i, vehicle_index, std::move(key), std::move(note), std::move(expected)};
  }

  // Why vehicle stage k is gone, for messages.
  std::string gone(std::size_t k) const {
    return fmt::format("{} was dropped at the start of {}", stage(k).id, out_.stages[*dropped_at_[k]].id);
  }

  // Drops every attached stage below `k` (not k itself) at the start of stage of motion i.
  void drop_below(std::size_t k, std::size_t i) {
    for (; lowest_ < k; ++lowest_) {
      dropped_at_[lowest_] = i;
      out_.dropped[i].push_back(lowest_);
    }
  }

  // The vehicle's mass now: the payload, then every attached stage from the top down.
  double mass_kg() const {
    double m = vehicle_.payload_kg;
    for (std::size_t k = vehicle_.stages.size(); k-- > lowest_;) {
      const double burnt_kg = stage(k).propellant_mass_kg - remaining_kg_[k];
      m += (stage(k).stage_mass_kg - burnt_kg) + stage(k).jettison_mass_kg;
    }
    return m;
  }

  void motion_stage(std::size_t i) {
    const MotionStagePlan& plan = vehicle_.motion[i];
    StageSettings& s = out_.stages[i];
    if (plan.drops) {
      const std::size_t d = *plan.drops;
      if (d < lowest_) return problem(i, "drop", gone(d), fmt::format("a vehicle stage still attached at the start of {}", s.id));
      drop_below(d + 1, i);
    }
    if (plan.burns) {
      burn(i, *plan.burns, plan.duration_s);
    } else {
      coast(i, plan.duration_s);
    }
  }

  void burn(std::size_t i, std::size_t k, std::optional<double> duration_s) {
    StageSettings& s = out_.stages[i];
    if (k < lowest_) {
      return problem(i, "vehicle_stage", gone(k),
                     fmt::format("a vehicle stage still attached at the start of {}: stages burn bottom to top", s.id));
    }
    drop_below(k, i);
    const VehicleStageSettings& v = stage(k);
    const double flow_kg_s = vehicle_mass_flow_kg_s(v);
    if (!(remaining_kg_[k] > 0.0)) {
      const std::string after = burnt_in_[k] ? " after " + out_.stages[*burnt_in_[k]].id : "";
      return problem(i, "vehicle_stage", fmt::format("{} has no propellant left{}", v.id, after),
                     "a vehicle stage with propellant left");
    }
    s.initial_mass_kg = mass_kg();
    s.mass_flow_kg_s = flow_kg_s;
    s.vacuum_thrust_n = v.vacuum_thrust_n;
    s.thrust_ratio = vehicle_thrust_ratio(v);
    s.diameter_m = v.diameter_m;
    // The propellant burns at the flown mass flow (thrust_scale), the stated one times the scale.
    s.vehicle_thrust_scale = v.thrust_scale;
    s.vehicle_isp_scale = v.isp_scale;
    const double flown_flow_kg_s = flow_kg_s * (s.thrust_scale * s.vehicle_thrust_scale);
    if (duration_s) {
      const double burnt_kg = flown_flow_kg_s * *duration_s;
      if (burnt_kg > remaining_kg_[k] * (1.0 + kPropellantRoundingRel)) {
        return problem(i, "duration",
                       fmt::format("burning {:.6g} kg of {}'s {:.6g} kg of propellant left", burnt_kg, v.id, remaining_kg_[k]),
                       fmt::format("a burn of at most {:.6g} s (the propellant left over the mass flow {:.6g} kg/s), or no "
                                   "duration to burn it all",
                                   remaining_kg_[k] / flown_flow_kg_s, flown_flow_kg_s));
      }
      s.duration_s = *duration_s;
      // Within rounding of all of it, it is all of it: the masses that follow are then the same
      // doubles as a burn without a duration gives.
      const bool all = burnt_kg >= remaining_kg_[k] * (1.0 - kPropellantRoundingRel);
      remaining_kg_[k] = all ? 0.0 : remaining_kg_[k] - burnt_kg;
    } else {
      s.duration_s = remaining_kg_[k] / flown_flow_kg_s;  // TBD * SMD = M_p
      remaining_kg_[k] = 0.0;
    }
    burnt_in_[k] = i;
    last_burnt_ = k;
  }

  void coast(std::size_t i, std::optional<double> duration_s) {
    StageSettings& s = out_.stages[i];
    if (!duration_s) {
      return problem(i, "duration", "a coast without a duration",
                     "the coast's duration, or a vehicle_stage for this stage of motion to burn");
    }
    const std::size_t n = vehicle_.stages.size();
    s.duration_s = *duration_s;
    s.initial_mass_kg = mass_kg();
    s.mass_flow_kg_s = 0.0;
    s.vacuum_thrust_n = 0.0;
    s.vehicle_thrust_scale = 1.0;
    s.vehicle_isp_scale = 1.0;
    s.thrust_ratio = vehicle_thrust_ratio(stage(last_burnt_ ? *last_burnt_ : std::min(lowest_, n - 1)));
    s.diameter_m = stage(std::min(lowest_, n - 1)).diameter_m;
  }

  const VehicleSettings& vehicle_;
  std::vector<double> remaining_kg_;                    // propellant left per vehicle stage
  std::vector<std::optional<std::size_t>> dropped_at_;  // the stage of motion that dropped it
  std::vector<std::optional<std::size_t>> burnt_in_;    // the last stage of motion that burnt it
  std::size_t lowest_ = 0;                              // the lowest vehicle stage attached
  std::optional<std::size_t> last_burnt_;
  DerivedVehicle out_;
};

}  // namespace

double vehicle_mass_flow_kg_s(const VehicleStageSettings& stage) {
  if (stage.mass_flow_kg_s) return *stage.mass_flow_kg_s;
  return stage.vacuum_thrust_n / (kStandardGravity_m_s2 * stage.specific_impulse_s.value_or(0.0));
}

double vehicle_thrust_ratio(const VehicleStageSettings& stage) {
  if (stage.thrust_ratio) return *stage.thrust_ratio;
  // One mass flow at every pressure, so T_vac / T_sl = I_sp / I_sp,sl (Eq. (6) at p = p_sl).
  if (stage.isp_sea_level_s) return vehicle_vacuum_isp_s(stage) / *stage.isp_sea_level_s;
  if (stage.thrust_sea_level_n) return stage.vacuum_thrust_n / *stage.thrust_sea_level_n;
  return 1.0;
}

double vehicle_vacuum_isp_s(const VehicleStageSettings& stage) {
  if (stage.specific_impulse_s) return *stage.specific_impulse_s;
  return stage.vacuum_thrust_n / (kStandardGravity_m_s2 * stage.mass_flow_kg_s.value_or(0.0));
}

double vehicle_ignition_mass_kg(const VehicleSettings& vehicle, std::size_t k) {
  // Summed from the top down, in the order derive_vehicle sums the mass at the first ignition.
  double m = vehicle.payload_kg;
  for (std::size_t j = vehicle.stages.size(); j-- > k;) m += vehicle.stages[j].stage_mass_kg + vehicle.stages[j].jettison_mass_kg;
  return m;
}

DerivedVehicle derive_vehicle(const VehicleSettings& vehicle, const std::vector<StageSettings>& motion_stages) {
  return Derivation(vehicle, motion_stages).run();
}

void derive_stages(const VehicleSettings& vehicle, std::vector<StageSettings>& stages) {
  DerivedVehicle derived = derive_vehicle(vehicle, stages);
  if (derived.problem) {
    const VehicleProblem& p = *derived.problem;
    const std::string where =
        p.vehicle_index ? "vehicle." + vehicle.stages[*p.vehicle_index].id : stages[p.motion_index].id;
    throw std::invalid_argument(fmt::format("{}.{}: {}; expected {}", where, p.key, p.found, p.expected));
  }
  stages = std::move(derived.stages);
}

bool derived_from_vehicle(StageField field) {
  switch (field) {
    case StageField::initial_mass:
    case StageField::mass_flow:
    case StageField::vacuum_thrust:
    case StageField::thrust_ratio:
    case StageField::diameter: return true;
    case StageField::duration:
    case StageField::tilt_amplitude:
    case StageField::tilt_start:
    case StageField::tilt_duration:
    case StageField::attitude_pitch:
    case StageField::attitude_heading:
    case StageField::thrust_scale:
    case StageField::isp_scale: return false;
  }
  return false;
}


}  // namespace ascent
