#include "loader/vehicle_binding.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "loader/field_table.h"
#include "loader/value_checks.h"
#include "loader/yaml_scalar.h"
#include "vehicle/derive_stages.h"

namespace ascent::loader {

namespace {

using units::Kind;

// A written value agrees with the derived one to this relative difference: far below any digit a
// mission file gives, far above the rounding of a sum of a few masses in another order.
constexpr double kAgreementRel = 1e-9;

bool agrees(double written, double derived) {
  return std::fabs(written - derived) <= kAgreementRel * std::max(std::fabs(written), std::fabs(derived));
}

const BlockSpec& vehicle_spec() { return *mission_block().field("vehicle")->block; }
const BlockSpec& vehicle_stage_spec() { return *vehicle_spec().field("stages")->block; }
const BlockSpec& motion_spec() { return *mission_block().field("stages")->block; }

std::vector<BlockReader> readers(const Checked& list, const BlockSpec& spec) {
  std::vector<BlockReader> out;
  for (const Checked& item : list.items) out.emplace_back(item, spec);
  return out;
}

// A value --set brought in has the override as its place, not a line of the file.
bool overridden(const Checked& c) {
  if (c.place.line == 0 && c.place.file == "--set") return true;
  for (const auto& member : c.members) {
    if (overridden(member.second)) return true;
  }
  for (const Checked& item : c.items) {
    if (overridden(item)) return true;
  }
  return false;
}

std::size_t vehicle_stage_named(const Checked& reference, const VehicleSettings& vehicle) {
  std::string ids;
  for (std::size_t k = 0; k < vehicle.stages.size(); ++k) {
    if (vehicle.stages[k].id == reference.text) return k;
    ids += (k ? ", " : "") + vehicle.stages[k].id;
  }
  fail_semantic(reference, reference.written + " (no vehicle stage " + reference.text + ")", "a vehicle stage id: one of " + ids);
}

void check_vehicle_values(const VehicleSettings& v, const BlockReader& vr, const std::vector<BlockReader>& stages) {
  require_bounds(vr, vehicle_spec(), &v);
  for (std::size_t k = 0; k < v.stages.size(); ++k) {
    const VehicleStageSettings& s = v.stages[k];
    const BlockReader& r = stages[k];
    require_bounds(r, vehicle_stage_spec(), &s);
    if (s.isp_sea_level_s && *s.isp_sea_level_s > vehicle_vacuum_isp_s(s)) {
      fail_key(r, "isp_sea_level",
               r.member("isp_sea_level")->written + " (above the vacuum isp, " +
                   amount(vehicle_vacuum_isp_s(s), Kind::time) + ")",
               "a sea-level isp of at most the vacuum isp: the back pressure of the air can only lower it");
    }
    if (s.thrust_sea_level_n && *s.thrust_sea_level_n > s.vacuum_thrust_n) {
      fail_key(r, "thrust_sea_level",
               r.member("thrust_sea_level")->written + " (above the vacuum_thrust, " +
                   amount(s.vacuum_thrust_n, Kind::force) + ")",
               "a sea-level thrust of at most the vacuum thrust: the back pressure of the air can only lower it");
    }
    if (s.propellant_mass_kg > s.stage_mass_kg) {
      fail_key(r, "propellant_mass",
               r.member("propellant_mass")->written + " (more than the stage_mass, " + amount(s.stage_mass_kg, Kind::mass) + ")",
               "a propellant mass of at most the stage mass, which includes it");
    }
  }
}

[[noreturn]] void fail_problem(const VehicleProblem& p, const std::vector<BlockReader>& motion,
                               const std::vector<BlockReader>& vehicle_stages) {
  const BlockReader& r = p.vehicle_index ? vehicle_stages.at(*p.vehicle_index) : motion.at(p.motion_index);
  const Checked* value = r.member(p.key);
  fail_key(r, p.key, (value ? value->written : std::string("nothing")) + " (" + p.found + ")", p.expected);
}

// Table 6's ignition weights, where given, must add up with the payload and jettison masses.
void check_ignition_masses(const VehicleSettings& v, const std::vector<BlockReader>& stages) {
  for (std::size_t k = 0; k < v.stages.size(); ++k) {
    const auto& written = v.stages[k].ignition_mass_kg;
    const double derived = vehicle_ignition_mass_kg(v, k);
    if (!written || agrees(*written, derived)) continue;
    const std::string carried = k + 1 < v.stages.size() ? "the ignition mass of " + v.stages[k + 1].id : "the payload";
    fail_key(stages[k], "ignition_mass",
             stages[k].member("ignition_mass")->written +
                 fmt::format(" (stage_mass + jettison_mass + {} make {}: {} {})", carried, amount(derived, Kind::mass),
                             amount(std::fabs(*written - derived), Kind::mass),
                             *written > derived ? "unaccounted for" : "more than written"),
             "an ignition mass that adds up: declare mass dropped with this stage (an interstage, a fairing) as its "
             "jettison_mass, or correct the masses");
  }
}

// The stage-of-motion values the vehicle form derives; a file may write them only as they derive.
struct DerivedKey {
  std::string_view key;
  double StageSettings::*member;
  Kind kind;
};
constexpr DerivedKey kDerivedKeys[] = {
    {"initial_mass", &StageSettings::initial_mass_kg, Kind::mass},
    {"mass_flow", &StageSettings::mass_flow_kg_s, Kind::mass_flow},
    {"vacuum_thrust", &StageSettings::vacuum_thrust_n, Kind::force},
    {"thrust_ratio", &StageSettings::thrust_ratio, Kind::dimensionless},
    {"diameter", &StageSettings::diameter_m, Kind::length},
};

void check_written_values(const std::vector<StageSettings>& derived, const std::vector<BlockReader>& motion) {
  for (std::size_t i = 0; i < derived.size(); ++i) {
    for (const DerivedKey& d : kDerivedKeys) {
      const Checked* written = motion[i].member(d.key);
      const double value = derived[i].*d.member;
      if (!written || agrees(written->number, value)) continue;
      fail_key(motion[i], d.key, written->written + " (the vehicle gives " + amount(value, d.kind) + ")",
               fmt::format("{}, derived from the vehicle, or no {}: in the vehicle form the stages of motion follow from "
                           "the vehicle",
                           amount(value, d.kind), d.key));
    }
  }
}

// Every stage of motion must keep a positive mass; only a payload of 0 can break that.
void check_derived_masses(const MissionSettings& m, const BlockReader& vr) {
  for (const StageSettings& s : m.stages) {
    const double end_kg = s.initial_mass_kg - s.mass_flow_kg_s * (s.thrust_scale * s.vehicle_thrust_scale) * s.duration_s;
    if (s.initial_mass_kg > 0.0 && end_kg > 0.0) continue;
    fail_key(vr, "payload",
             shown(vr, "payload", m.vehicle->payload_kg, Kind::mass) +
                 fmt::format(" ({} would {} with {})", s.id, s.initial_mass_kg > 0.0 ? "end" : "begin",
                             amount(std::min(s.initial_mass_kg, end_kg), Kind::mass)),
             "a payload that keeps the vehicle's mass above 0 through every stage of motion");
  }
}

}  // namespace

VehicleSettings bind_vehicle(const BlockReader& vehicle) {
  VehicleSettings v;
  bind_numbers(vehicle, vehicle_spec(), &v);
  std::map<std::string, std::size_t> index;
  for (const BlockReader& r : readers(*vehicle.member("stages"), vehicle_stage_spec())) {
    VehicleStageSettings s;
    s.id = r.text("id");
    if (const auto [first, inserted] = index.emplace(s.id, index.size()); !inserted) {
      const Checked& id = *r.member("id");
      fail_semantic(id.place, fmt::format("vehicle.stages.{}.id", index.size() + 1),
                    id.written + fmt::format(" again (vehicle stage {} has it)", first->second + 1),
                    "a vehicle stage id no other vehicle stage has");
    }
    bind_numbers(r, vehicle_stage_spec(), &s);  // exactly one of isp and mass_flow, by the shape
    v.stages.push_back(std::move(s));
  }
  return v;
}

void bind_motion_plan(const BlockReader& stage, std::optional<VehicleSettings>& vehicle) {
  if (!vehicle) {
    for (std::string_view key : {"vehicle_stage", "drop"}) {
      if (const Checked* c = stage.member(key)) {
        fail_semantic(*c, c->written + " (the mission has no vehicle block)",
                      fmt::format("no {} without a vehicle block, which describes the stages it names", key));
      }
    }
    for (std::string_view key : {"duration", "initial_mass", "diameter"}) {
      if (stage.member(key)) continue;
      fail_key(stage, key, "nothing (the key is missing)",
               expected_text(*motion_spec().field(key)) + " (required without a vehicle block)");
    }
    return;
  }
  MotionStagePlan plan;
  if (const Checked* burns = stage.member("vehicle_stage")) plan.burns = vehicle_stage_named(*burns, *vehicle);
  if (const Checked* drops = stage.member("drop")) plan.drops = vehicle_stage_named(*drops, *vehicle);
  if (stage.member("duration")) plan.duration_s = stage.number("duration");
  vehicle->motion.push_back(plan);
}

void derive_vehicle_stages(MissionSettings& m, const BlockReader& root) {
  VehicleSettings& v = *m.vehicle;
  const BlockReader vr = root.block("vehicle");
  const std::vector<BlockReader> vehicle_stages = readers(*vr.member("stages"), vehicle_stage_spec());
  const std::vector<BlockReader> motion = readers(*root.member("stages"), motion_spec());
  check_vehicle_values(v, vr, vehicle_stages);
  for (std::size_t i = 0; i < motion.size(); ++i) {
    if (v.motion[i].duration_s) require_positive(motion[i], "duration", *v.motion[i].duration_s, Kind::time);
  }

  DerivedVehicle derived = derive_vehicle(v, m.stages);
  if (derived.problem) fail_problem(*derived.problem, motion, vehicle_stages);
  m.stages = std::move(derived.stages);
  check_derived_masses(m, vr);
  // What the file wrote describes the vehicle as written: a --set that changes the vehicle
  // (a payload, as the report's IMA adds one) moves the derived values away from it.
  if (overridden(*root.member("vehicle"))) return;
  check_ignition_masses(v, vehicle_stages);
  check_written_values(m.stages, motion);
}

std::optional<CapabilitySettings> bind_capability(const BlockReader& root, const MissionSettings& m) {
  const Checked* checked = root.member("capability");
  if (!checked) return std::nullopt;
  if (!m.vehicle) {
    fail_semantic(*checked, "a capability block without a vehicle block",
                  "a vehicle block: the capability search varies vehicle.payload");
  }
  const BlockReader r = root.block("capability");
  CapabilitySettings c;
  const auto& bracket = r.member("bracket")->items;  // two masses, by the shape
  c.lower_payload_kg = bracket.at(0).number;
  c.upper_payload_kg = bracket.at(1).number;
  if (!(c.lower_payload_kg >= 0.0)) fail_semantic(bracket[0], bracket[0].written, "a payload of 0 or more");
  if (!(c.upper_payload_kg > c.lower_payload_kg)) {
    fail_semantic(bracket[1], bracket[1].written + " (not above the first)",
                  "a payload above the first: the bracket is [one that reaches the goal, one that does not]");
  }
  for (const auto& condition : capability_conditions()) {
    if (r.member(condition.key)) {  // exactly one, by the shape
      c.condition = condition.condition;
      c.minimum = r.number(condition.key);
    }
  }
  c.tolerance_kg = r.number("tolerance");
  require_positive(r, "tolerance", c.tolerance_kg, Kind::mass);
  return c;
}

}  // namespace ascent::loader
