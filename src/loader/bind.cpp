// Binding: checked tree -> MissionSettings. The references between fields are resolved here (a
// target's vary and at name stages, expect.stages keys name stages) and the kinds that follow
// another field are checked (a guess has the kind of the value varied), because the schema can
// check neither; both fail as semantic errors at the value.
#include "loader/bind.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "loader/block_reader.h"
#include "loader/optimize_binding.h"
#include "loader/target_binding.h"
#include "loader/value_checks.h"
#include "loader/model_binding.h"
#include "loader/vehicle_binding.h"
#include "loader/yaml_scalar.h"

namespace ascent::loader {

namespace {

using units::Kind;

class Binder {
 public:
  explicit Binder(const Checked& mission) : root_(mission, mission_block()) {}

  MissionSettings bind(const std::string& source) {
    MissionSettings m;
    m.source = source;
    m.name = root_.text("name");
    m.description = root_.text("description");
    m.flight.model = value_named(flight_model_choices(), root_.block("flight").text("model"));
    m.environment = environment(root_.block("environment"), source);
    m.integrator = bind_integrator(root_.block("integrator"));
    m.launch = bind_launch(root_.block("launch"));
    if (root_.member("vehicle")) m.vehicle = bind_vehicle(root_.block("vehicle"));
    for (const Checked& stage : root_.member("stages")->items) m.stages.push_back(this->stage(stage, m));
    if (const Checked* targets = root_.member("targets")) {
      for (const Checked& target : targets->items) m.targets.push_back(this->target(target, m));
    }
    if (root_.member("launch_site")) m.launch_site = launch_site(root_.block("launch_site"));
    m.capability = bind_capability(root_, m);
    m.optimize = bind_optimize(root_, m, stage_lookup());
    if (root_.member("guidance")) m.guidance = guidance(root_.block("guidance"));
    if (const Checked* expect = root_.member("expect")) m.expect = this->expect(*expect, m);
    if (m.vehicle) derive_vehicle_stages(m, root_);  // the stages of motion's values, from the vehicle
    return m;
  }

 private:
  static EnvironmentSettings environment(const BlockReader& env, const std::string& source) {
    EnvironmentSettings e;
    bind_numbers(env, *mission_block().field("environment")->block, &e);
    bind_models(env, source, e);
    if (const Checked* wind = env.member("wind")) e.wind = std::make_shared<const WindSettings>(wind_rows(*wind));
    return e;
  }

  static WindSettings wind_rows(const Checked& wind) {
    WindSettings w;
    for (const Checked& row : wind.member("table")->items) {
      w.rows.push_back({row.items.at(0).number, row.items.at(1).number, row.items.at(2).number});
    }
    return w;
  }

  StageSettings stage(const Checked& checked, MissionSettings& m) {
    const BlockReader r(checked, *mission_block().field("stages")->block);
    StageSettings s;
    s.id = r.text("id");
    const auto [first, inserted] = stage_index_.emplace(s.id, stage_index_.size());
    if (!inserted) {
      // Named by position: the id no longer tells the two stages apart.
      const Checked& id = *r.member("id");
      fail_semantic(id.place, fmt::format("stages.{}.id", stage_index_.size() + 1),
                    id.written + fmt::format(" again (stage {} has it)", first->second + 1), "a stage id no other stage has");
    }
    bind_motion_plan(r, m.vehicle);  // the vehicle form's plan, or the raw form's required keys
    // duration, initial_mass and diameter are absent only in the vehicle form, which derives
    // them once every stage is bound.
    bind_numbers(r, *mission_block().field("stages")->block, &s);
    if (r.member("tilt")) bind_numbers(r.block("tilt"), *mission_block().field("stages")->block->field("tilt")->block, &s.tilt.emplace());
    if (const Checked* attitude = r.member("attitude")) {
      s.attitude = this->attitude(*attitude);
      s.attitude->stretch = r.block("attitude").boolean("stretch");
    }
    return s;
  }

  // The walker checked each node as a [time, angle] pair of quantities.
  static std::vector<AttitudeNode> nodes(const Checked* table) {
    std::vector<AttitudeNode> out;
    if (table == nullptr) return out;
    for (const Checked& node : table->items) out.push_back({node.items.at(0).number, node.items.at(1).number});
    return out;
  }

  static AttitudeSettings attitude(const Checked& checked) {
    AttitudeSettings a;
    a.pitch = nodes(checked.member("pitch"));
    a.heading = nodes(checked.member("heading"));
    return a;
  }

