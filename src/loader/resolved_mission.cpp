// write_resolved_mission(): the settings back in the mission file's own terms, every default
// filled in, numbers in SI. The settings are first put back into a checked tree (the inverse of
// binding) and the tree is written in the field table's key order, so the keys and their order
// come from the table; loading the result gives the same settings (a unit test holds it to that).
#include <stdexcept>

#include "base/json_writer.h"
#include "loader/bind.h"
#include "loader/checked.h"
#include "loader/field_table.h"
#include "loader/load_mission.h"
#include "loader/resolved_tree.h"
#include "vehicle/derive_stages.h"

namespace ascent {

namespace {

using loader::BlockSpec;
using loader::Checked;
using loader::FieldSpec;
using loader::FieldType;

Checked number(double si) {
  Checked c;
  c.type = Checked::Type::number;
  c.number = si;
  return c;
}

Checked integer(std::int64_t value) {
  Checked c;
  c.type = Checked::Type::integer;
  c.integer = value;
  return c;
}

Checked text(std::string_view value) {
  Checked c;
  c.type = Checked::Type::text;
  c.text = std::string(value);
  return c;
}

Checked list(std::vector<Checked> items) {
  Checked c;
  c.type = Checked::Type::list;
  c.items = std::move(items);
  return c;
}

Checked block(std::vector<std::pair<std::string, Checked>> members) {
  Checked c;
  c.type = Checked::Type::block;
  c.members = std::move(members);
  return c;
}

// A 3-D key at its default, in a planar mission: left out, so planar files read as before.
// A dispersion or flown-vs-stated scale at its default, in any mission: left out likewise.
bool left_out(const FieldSpec& f, double value, bool planar) {
  return (f.omitted_at_default || (planar && f.three_d)) && f.default_number && value == *f.default_number;
}

// Every number the table binds in `block` (the settings struct of `spec`) that it has.
void add_numbers(Checked& c, const BlockSpec& spec, const void* block, bool planar = false) {
  for (const FieldSpec& f : spec.fields) {
    if (f.number.get == nullptr || !f.number.present(block)) continue;
    const double value = f.number.get(block);
    if (left_out(f, value, planar)) continue;
    c.members.emplace_back(f.key, f.type == FieldType::integer ? integer(static_cast<std::int64_t>(value)) : number(value));
  }
}

const BlockSpec& spec_of(std::string_view key) { return *loader::mission_block().field(key)->block; }

Checked expected_value(const ExpectedValue& v) {
  Checked c = block({{"value", number(v.value)}});
  if (v.tolerance) c.members.emplace_back("tolerance", number(*v.tolerance));
  if (v.rel_tolerance) c.members.emplace_back("rel_tolerance", number(*v.rel_tolerance));
  return c;
}

Checked expected_state(const ExpectedState& state) {
  Checked c = block({});
  for (const auto& k : loader::state_keys()) {
    if (const auto& v = state.*k.member) c.members.emplace_back(k.key, expected_value(*v));
  }
  return c;
}

Checked nodes(const std::vector<AttitudeNode>& table) {
  std::vector<Checked> items;
  for (const AttitudeNode& n : table) items.push_back(list({number(n.time_s), number(n.angle_rad)}));
  return list(std::move(items));
}

Checked boolean(bool value);

Checked attitude(const AttitudeSettings& a) {
  Checked c = block({{"pitch", nodes(a.pitch)}});
  if (!a.heading.empty()) c.members.emplace_back("heading", nodes(a.heading));
  if (a.stretch) c.members.emplace_back("stretch", boolean(true));
  return c;
}

Checked stage(const StageSettings& s) {
  Checked c = block({{"id", text(s.id)}});
  add_numbers(c, spec_of("stages"), &s);
  if (s.tilt) {
    Checked tilt = block({});
    add_numbers(tilt, *spec_of("stages").field("tilt")->block, &*s.tilt);
    c.members.emplace_back("tilt", std::move(tilt));
  }
  if (s.attitude) c.members.emplace_back("attitude", attitude(*s.attitude));
  return c;
}

// The secant form as it was written (one path, two guesses, one tolerance and goal tolerance);
// Newton's with lists and goal tolerances by goal key.
Checked target(const TargetSettings& t, const MissionSettings& m) {
  std::vector<Checked> paths, starts, tolerances;
  for (const TargetVariable& v : t.vary) {
    paths.push_back(text(m.stages.at(v.parameter.stage_index).id + "." + loader::varied_path_suffix(v.parameter)));
    starts.push_back(number(v.start));
    tolerances.push_back(number(v.tolerance));
  }
  const bool secant = t.method == TargetMethod::secant;
  Checked c = block({{"vary", secant ? paths.front() : list(std::move(paths))}});
  if (secant) {
    c.members.emplace_back("guesses", list({number(t.vary.front().start), number(t.second_guess)}));
  } else {
    c.members.emplace_back("start", list(std::move(starts)));
  }
  c.members.emplace_back("at", text(m.stages.at(t.at_stage_index).id));
  Checked goal_tolerances = block({});
  for (const TargetGoal& g : t.goals) {
    const std::string key(loader::goal_spec(g.kind).key);
    c.members.emplace_back(key, number(g.value));
    goal_tolerances.members.emplace_back(key, number(g.tolerance));
  }
  c.members.emplace_back("tolerance", secant ? tolerances.front() : list(std::move(tolerances)));
  c.members.emplace_back("max_iterations", integer(t.max_iterations));
  c.members.emplace_back("goal_tolerance", secant ? number(t.goals.front().tolerance) : std::move(goal_tolerances));
  return c;
}

// One value (secant) or lists of one per path (Newton's).
Checked expected_target(const ExpectedTarget& e, const TargetSettings& t) {
  if (t.method == TargetMethod::secant) return expected_value(e.values.front());
  std::vector<Checked> values, tolerances;
  for (const ExpectedValue& v : e.values) {
    values.push_back(number(v.value));
    if (v.tolerance) tolerances.push_back(number(*v.tolerance));
  }
  Checked c = block({{"value", list(std::move(values))}});
  if (!tolerances.empty()) c.members.emplace_back("tolerance", list(std::move(tolerances)));
  if (e.values.front().rel_tolerance) c.members.emplace_back("rel_tolerance", number(*e.values.front().rel_tolerance));
  return c;
}

Checked guidance(const GuidanceSettings& g) {
  Checked target = block({});
  add_numbers(target, *spec_of("guidance").field("target")->block, &g.target);
  Checked c = block({{"law", text(loader::name_of(loader::guidance_law_choices(), g.law))}, {"from", text(g.from)},
                     {"target", std::move(target)}});
  add_numbers(c, spec_of("guidance"), &g);
  return c;
}

// One azimuth is a number of the table (add_numbers writes it); a list or a range is written here.
Checked launch_site(const LaunchSiteSettings& s, const MissionSettings& m) {
  const bool planar = m.flight.model == FlightModel::planar;
  Checked c = block({});
  // rotating_earth flies the rotation: a rotation_stage there is an input error.
  if (planar) c.members.emplace_back("rotation_stage", text(m.stages.at(s.rotation_stage_index).id));
  add_numbers(c, spec_of("launch_site"), &s, planar);
  Checked azimuth;
  switch (s.azimuth_form) {
    case AzimuthForm::value: return c;
    case AzimuthForm::list: {
      std::vector<Checked> items;
      for (double a : s.azimuths_rad) items.push_back(number(a));
      azimuth = list(std::move(items));
      break;
    }
    case AzimuthForm::range:
      azimuth = block({{"from", number(s.azimuth_from_rad)}, {"to", number(s.azimuth_to_rad)}, {"step", number(s.azimuth_step_rad)}});
      break;
  }
  c.members.emplace_back("azimuth", std::move(azimuth));
  return c;
}

Checked expected_injection(const ExpectedInjection& e) {
  Checked c = block({});
  for (const auto& k : loader::injection_keys()) {
    if (const auto& v = e.*k.member) c.members.emplace_back(k.key, expected_value(*v));
  }
  if (e.orbit) c.members.emplace_back("orbit", text(*e.orbit));
  return c;
}

Checked expect(const ExpectSettings& e, const MissionSettings& m) {
  std::vector<Checked> targets;
  for (std::size_t i = 0; i < e.targets.size(); ++i) targets.push_back(expected_target(e.targets[i], m.targets.at(i)));
  Checked c = block({{"targets", list(std::move(targets))}});
  if (e.final) c.members.emplace_back("final", expected_state(*e.final));
  Checked stages = block({});
  for (const auto& s : e.stages) stages.members.emplace_back(m.stages.at(s.stage_index).id, expected_state(s.state));
  c.members.emplace_back("stages", std::move(stages));
  if (e.injection) c.members.emplace_back("injection", expected_injection(*e.injection));
  c.members.emplace_back("status", text(loader::name_of(loader::status_choices(), e.expect_failure)));
  if (e.expect_failure) c.members.emplace_back("reason", text(e.reason_substring));
  if (e.capability) c.members.emplace_back("capability", expected_value(*e.capability));
  return c;
}

// The vehicle as given, with the ignition masses it derives (Table 6's M0) written out.
Checked vehicle(const VehicleSettings& v) {
  std::vector<Checked> stages;
  for (std::size_t k = 0; k < v.stages.size(); ++k) {
    VehicleStageSettings s = v.stages[k];
    s.ignition_mass_kg = vehicle_ignition_mass_kg(v, k);  // written out, whether given or not
    Checked c = block({{"id", text(s.id)}});
    add_numbers(c, *spec_of("vehicle").field("stages")->block, &s);
    stages.push_back(std::move(c));
  }
  Checked c = block({{"stages", list(std::move(stages))}});
  add_numbers(c, spec_of("vehicle"), &v);
  return c;
}

// A stage of motion's use of the vehicle, beside the values derived from it.
void add_motion_plan(Checked& stage, const MotionStagePlan& plan, const VehicleSettings& v) {
  if (plan.burns) stage.members.emplace_back("vehicle_stage", text(v.stages.at(*plan.burns).id));
  if (plan.drops) stage.members.emplace_back("drop", text(v.stages.at(*plan.drops).id));
}

Checked capability(const CapabilitySettings& c) {
  return block({
      {"maximize", text("vehicle.payload")},
      {"bracket", list({number(c.lower_payload_kg), number(c.upper_payload_kg)})},
      {std::string(loader::capability_condition_spec(c.condition).key), number(c.minimum)},
      {"tolerance", number(c.tolerance_kg)},
  });
}

Checked boolean(bool value) {
  Checked c;
  c.type = Checked::Type::boolean;
  c.boolean = value;
  return c;
}

// environment.atmosphere: a plain name, or the mapping of a model with parameters.
Checked atmosphere(const EnvironmentSettings& env) {
  const std::string_view name = loader::name_of(loader::atmosphere_choices(), env.atmosphere);
  switch (env.atmosphere) {
    case AtmosphereModel::exponential:
      return block({{"model", text(name)},
                    {"density", number(env.exponential_atmosphere.density_kg_m3)},
                    {"scale_height", number(env.exponential_atmosphere.scale_height_m)}});
    case AtmosphereModel::table: return block({{"model", text(name)}, {"file", text(env.atmosphere_table_file)}});
    default: return text(name);
  }
}

Checked aerodynamics(const EnvironmentSettings& env) {
  const std::string_view name = loader::name_of(loader::aerodynamics_choices(), env.aerodynamics);
  switch (env.aerodynamics) {
    case AerodynamicsModel::constant:
      return block({{"model", text(name)},
                    {"drag_coefficient", number(env.constant_aerodynamics.drag_coefficient)},
                    {"lift_slope", number(env.constant_aerodynamics.lift_slope_per_rad)}});
    case AerodynamicsModel::table: return block({{"model", text(name)}, {"file", text(env.aerodynamics_table_file)}});
    default: return text(name);
  }
}

Checked integrator(const IntegratorSettings& s) {
  Checked c = block({{"method", text(loader::name_of(loader::integrator_choices(), s.method))},
                     {"split_at_events", boolean(s.split_at_events)}});
  add_numbers(c, spec_of("integrator"), &s);
  return c;
}

Checked launch(const LaunchSettings& s) {
  Checked c = block({});
  if (s.pitch_over) {
    Checked p = block({});
    add_numbers(p, *spec_of("launch").field("pitch_over")->block, &*s.pitch_over);
    c.members.emplace_back("pitch_over", std::move(p));
  }
  return c;
}

Checked environment(const EnvironmentSettings& env, bool planar) {
  Checked c = block({{"atmosphere", atmosphere(env)}, {"aerodynamics", aerodynamics(env)}});
  add_numbers(c, spec_of("environment"), &env, planar);
  if (env.wind) {
    std::vector<Checked> rows;
    for (const WindRow& row : env.wind->rows) {
      rows.push_back(list({number(row.altitude_m), number(row.speed_m_s), number(row.from_azimuth_rad)}));
    }
    c.members.emplace_back("wind", block({{"table", list(std::move(rows))}}));
  }
  return c;
}

Checked mission(const MissionSettings& m) {
  std::vector<Checked> stages;
  for (const auto& s : m.stages) stages.push_back(stage(s));
  if (m.vehicle) {
    for (std::size_t i = 0; i < stages.size(); ++i) add_motion_plan(stages[i], m.vehicle->motion.at(i), *m.vehicle);
  }
  std::vector<Checked> targets;
  for (const auto& t : m.targets) targets.push_back(target(t, m));
  const bool planar = m.flight.model == FlightModel::planar;
  Checked c = block({
      {"name", text(m.name)},
      {"description", text(m.description)},
      {"environment", environment(m.environment, planar)},
      {"integrator", integrator(m.integrator)},
      {"launch", launch(m.launch)},
      {"stages", list(std::move(stages))},
      {"targets", list(std::move(targets))},
  });
  if (!planar) c.members.emplace_back("flight", block({{"model", text(loader::name_of(loader::flight_model_choices(), m.flight.model))}}));
  if (m.launch_site) c.members.emplace_back("launch_site", launch_site(*m.launch_site, m));
  if (m.expect) c.members.emplace_back("expect", expect(*m.expect, m));
  if (m.vehicle) c.members.emplace_back("vehicle", vehicle(*m.vehicle));
  if (m.capability) c.members.emplace_back("capability", capability(*m.capability));
  if (m.guidance) c.members.emplace_back("guidance", guidance(*m.guidance));
  // Never an optimize block: the resolved mission flies the optimum (resolved_settings.h), and a
  // file with one would search again from it.
  return c;
}

void write_block(JsonWriter& out, const Checked& c, const BlockSpec& spec);

void write_value(JsonWriter& out, const Checked& c, const FieldSpec& field) {
  if (field.type == FieldType::either) {
    // The alternative of the value's shape (a list, a mapping or a scalar).
    const FieldType shape = c.type == Checked::Type::list    ? FieldType::quantity_list
                            : c.type == Checked::Type::block ? FieldType::block
                                                             : FieldType::quantity;
    const FieldSpec* alternative = loader::alternative_for(field, shape);
    if (alternative == nullptr) throw std::logic_error("resolved mission: " + std::string(field.key) + " of no shape it takes");
    write_value(out, c, *alternative);
    return;
  }
  switch (c.type) {
    case Checked::Type::number: out.value(c.number); return;
    case Checked::Type::integer: out.value(c.integer); return;
    case Checked::Type::text: out.value(c.text); return;
    case Checked::Type::boolean: out.value(c.boolean); return;
    case Checked::Type::list:
      out.begin_array();
      for (const auto& item : c.items) {
        if (field.type == FieldType::block_list) {
          write_block(out, item, *field.block);
        } else {
          write_value(out, item, field);
        }
      }
      out.end_array();
      return;
    case Checked::Type::block:
      if (field.type == FieldType::block_map) {
        out.begin_object();
        for (const auto& [key, value] : c.members) {
          out.key(key);
          write_block(out, value, *field.block);
        }
        out.end_object();
      } else if (field.type == FieldType::model) {
        write_block(out, c, *loader::model_variant(field, c.member("model")->text));
      } else {
        write_block(out, c, *field.block);
      }
      return;
  }
}

// In the table's order; a key the table lacks is a bug here, not something to drop silently.
void write_block(JsonWriter& out, const Checked& c, const BlockSpec& spec) {
  for (const auto& [key, value] : c.members) {
    if (spec.field(key) == nullptr) throw std::logic_error("resolved mission: " + std::string(spec.name) + " has no key " + key);
  }
  out.begin_object();
  for (const auto& field : spec.fields) {
    if (const Checked* value = c.member(field.key)) {
      out.key(field.key);
      write_value(out, *value, field);
    }
  }
  out.end_object();
}

}  // namespace

loader::Checked resolved_tree(const MissionSettings& m) { return mission(m); }

void write_resolved_mission(JsonWriter& out, const MissionSettings& m) {
  write_block(out, resolved_tree(m), loader::mission_block());
}

}  // namespace ascent
