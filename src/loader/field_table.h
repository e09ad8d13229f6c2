// The mission file's shape, declared once: every block, its keys, what each key takes, whether it
// is required or else its default, and a one-line description. The walker checks a file against
// it, mission_schema_json() prints it as JSON Schema, write_resolved_mission() writes in its
// order. To add a key, add it here (and where bind.cpp turns it into settings).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "loader/settings_access.h"
#include "base/goal_point.h"
#include "settings/mission_settings.h"
#include "units/quantity.h"

namespace ascent::loader {

enum class FieldType {
  quantity,       // a number of a kind (see KindFrom)
  quantity_list,  // exactly `count` such numbers; `count` 0: one or more
  integer,        // from `minimum` to `maximum`
  text,           // a string matching `pattern`, if any
  text_list,      // one or more such strings
  choice,         // one of `choices`
  block,          // a mapping described by `block`
  block_list,     // a list of such mappings
  block_map,      // a mapping from keys matching `pattern` to such mappings
  either,         // one of `alternatives` (same key), chosen by the value's shape: a scalar, a
                  // list or a mapping; at most one alternative of each shape
  boolean,        // true or false (YAML 1.2: not yes/no/on/off)
  model,          // one of `choices`, or a mapping whose `model` key names one of `variants`
  node_table,     // a list of `min_items` or more rows, each a list of one value per field of
                  // `block`: [time, angle] attitude nodes (the angle the one a path names), or
                  // [altitude, speed, from] wind rows (`rows_are_paths` false: no row is a path)
};

// Where a quantity's kind comes from. Most fields fix it; a target's guesses and tolerance (and
// the values expected of it) take the kind of the stage value it varies, its goal_tolerance that
// of its goal (or an optimize constraint's limit); an optimize variable's start and bounds that
// of the number its path names. The shape accepts any unit for those; binding checks the kind.
enum class KindFrom { fixed, varied_value, goal, path_value };

// The range a number must lie in, wherever it comes from (the file, --set, a target's trial, a
// sweep case, an optimiser): checked by loader/range_check.h, the one place that knows.
// `within`: from `lower` to `upper` (both excluded when `exclusive`), as `bound_words` say it.
enum class Bound { any, finite, non_negative, positive, within };

struct BlockSpec;

struct FieldSpec {
  std::string_view key;
  FieldType type = FieldType::quantity;
  std::string_view description;

  bool is_required = false;
  // The default when the key is absent: a number (SI), an integer or a text; or, when another
  // field decides it, only words (`default_words`, shown in the schema's description).
  std::optional<double> default_number;
  std::optional<std::int64_t> default_integer;
  std::optional<std::string_view> default_text;
  std::optional<bool> default_boolean;
  std::string_view default_words;

  units::Kind unit = units::Kind::dimensionless;  // quantity, quantity_list with KindFrom::fixed
  KindFrom kind_from = KindFrom::fixed;
  std::size_t count = 0;                          // quantity_list
  std::int64_t minimum = 0;                       // integer
  std::int64_t maximum = 0;
  std::string_view noun;                          // text, block_map keys: "a stage id"
  std::string pattern;                            // text, block_map keys: anchored ECMA 262 regex
  std::string pattern_words;                      // how messages show it; empty: the regex itself
  bool (*matches)(std::string_view) = nullptr;    // the same pattern, as the loader checks it
  std::size_t max_length = 0;                     // text; 0: no limit
  std::vector<std::string_view> excluded;         // text: values the pattern lets through but may not be
  std::vector<std::string_view> choices;          // choice
  std::size_t min_items = 0;                      // block_list, node_table
  const BlockSpec* block = nullptr;               // block, block_list, block_map
  std::vector<FieldSpec> alternatives;            // either
  // model: the mappings, each a block whose first field is `model`, a choice of its one name.
  std::vector<const BlockSpec*> variants;

  Bound bound = Bound::any;   // quantity
  double lower = 0.0, upper = 0.0;  // Bound::within
  bool exclusive = false;
  std::string_view bound_words;     // Bound::within: "a tolerance from 1e-14 to 1e-2"
  NumberAccess number;        // quantity, integer: the settings member it binds to (null: bound by hand)
  BlockAccess settings;       // block, block_list, node_table: the settings struct(s) its fields bind into
  // A key of the 3-D model: a planar mission's resolved file leaves it out while it holds its
  // default, so the files of planar missions read as they did before the 3-D model.
  bool three_d = false;
  // Left out of every mission's resolved file while it holds its default (the dispersion
  // scales), so the resolved files of missions without them read as before.
  bool omitted_at_default = false;
  // node_table: row N is the path PATH.N, naming its second value (attitude tables); false: the
  // table's rows are no paths (the wind table, scaled by environment.wind_scale instead).
  bool rows_are_paths = true;