  std::string stage_ids() const {
    std::vector<std::pair<std::size_t, std::string>> ordered;
    for (const auto& [id, index] : stage_index_) ordered.emplace_back(index, id);
    std::sort(ordered.begin(), ordered.end());
    std::string out;
    for (const auto& [index, id] : ordered) out += (out.empty() ? "" : ", ") + id;
    return out;
  }

  // The index of stage `id`, which `reference` names (shown as `written`).
  std::size_t stage_named(const Checked& reference, const std::string& written, const std::string& id,
                          const std::string& what) const {
    const auto it = stage_index_.find(id);
    if (it == stage_index_.end()) fail_semantic(reference, written + " (no stage " + id + ")", what + ": one of " + stage_ids());
    return it->second;
  }

  StageNamed stage_lookup() const {
    return [this](const Checked& reference, const std::string& written, const std::string& id, const std::string& what) {
      return stage_named(reference, written, id, what);
    };
  }

  TargetSettings target(const Checked& checked, const MissionSettings& m) const {
    return bind_target(BlockReader(checked, *mission_block().field("targets")->block), m, stage_lookup());
  }

  GuidanceSettings guidance(const BlockReader& r) const {
    GuidanceSettings g;
    const BlockSpec& spec = *mission_block().field("guidance")->block;
    bind_numbers(r, spec, &g);
    bind_numbers(r.block("target"), *spec.field("target")->block, &g.target);
    g.law = value_named(guidance_law_choices(), r.text("law"));
    const Checked& from = *r.member("from");
    g.from = from.text;
    g.from_index = stage_named(from, from.written, from.text, "a stage id");
    return g;
  }

  // The azimuth is one angle, a list, or a range {from, to, step} expanded here.
  LaunchSiteSettings launch_site(const BlockReader& r) const {
    LaunchSiteSettings s;
    bind_numbers(r, *mission_block().field("launch_site")->block, &s);
    const Checked& azimuth = *r.member("azimuth");
    s.azimuths_rad.clear();  // bind_numbers wrote the one-azimuth form's number; the form decides below
    if (azimuth.type == Checked::Type::number) {
      s.azimuth_form = AzimuthForm::value;
      s.azimuths_rad = {azimuth.number};
    } else if (azimuth.type == Checked::Type::list) {
      s.azimuth_form = AzimuthForm::list;
      for (const Checked& a : azimuth.items) s.azimuths_rad.push_back(a.number);
    } else {
      const FieldSpec& field = *mission_block().field("launch_site")->block->field("azimuth");
      const BlockReader range(azimuth, *alternative_for(field, FieldType::block)->block);
      s.azimuth_form = AzimuthForm::range;
      s.azimuth_from_rad = range.number("from");
      s.azimuth_to_rad = range.number("to");
      s.azimuth_step_rad = range.number("step");
      const std::size_t n = azimuth_range_count(s.azimuth_from_rad, s.azimuth_to_rad, s.azimuth_step_rad);
      if (!(s.azimuth_step_rad > 0.0)) {
        fail_semantic(range.place_of("step"), range.path_of("step"), range.member("step")->written,
                      "an angle greater than 0");
      }
      if (n == 0) {
        fail_semantic(range.place_of("to"), range.path_of("to"), range.member("to")->written + " (before from)",
                      "an angle at or after from");
      }
      if (n > kMaxAzimuths) {
        fail_semantic(range.place_of("step"), range.path_of("step"), fmt::format("{} ({} azimuths)", range.member("step")->written, n),
                      fmt::format("a step giving at most {} azimuths", kMaxAzimuths));
      }
      for (std::size_t i = 0; i < n; ++i) s.azimuths_rad.push_back(s.azimuth_from_rad + static_cast<double>(i) * s.azimuth_step_rad);
    }
    if (azimuth.type == Checked::Type::list && s.azimuths_rad.size() > kMaxAzimuths) {
      fail_semantic(azimuth, fmt::format("{} azimuths", s.azimuths_rad.size()), fmt::format("at most {}", kMaxAzimuths));
    }
    if (const Checked* stage = r.member("rotation_stage")) {
      s.rotation_stage_index = stage_named(*stage, stage->written, stage->text, "a stage id");
    }
    return s;
  }
  static constexpr std::size_t kMaxAzimuths = 1000000;  // like a stage's intervals

