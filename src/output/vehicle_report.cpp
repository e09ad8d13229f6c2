#include "output/vehicle_report.h"

#include <fmt/format.h>

#include "loader/field_table.h"
#include "output/text_table.h"
#include "solve/optimization_point.h"
#include "solve/payload_capability.h"
#include "solve/set_values.h"
#include "vehicle/derive_stages.h"

namespace ascent {
namespace {

// The mission as the summary's flight flew it: at the capability payload, when one was solved, or
// at the optimisation's point.
MissionSettings as_flown(const Summary& summary, const MissionSettings& mission) {
  if (summary.capability && mission.vehicle) return with_payload(mission, summary.capability->payload_kg);
  if (summary.optimization && mission.optimize && !summary.optimization->variables.empty()) {
    if (std::optional<MissionSettings> at = mission_at_result(mission, *summary.optimization)) return *at;
  }
  return mission;
}

bool is_altitude(CapabilityCondition condition) { return condition == CapabilityCondition::perigee_altitude; }

// Margins and minima at the outputs' boundary: km for an altitude, km/s for a speed.
const char* km_suffix(CapabilityCondition condition) { return is_altitude(condition) ? "_km" : "_km_s"; }
const char* km_unit(CapabilityCondition condition) { return is_altitude(condition) ? "km" : "km/s"; }

std::string vehicle_stage_list(const VehicleSettings& v, const std::vector<std::size_t>& indices) {
  std::string out;
  for (std::size_t k : indices) out += (out.empty() ? "" : ",") + v.stages[k].id;
  return out;
}

void write_derived(JsonWriter& out, const MissionSettings& m) {
  const VehicleSettings& v = *m.vehicle;
  const DerivedVehicle derived = derive_vehicle(v, m.stages);
  out.key("vehicle").begin_object();
  out.key("payload_kg").value(v.payload_kg);
  out.key("stages").begin_array();
  for (std::size_t k = 0; k < v.stages.size(); ++k) {
    const double flow_kg_s = vehicle_mass_flow_kg_s(v.stages[k]);
    out.begin_object();
    out.key("id").value(v.stages[k].id);
    out.key("ignition_mass_kg").value(vehicle_ignition_mass_kg(v, k));
    out.key("mass_flow_kg_s").value(flow_kg_s);
    out.key("burn_time_s").value(v.stages[k].propellant_mass_kg / flow_kg_s);
    out.end_object();
  }
  out.end_array();
  out.key("stages_of_motion").begin_array();
  for (std::size_t i = 0; i < m.stages.size(); ++i) {
    const StageSettings& s = m.stages[i];
    const MotionStagePlan& plan = v.motion[i];
    out.begin_object();
    out.key("id").value(s.id);
    out.key("vehicle_stage");
    if (plan.burns) {
      out.value(v.stages[*plan.burns].id);
    } else {
      out.null();  // a coast
    }
    out.key("dropped").begin_array();
    for (std::size_t k : derived.dropped[i]) out.value(v.stages[k].id);
    out.end_array();
    out.key("duration_s").value(s.duration_s);
    out.key("initial_mass_kg").value(s.initial_mass_kg);
    out.key("mass_flow_kg_s").value(s.mass_flow_kg_s);
    out.key("vacuum_thrust_n").value(s.vacuum_thrust_n);
    out.key("thrust_ratio").value(s.thrust_ratio);
    out.key("diameter_m").value(s.diameter_m);
    out.end_object();
  }
  out.end_array();
  out.end_object();
}

void write_capability(JsonWriter& out, const CapabilityResult& c, const CapabilitySettings& settings) {
  const std::string margin_key = std::string("margin") + km_suffix(settings.condition);
  out.key("capability").begin_object();
  out.key("maximize").value("vehicle.payload");
  out.key("condition").value(loader::capability_condition_spec(settings.condition).key);
  out.key(std::string("minimum") + km_suffix(settings.condition)).value(settings.minimum / 1000.0);
  out.key("payload_kg").value(c.payload_kg);
  out.key("not_reaching_kg").value(c.not_reaching_kg);
  out.key(margin_key).value(c.margin / 1000.0);
  out.key("trials").begin_array();
  for (const CapabilityTrial& t : c.trials) {
    out.begin_object();
    out.key("payload_kg").value(t.payload_kg);
    out.key("reached").value(t.reached);
    out.key(margin_key);
    if (t.margin) {
      out.value(*t.margin / 1000.0);
    } else {
      out.null();
    }
    out.key("reason").value(t.reason);
    out.end_object();
  }
  out.end_array();
  out.end_object();
}

std::string derived_text(const MissionSettings& m) {
  using Align = TextTable::Align;
  const VehicleSettings& v = *m.vehicle;
  const DerivedVehicle derived = derive_vehicle(v, m.stages);
  TextTable table({{"stage", Align::left},
                   {"burns", Align::left},
                   {"drops", Align::left},
                   {"duration (s)"},
                   {"initial mass (kg)"},
                   {"mass flow (kg/s)"},
                   {"vacuum thrust (N)"},
                   {"thrust ratio"},
                   {"diameter (m)"}});
  for (std::size_t i = 0; i < m.stages.size(); ++i) {
    const StageSettings& s = m.stages[i];
    const auto& burns = v.motion[i].burns;
    const std::string drops = vehicle_stage_list(v, derived.dropped[i]);
    table.add_row({s.id, burns ? v.stages[*burns].id : "-", drops.empty() ? "-" : drops, fmt::format("{:.4f}", s.duration_s),
                   fmt::format("{:.3f}", s.initial_mass_kg), fmt::format("{:.4f}", s.mass_flow_kg_s),
                   fmt::format("{:.1f}", s.vacuum_thrust_n), fmt::format("{}", s.thrust_ratio),
                   fmt::format("{}", s.diameter_m)});
  }
  return fmt::format("stages of motion, derived from the vehicle (payload {} kg)\n", v.payload_kg) + table.render() + '\n';
}

std::string capability_text(const CapabilityResult& c, const CapabilitySettings& settings) {
  const char* unit = km_unit(settings.condition);
  std::string out = fmt::format(
      "payload capability: {} kg, the largest payload shown to reach {} >= {} {} ({} kg does not); margin {:.6g} {}\n",
      c.payload_kg, capability_condition_words(settings.condition), settings.minimum / 1000.0, unit, c.not_reaching_kg,
      c.margin / 1000.0, unit);
  TextTable table({{"trial"}, {"payload (kg)"}, {"reached", TextTable::Align::left}, {fmt::format("margin ({})", unit)},
                   {"why not", TextTable::Align::left}});
  for (std::size_t i = 0; i < c.trials.size(); ++i) {
    const CapabilityTrial& t = c.trials[i];
    table.add_row({fmt::format("{}", i + 1), fmt::format("{}", t.payload_kg), t.reached ? "yes" : "no",
                   t.margin ? fmt::format("{:.6g}", *t.margin / 1000.0) : "-", t.reason});
  }
  return out + table.render("  ") + '\n';
}

}  // namespace

void write_vehicle_json(JsonWriter& out, const Summary& summary, const MissionSettings& mission) {
  if (mission.vehicle) write_derived(out, as_flown(summary, mission));
  if (summary.capability && mission.capability) write_capability(out, *summary.capability, *mission.capability);
}

std::string capability_trial_line(std::size_t index, const CapabilityTrial& trial, const CapabilitySettings& settings) {
  const std::string verdict =
      trial.reached ? fmt::format("reaches ({} margin {:.6g} {})", capability_condition_words(settings.condition),
                                  *trial.margin / 1000.0, km_unit(settings.condition))
                    : "does not reach: " + trial.reason;
  return fmt::format("capability trial {}: payload {} kg {}", index, trial.payload_kg, verdict);
}

std::string vehicle_text(const Summary& summary, const MissionSettings& mission) {
  std::string out;
  if (summary.capability && mission.capability) out += capability_text(*summary.capability, *mission.capability);
  if (mission.vehicle) out += derived_text(as_flown(summary, mission));
  return out;
}

}  // namespace ascent