  FieldSpec&& required() && {
    is_required = true;
    return std::move(*this);
  }
  FieldSpec&& defaults_to(double si) && {
    default_number = si;
    return std::move(*this);
  }
  FieldSpec&& defaults_to_integer(std::int64_t value) && {
    default_integer = value;
    return std::move(*this);
  }
  FieldSpec&& defaults_to_text(std::string_view value) && {
    default_text = value;
    return std::move(*this);
  }
  FieldSpec&& defaults_to_boolean(bool value) && {
    default_boolean = value;
    return std::move(*this);
  }
  FieldSpec&& of_3d() && {
    three_d = true;
    return std::move(*this);
  }
  FieldSpec&& omitted_while_default() && {
    omitted_at_default = true;
    return std::move(*this);
  }
  FieldSpec&& defaults_by(std::string_view words) && {
    default_words = words;
    return std::move(*this);
  }
  FieldSpec&& bounded(Bound b) && {
    bound = b;
    return std::move(*this);
  }
  FieldSpec&& within(double from, double to, bool excluding_ends, std::string_view words) && {
    bound = Bound::within;
    lower = from;
    upper = to;
    exclusive = excluding_ends;
    bound_words = words;
    return std::move(*this);
  }
  // The settings member this key binds to: a number, or for a block the struct of its fields.
  template <auto Member>
  FieldSpec&& binds() && {
    if constexpr (access_detail::binds_number<Member>()) {
      number = number_member<Member>();
    } else {
      settings = block_member<Member>();
    }
    return std::move(*this);
  }
};

struct BlockSpec {
  std::string_view name;    // its definition in the schema: "stage"
  std::string_view noun;    // in messages: "a stage of motion"
  std::string_view plural;  // in messages about lists of it: "stages of motion"
  std::string_view description;
  std::vector<FieldSpec> fields;
  std::vector<std::string_view> exactly_one_of;   // keys of which exactly one must be present
  std::vector<std::string_view> at_least_one_of;  // keys of which at least one must be present
  std::string_view named_by;  // in a list: the key whose value names the item in paths ("id")
  // Pairs of keys that may not both be present (targets and optimize): the walker refuses the
  // pair at the one written later, the schema with "not required".
  std::vector<std::pair<std::string_view, std::string_view>> never_together = {};
  // Appended to the message of an unknown key, where a slip has a likelier cause than a typo.
  std::string_view unknown_key_hint = {};
  // Why a never_together pair excludes itself, in the message that refuses it.
  std::string_view never_together_why = "each solves for the mission's values its own way";