  // A value the planar model leaves undefined (NaN) cannot be expected of a planar flight: refused
  // here (exit 2), where check would FAIL on the NaN (issue 23, item 9).
  template <class Keys>
  static void refuse_3d_only(const BlockReader& r, const Keys& keys, const MissionSettings& m) {
    if (m.flight.model == FlightModel::rotating_earth) return;
    std::string planar;
    for (const auto& k : keys) {
      if (!k.three_d_only) planar += (planar.empty() ? "" : ", ") + std::string(k.key);
    }
    for (const auto& k : keys) {
      if (k.three_d_only && r.member(k.key)) {
        fail_key(r, k.key, std::string(k.key) + " (a value of flight: rotating_earth only, undefined in a planar flight)",
                 "a value the planar model gives: " + planar + "; or flight: {model: rotating_earth}");
      }
    }
  }

  static ExpectedInjection expected_injection(const BlockReader& r, const MissionSettings& m) {
    refuse_3d_only(r, injection_keys(), m);
    ExpectedInjection e;
    for (const auto& k : injection_keys()) {
      // The kinds are fixed by the table and checked by the shape already.
      if (r.member(k.key)) e.*k.member = expected_value(r.block(k.key), std::nullopt, "");
    }
    if (r.member("orbit")) e.orbit = r.text("orbit");
    return e;
  }

  static ExpectedValue expected_value(const BlockReader& r, std::optional<Kind> kind, const std::string& like) {
    ExpectedValue v;
    const auto value = [&](const Checked& c) { return kind ? of_kind(c, *kind, like) : c.number; };
    v.value = value(*r.member("value"));
    if (const Checked* tol = r.member("tolerance")) v.tolerance = value(*tol);
    if (const Checked* rel = r.member("rel_tolerance")) v.rel_tolerance = rel->number;
    return v;
  }

  static ExpectedState expected_state(const BlockReader& r, const MissionSettings& m) {
    refuse_3d_only(r, state_keys(), m);
    ExpectedState state;
    for (const auto& k : state_keys()) {
      // The kinds are fixed by the table and checked by the shape already.
      if (r.member(k.key)) state.*k.member = expected_value(r.block(k.key), std::nullopt, "");
    }
    return state;
  }

  ExpectSettings expect(const Checked& checked, const MissionSettings& m) const {
    const BlockReader r(checked, *mission_block().field("expect")->block);
    ExpectSettings e;
    if (const Checked* targets = r.member("targets")) {
      if (targets->items.size() > m.targets.size()) {
        fail_semantic(*targets, fmt::format("{} expected targets", targets->items.size()),
                      fmt::format("at most {}, one per target", m.targets.size()));
      }
      const BlockSpec& spec = *mission_block().field("expect")->block->field("targets")->block;
      for (std::size_t i = 0; i < targets->items.size(); ++i) {
        e.targets.push_back(bind_expected_target(BlockReader(targets->items[i], spec), m.targets[i]));
      }
    }
    if (const Checked* injection = r.member("injection")) {
      if (!m.launch_site) {
        fail_semantic(*injection, "an expected injection without a launch_site",
                      "expect.injection only beside a launch_site block, which gives the injection");
      }
      e.injection = expected_injection(r.block("injection"), m);
    }
    if (r.member("final")) e.final = expected_state(r.block("final"), m);
    if (const Checked* stages = r.member("stages")) {
      const BlockSpec& spec = *mission_block().field("expect")->block->field("stages")->block;
      for (const auto& [id, state] : stages->members) {
        ExpectedStageState s;
        s.stage_index = stage_named(state, quote_for_message(id), id, "a stage id");
        s.state = expected_state(BlockReader(state, spec), m);
        e.stages.push_back(s);
      }
    }
    e.expect_failure = value_named(status_choices(), r.text("status"));
    e.reason_substring = r.text("reason");
    if (const Checked* reason = r.member("reason"); reason && !e.expect_failure) {
      fail_semantic(*reason, reason->written + " (with status ok)",
                    "a reason only beside status: failed (it is the substring a failure's reason must contain)");
    }
    if (const Checked* capability = r.member("capability")) {
      if (!m.capability) {
        fail_semantic(*capability, "an expected capability without a capability block",
                      "expect.capability only beside a capability block, which solves for it");
      }
      e.capability = expected_value(r.block("capability"), std::nullopt, "");  // a mass, by the table
    }
    return e;
  }

  BlockReader root_;
  std::map<std::string, std::size_t> stage_index_;
};

}  // namespace

MissionSettings bind_mission(const Checked& mission, const std::string& source) {
  return Binder(mission).bind(source);
}

}  // namespace ascent::loader