  const FieldSpec* field(std::string_view key) const;
  bool has_required_field() const;
  std::string key_list() const;  // "id, duration, initial_mass, ..."
};

// A model field's mapping named `name` (by its `model` key), or null.
const BlockSpec* model_variant(const FieldSpec& field, std::string_view name);

// The root of a mission file.
const BlockSpec& mission_block();

// Names a stage id may not take, so a path's first part is never ambiguous: the mission's own
// keys and the sections the contract reserves (launch, launch_site, vehicle).
const std::vector<std::string_view>& section_names();

// The stage values a target may vary, as paths write them after "STAGE_ID.".
struct VariedField {
  std::string_view suffix;  // "duration", "tilt.amplitude", "attitude.pitch"
  StageField field;
  bool by_node = false;     // the suffix is followed by ".N", a node of a table counted from 1
};
const std::vector<VariedField>& varied_fields();
units::Kind varied_kind(StageField field);
std::string_view varied_suffix(StageField field);
// The suffix of a path to `parameter`: "tilt.amplitude", "attitude.pitch.3".
std::string varied_path_suffix(const StageParameter& parameter);
// The stage value a path's suffix after "STAGE_ID." names (its stage_index left 0), if any.
std::optional<StageParameter> varied_parameter_of(std::string_view suffix);

// The names a choice field takes, each with the settings value it binds to: the table's choices
// and binding both read these, so a name cannot be offered without meaning something.
template <class Value>
struct Choice {
  std::string_view name;
  Value value;
};
const std::vector<Choice<AtmosphereModel>>& atmosphere_choices();
const std::vector<Choice<GuidanceLaw>>& guidance_law_choices();
const std::vector<Choice<AerodynamicsModel>>& aerodynamics_choices();
const std::vector<Choice<IntegratorMethod>>& integrator_choices();
const std::vector<Choice<bool>>& status_choices();  // expect.status: true when a failure is expected
const std::vector<Choice<FlightModel>>& flight_model_choices();
// optimize's objectives other than a goal (the goal keys of goals() are the others), and methods.
const std::vector<Choice<ObjectiveKind>>& objective_choices();
const std::vector<Choice<OptimizeMethod>>& optimize_method_choices();

// A choice's value by its name (the walker lets only the table's names through), and back.
template <class Value>
Value value_named(const std::vector<Choice<Value>>& choices, std::string_view name) {
  for (const auto& c : choices) {
    if (c.name == name) return c.value;
  }
  throw std::logic_error("loader: " + std::string(name) + " is not a choice of the table");
}

template <class Value>
std::string_view name_of(const std::vector<Choice<Value>>& choices, Value value) {
  for (const auto& c : choices) {
    if (c.value == value) return c.name;
  }
  throw std::logic_error("loader: a settings value no choice names");
}

// A target's goal keys: the state at the end of its `at` stage they constrain.
// Where a goal can be measured: in both flight models, the inertial and orbit goals of the planar
// one from the post-hoc injection of `launch_site`; or in the 3-D model only.
enum class GoalScope { both, both_with_injection, three_d_only };

struct GoalSpec {
  std::string_view key;
  GoalKind goal;
  units::Kind unit;
  double default_tolerance;               // SI
  double (*of)(const GoalPoint& point);  // the goal quantity at the flown point, SI
  GoalScope scope = GoalScope::both;
  bool circular = false;  // an angle on a circle: residuals are wrapped to (-180 deg, 180 deg]
  // Read from point.injection: the trial computes the injection only for targets with such a goal.
  bool reads_injection = false;
};
const std::vector<GoalSpec>& goals();
const GoalSpec& goal_spec(GoalKind goal);

// The payload capability's condition keys: what each bounds from below at the final state.
struct CapabilityConditionSpec {
  std::string_view key;
  CapabilityCondition condition;
  units::Kind unit;
  std::string_view description;
};
const std::vector<CapabilityConditionSpec>& capability_conditions();

// optimize's flight limits: a maximum over the whole flight, as `events` reports it.
struct FlightLimitSpec {
  std::string_view key;
  FlightLimit limit;
  units::Kind unit;
  std::string_view description;
};
const std::vector<FlightLimitSpec>& flight_limits();
const FlightLimitSpec& flight_limit_spec(FlightLimit limit);
const CapabilityConditionSpec& capability_condition_spec(CapabilityCondition condition);

// The keys of a state that `expect.final` and `expect.stages.<id>` may check.
struct StateKeySpec {
  std::string_view key;
  units::Kind unit;
  std::optional<ExpectedValue> ExpectedState::*member;  // where binding puts it
  bool three_d_only = false;  // NaN in a planar flight: refused in a planar mission's expect
};
const std::vector<StateKeySpec>& state_keys();

// The keys `expect.injection` may check (the summary's `injection` keys without their unit
// suffix, as quantities), `orbit` aside.
struct InjectionKeySpec {
  std::string_view key;
  units::Kind unit;
  std::optional<ExpectedValue> ExpectedInjection::*member;  // where binding puts it
  bool three_d_only = false;  // NaN in the planar model's post-hoc injection: refused there
};
const std::vector<InjectionKeySpec>& injection_keys();
const std::vector<std::string_view>& orbit_names();  // closed, suborbital, escape

// How many points the azimuth range {from, to, step} has: floor((to - from)/step + 1e-9) + 1, the
// sweep's rule; 0 when step is not positive or to lies before from.
std::size_t azimuth_range_count(double from, double to, double step);
// The shape of a value an `either` field holds, to pick its alternative: scalar, list or mapping.
const FieldSpec* alternative_for(const FieldSpec& either, FieldType shape_of_value);

// What a field takes, for messages: "a time: a number in s or ...", "an integer from 1 to 1000000".
std::string expected_text(const FieldSpec& field);
// A table row's keys, "[altitude, speed, from]", and what each takes: "a length: ..., a speed:
// ... and an angle: ..." (node_table fields).
std::string row_keys(const BlockSpec& row);
std::string row_units(const BlockSpec& row);
// What a block takes: "a tilt window: a mapping with keys amplitude, start, duration".
std::string expected_text(const BlockSpec& block);

}  // namespace ascent::loader
