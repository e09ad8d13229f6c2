// The table itself. Defaults are the report's (Appendix D and the RALLY 6 listing) where the
// contract says "the defaults are the report's"; limits are the contract's.
#include "loader/field_table.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace ascent::loader {

namespace {

using units::Kind;

// ---- field builders: the table below reads as a declaration ----

FieldSpec quantity(std::string_view key, Kind kind, std::string_view description) {
  FieldSpec f;
  f.key = key;
  f.type = FieldType::quantity;
  f.unit = kind;
  f.description = description;
  return f;
}

FieldSpec quantity_of(std::string_view key, KindFrom from, std::string_view description) {
  FieldSpec f = quantity(key, Kind::dimensionless, description);
  f.kind_from = from;
  return f;
}

FieldSpec integer(std::string_view key, std::int64_t minimum, std::int64_t maximum, std::string_view description) {
  FieldSpec f;
  f.key = key;
  f.type = FieldType::integer;
  f.minimum = minimum;
  f.maximum = maximum;
  f.description = description;
  return f;
}

FieldSpec text(std::string_view key, std::string_view noun, std::string_view description) {
  FieldSpec f;
  f.key = key;
  f.type = FieldType::text;
  f.noun = noun;
  f.description = description;
  return f;
}

template <class Value>
FieldSpec choice(std::string_view key, const std::vector<Choice<Value>>& choices, std::string_view description) {
  FieldSpec f;
  f.key = key;
  f.type = FieldType::choice;
  for (const auto& c : choices) f.choices.push_back(c.name);
  f.description = description;
  return f;
}

FieldSpec boolean(std::string_view key, std::string_view description) {
  FieldSpec f;
  f.key = key;
  f.type = FieldType::boolean;
  f.description = description;
  return f;
}

// The `model` key that opens a model's mapping: a choice of its one name.
FieldSpec model_key(std::string_view name) {
  FieldSpec f;
  f.key = "model";
  f.type = FieldType::choice;
  f.choices = {name};
  f.description = "Names the model; its parameters follow.";
  return std::move(f).required();
}

// A model: a plain name from `names` for a model without parameters, or a mapping (one of
// `variants`, told apart by their `model` key) for one with. `names` lists every model, so binding
// maps a variant's name to its enum the same way.
template <class Value>
FieldSpec model(std::string_view key, const std::vector<Choice<Value>>& names, std::vector<const BlockSpec*> variants,
                std::string_view description) {
  FieldSpec f;
  f.key = key;
  f.type = FieldType::model;
  f.description = description;
  f.variants = std::move(variants);
  for (const auto& c : names) {
    bool has_mapping = false;
    for (const BlockSpec* v : f.variants) has_mapping = has_mapping || v->fields.front().choices.front() == c.name;
    if (!has_mapping) f.choices.push_back(c.name);
  }
  return f;
}

FieldSpec block(std::string_view key, const BlockSpec& spec, std::string_view description) {
  FieldSpec f;
  f.key = key;
  f.type = FieldType::block;
  f.block = &spec;
  f.description = description;
  return f;
}

FieldSpec block_list(std::string_view key, const BlockSpec& spec, std::size_t min_items, std::string_view description) {
  FieldSpec f = block(key, spec, description);
  f.type = FieldType::block_list;
  f.min_items = min_items;
  return f;
}

// `count` 0: a list of one or more.
FieldSpec quantity_list_of(FieldSpec element, std::size_t count, std::string_view description) {
  element.type = FieldType::quantity_list;
  element.count = count;
  element.description = description;
  return element;
}

// The same key taking one of several shapes; the description is the field's, the alternatives'
// are shown in the schema.
FieldSpec either(std::string_view key, std::vector<FieldSpec> alternatives, std::string_view description) {
  FieldSpec f;
  f.key = key;
  f.type = FieldType::either;
  f.alternatives = std::move(alternatives);
  f.description = description;
  return f;
}

// ---- the patterns: each regex (for the schema) next to the matcher the loader uses ----

bool lower_or_digit(char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9'); }

// [a-z0-9][a-z0-9._-]*
bool is_name(std::string_view s) {
  if (s.empty() || !lower_or_digit(s.front())) return false;
  for (char c : s) {
    if (!lower_or_digit(c) && c != '.' && c != '_' && c != '-') return false;
  }
  return true;
}
constexpr std::string_view kNamePattern = "^[a-z0-9][a-z0-9._-]*$";

// [a-z][a-z0-9_]*
bool is_stage_id(std::string_view s) {
  if (s.empty() || !(s.front() >= 'a' && s.front() <= 'z')) return false;
  for (char c : s) {
    if (!lower_or_digit(c) && c != '_') return false;
  }
  return true;
}
constexpr std::string_view kStageIdPattern = "^[a-z][a-z0-9_]*$";

// STAGE_ID.SUFFIX with SUFFIX one of varied_fields() (a node's with its number).
bool is_vary_path(std::string_view s) {
  const auto dot = s.find('.');
  if (dot == std::string_view::npos || !is_stage_id(s.substr(0, dot))) return false;
  return varied_parameter_of(s.substr(dot + 1)).has_value();
}

std::string vary_pattern() {
  std::string alternatives;
  for (const auto& v : varied_fields()) {
    if (!alternatives.empty()) alternatives += '|';
    for (char c : v.suffix) {
      if (c == '.') alternatives += '\\';
      alternatives += c;
    }
    if (v.by_node) alternatives += "\\.[1-9][0-9]{0,8}";
  }
  return "^[a-z][a-z0-9_]*\\.(" + alternatives + ")$";
}

std::string vary_words() {
  std::string suffixes;
  for (const auto& v : varied_fields()) {
    if (!suffixes.empty()) suffixes += ", ";
    suffixes += v.suffix;
    if (v.by_node) suffixes += ".N";
  }
  return "STAGE_ID.FIELD with FIELD one of " + suffixes + " (N from 1)";
}

FieldSpec stage_reference(std::string_view key, std::string_view description) {
  FieldSpec f = text(key, "a stage id", description);
  f.pattern = std::string(kStageIdPattern);
  f.matches = is_stage_id;
  return f;
}

// A vehicle stage's id, as a stage of motion names it (the ids follow the stage-id pattern).
FieldSpec vehicle_reference(std::string_view key, std::string_view description) {
  FieldSpec f = stage_reference(key, description);
  f.noun = "a vehicle stage id";
  return f;
}

// ---- the blocks ----

const BlockSpec& tilt_block() {
  static const BlockSpec spec{
      "tilt", "a tilt window", "tilt windows",
      "Eq. (18): alpha(t) = C (t - t0) [1 - (t - t0)/td] for t0 < t <= t0 + td, else 0; the window lies inside its stage.",
      {
          quantity("amplitude", Kind::angular_rate, "C of Eq. (18).")
              .required()
              .bounded(Bound::finite)
              .binds<&TiltSettings::amplitude_rad_s>(),
          quantity("start", Kind::time, "t0, counted from the START OF THIS STAGE of motion, not from launch.")
              .required()
              .bounded(Bound::non_negative)
              .binds<&TiltSettings::start_s>(),
          quantity("duration", Kind::time, "td; start + duration must not exceed the stage's duration.")
              .required()
              .bounded(Bound::positive)
              .binds<&TiltSettings::duration_s>(),
      },
      {}, {}, {}};
  return spec;
}

const BlockSpec& attitude_node_block() {
  static const BlockSpec spec{
      "attitude_node", "an attitude node", "attitude nodes",
      "[time, angle]: the angle at this time of the stage.",
      {
          quantity("time", Kind::time, "The node's stage time, 0 or more; a table's times strictly increase.")
              .bounded(Bound::non_negative)
              .binds<&AttitudeNode::time_s>(),
          quantity("angle", Kind::angle, "The angle at that time, as written (no wrapping).")
              .bounded(Bound::finite)
              .binds<&AttitudeNode::angle_rad>(),
      },
      {}, {}, {}};
  return spec;
}

// Two or more [time, angle] nodes; the path of node N (from 1) names its angle.
FieldSpec node_table(std::string_view key, std::string_view description) {
  FieldSpec f;
  f.key = key;
  f.type = FieldType::node_table;
  f.block = &attitude_node_block();
  f.min_items = 2;
  f.description = description;
  return f;
}

const BlockSpec& wind_row_block() {
  static const BlockSpec spec{
      "wind_row", "a wind row", "wind rows",
      "[altitude, speed, from]: the wind at this altitude.",
      {
          quantity("altitude", Kind::length, "Geometric altitude; a table's altitudes strictly increase.")
              .bounded(Bound::finite),
          quantity("speed", Kind::speed, "The wind's speed, 0 or more.").bounded(Bound::non_negative),
          quantity("from", Kind::angle,
                   "The azimuth it blows from, north through east (the meteorological convention: 270 deg, a west "
                   "wind, blows toward the east); from -360 deg to 360 deg, linear between rows as written (no "
                   "wrapping).")
              .within(-2.0 * M_PI, 2.0 * M_PI, false, "an azimuth from -360 deg to 360 deg"),
      },
      {}, {}, {}};
  return spec;
}

const BlockSpec& wind_block() {
  static const BlockSpec spec = [] {
    FieldSpec table;
    table.key = "table";
    table.type = FieldType::node_table;
    table.block = &wind_row_block();
    table.min_items = 1;
    table.rows_are_paths = false;
    table.is_required = true;
    table.description =
        "[[altitude, speed, from], ...]: one or more rows, altitudes strictly increasing; speed and azimuth each "
        "linear in altitude between rows, the first row's below it, no wind above the last.";
    return BlockSpec{"wind", "a wind profile", "wind profiles",
                     "flight: rotating_earth only: a horizontal wind in the local east/north frame at the vehicle's "
                     "position; the air-relative velocity is then v_rel = v - omega x r - w.",
                     {std::move(table)},
                     {}, {}, {}};
  }();
  return spec;
}

const BlockSpec& attitude_block() {
  static const BlockSpec spec{
      "attitude", "an attitude program", "attitude programs",
      "flight: rotating_earth only, instead of tilt: the body axis's elevation above the local horizontal (pitch) and "
      "the azimuth of its horizontal part from north through east (heading), each linear in stage time between "
      "nodes and constant outside them. Node times are stage times (or, with stretch, fractions of the stage's "
      "duration); without stretch they do not move when duration varies, and nodes past the stage's end are unused.",
      {
          node_table("pitch", "[[time, angle], ...]: the elevation theta of the body axis; node N's angle is the path "
                              "STAGE_ID.attitude.pitch.N.")
              .required()
              .binds<&AttitudeSettings::pitch>(),
          node_table("heading", "[[time, angle], ...]: the azimuth beta of the body axis; node N's angle is the path "
                                "STAGE_ID.attitude.heading.N.")
              .defaults_by("the launch azimuth throughout")
              .binds<&AttitudeSettings::heading>(),
          boolean("stretch",
                  "true: the node times of both tables are fractions of the stage's duration, from 0 to 1 (plain "
                  "numbers), so the steering keeps its shape when the duration varies (an optimised burn).")
              .defaults_to_boolean(false),
      },
      {}, {}, {}};
  return spec;
}

const BlockSpec& stage_block() {
  static const BlockSpec spec = [] {
    FieldSpec id = stage_reference("id", "Names the stage in paths (burn1.tilt.amplitude); unique, not a section name.");
    id.excluded = section_names();
    return BlockSpec{
        "stage", "a stage of motion", "stages of motion",
        "One stage of motion (a burn or a coast), flown with its own RK4 mesh.",
        {
            std::move(id).required(),
            vehicle_reference("vehicle_stage",
                              "With a vehicle block: the vehicle stage this stage of motion burns; its initial mass, "
                              "mass flow, thrust, thrust ratio and diameter are derived from the vehicle. Absent: a "
                              "coast.")
                .defaults_by("a coast"),
            vehicle_reference("drop",
                              "With a vehicle block: at the start of this stage of motion, drop this vehicle stage and "
                              "any below it still attached, with their jettison masses (a burn drops the stages below "
                              "its own at ignition anyway).")
                .defaults_by("nothing dropped but at a burn's ignition"),
            quantity("duration", Kind::time,
                     "How long this stage of motion lasts. With a vehicle block a burn may leave it out: it then burns "
                     "the propellant left, M_p / mass flow.")
                .defaults_by("required, but for a burn of a vehicle stage")
                .bounded(Bound::positive)
                .binds<&StageSettings::duration_s>(),
            quantity("initial_mass", Kind::mass,
                     "Mass when this stage of motion begins: at most the mass the stage before it ends with (staging "
                     "drops mass, it never adds any; 1e-9 relative is forgiven for unit rounding). With a vehicle "
                     "block it is derived (payload, the stages attached, less the propellant burnt); if given, it must "
                     "agree.")
                .defaults_by("required without a vehicle block")
                .bounded(Bound::positive)
                .binds<&StageSettings::initial_mass_kg>(),
            quantity("mass_flow", Kind::mass_flow,
                     "Propellant mass flow; 0 for a coast. With a vehicle block: derived (if given, it must agree).")
                .defaults_to(0.0)
                .bounded(Bound::non_negative)
                .binds<&StageSettings::mass_flow_kg_s>(),
            quantity("vacuum_thrust", Kind::force,
                     "Thrust in vacuum; 0 for a coast. Thrust needs a mass flow above 0. With a vehicle block: derived "
                     "(if given, it must agree).")
                .defaults_to(0.0)
                .bounded(Bound::non_negative)
                .binds<&StageSettings::vacuum_thrust_n>(),
            quantity("thrust_ratio", Kind::dimensionless,
                     "Vacuum over sea-level thrust, x of Eq. (5). With a vehicle block: the burning stage's, for a "
                     "coast that of the stage last burnt (if given, it must agree).")
                .defaults_to(1.0)
                .bounded(Bound::positive)
                .binds<&StageSettings::thrust_ratio>(),
            quantity("diameter", Kind::length,
                     "Reference diameter d; the reference area is S = pi d^2 / 4. With a vehicle block: the lowest "
                     "vehicle stage's still attached, the top stage's once all are dropped (if given, it must agree).")
                .defaults_by("required without a vehicle block")
                .bounded(Bound::positive)
                .binds<&StageSettings::diameter_m>(),
            integer("intervals", 1, 1000000, "RK4 steps in this stage (h = duration / intervals).")
                .required()
                .binds<&StageSettings::intervals>(),
            block("tilt", tilt_block(), "The tilt program of Eq. (18); absent: alpha = 0 (a gravity turn).")
                .defaults_by("none (alpha = 0)")
                .binds<&StageSettings::tilt>(),
            block("attitude", attitude_block(), "flight: rotating_earth only: the body axis by tables of pitch and "
                                                "heading, instead of tilt.")
                .defaults_by("none (steered by tilt, or alpha = 0)")
                .binds<&StageSettings::attitude>(),
            quantity("thrust_scale", Kind::dimensionless,
                     "The flown thrust and mass flow over the stated (Isp unchanged): what a Monte Carlo disperses. "
                     "Nothing else, guidance included, is told; a derived burn burns its propellant at the flown "
                     "mass flow.")
                .defaults_to(1.0)
                .bounded(Bound::positive)
                .binds<&StageSettings::thrust_scale>()
                .omitted_while_default(),
            quantity("isp_scale", Kind::dimensionless,
                     "The flown Isp over the stated, at the same mass flow (the thrust with it). Nothing else, "
                     "guidance included, is told.")
                .defaults_to(1.0)
                .bounded(Bound::positive)
                .binds<&StageSettings::isp_scale>()
                .omitted_while_default(),
        },
        {}, {}, "id"};
  }();
  return spec;
}

// The vehicle form: Table 6's columns, one vehicle stage each, bottom to top.
const BlockSpec& vehicle_stage_block() {
  static const BlockSpec spec = [] {
    FieldSpec id = stage_reference("id", "Names the vehicle stage in paths (vehicle.first.isp) and in a stage of "
                                         "motion's vehicle_stage and drop; unique among the vehicle's stages.");
    id.noun = "a vehicle stage id";
    id.excluded = {"payload", "stages"};  // vehicle.payload must not name a stage
    return BlockSpec{
        "vehicle_stage", "a vehicle stage", "vehicle stages",
        "One stage of the vehicle (a rocket stage, not a stage of motion), as Table 6 of the report describes it.",
        {
            std::move(id).required(),
            quantity("ignition_mass", Kind::mass,
                     "M0, Table 6's ignition weight. A check only: it must equal stage_mass + jettison_mass + what the "
                     "stage carries (the next stage's ignition mass, or the payload). Not checked when --set changes "
                     "a value of the vehicle (a payload change moves every stage's mass, as the report's IMA does).")
                .defaults_by("not checked")
                .bounded(Bound::positive)
                .binds<&VehicleStageSettings::ignition_mass_kg>(),
            quantity("stage_mass", Kind::mass,
                     "M_s, Table 6's stage weight: the stage with its propellant, without what it carries.")
                .required()
                .bounded(Bound::positive)
                .binds<&VehicleStageSettings::stage_mass_kg>(),
            quantity("propellant_mass", Kind::mass, "M_p, burnt at the mass flow: TBD * SMD = M_p.")
                .required()
                .bounded(Bound::positive)
                .binds<&VehicleStageSettings::propellant_mass_kg>(),
            quantity("isp", Kind::time,
                     "Vacuum specific impulse; the mass flow is vacuum_thrust / (g0 isp), g0 = 9.80665 m/s^2 (the "
                     "report's SMD = T_vac / I_sp in lbf and lb/s).")
                .bounded(Bound::positive)
                .binds<&VehicleStageSettings::specific_impulse_s>(),
            quantity("mass_flow", Kind::mass_flow, "The propellant mass flow, given instead of isp.")
                .bounded(Bound::positive)
                .binds<&VehicleStageSettings::mass_flow_kg_s>(),
            quantity("vacuum_thrust", Kind::force, "T_vac, the thrust in vacuum.")
                .required()
                .bounded(Bound::positive)
                .binds<&VehicleStageSettings::vacuum_thrust_n>(),
            quantity("thrust_ratio", Kind::dimensionless,
                     "Vacuum over sea-level thrust, x of Eq. (5). At most one of thrust_ratio, isp_sea_level and "
                     "thrust_sea_level gives the sea-level performance.")
                .defaults_by("1 (no loss at sea level), unless isp_sea_level or thrust_sea_level gives it")
                .bounded(Bound::positive)
                .binds<&VehicleStageSettings::thrust_ratio>(),
            quantity("isp_sea_level", Kind::time,
                     "The specific impulse at sea level, instead of thrust_ratio: x = isp / isp_sea_level (the mass "
                     "flow is the same at every altitude, so the thrusts are in the ratio of the two).")
                .bounded(Bound::positive)
                .binds<&VehicleStageSettings::isp_sea_level_s>(),
            quantity("thrust_sea_level", Kind::force,
                     "The thrust at sea level, instead of thrust_ratio: x = vacuum_thrust / thrust_sea_level.")
                .bounded(Bound::positive)
                .binds<&VehicleStageSettings::thrust_sea_level_n>(),
            quantity("diameter", Kind::length,
                     "Reference diameter while this is the lowest stage attached (and, for the top stage, of the "
                     "payload alone).")
                .required()
                .bounded(Bound::positive)
                .binds<&VehicleStageSettings::diameter_m>(),
            quantity("jettison_mass", Kind::mass,
                     "Other mass dropped with this stage: an interstage, a fairing (Table 6's ignition weights add up "
                     "only with it: 400000 - 274000 - 120000 = 6000 lb).")
                .defaults_to(0.0)
                .bounded(Bound::non_negative)
                .binds<&VehicleStageSettings::jettison_mass_kg>(),
            quantity("thrust_scale", Kind::dimensionless,
                     "The flown thrust and mass flow over the stated, in every burn of this stage (Isp unchanged; "
                     "times a stage of motion's own). Guidance is not told; a derived burn burns its propellant at "
                     "the flown flow.")
                .defaults_to(1.0)
                .bounded(Bound::positive)
                .binds<&VehicleStageSettings::thrust_scale>()
                .omitted_while_default(),
            quantity("isp_scale", Kind::dimensionless,
                     "The flown Isp over the stated, at the same mass flow, in every burn of this stage (times a "
                     "stage of motion's own). Guidance is not told.")
                .defaults_to(1.0)
                .bounded(Bound::positive)
                .binds<&VehicleStageSettings::isp_scale>()
                .omitted_while_default(),
        },
        {"isp", "mass_flow"}, {}, "id",
        {{"thrust_ratio", "isp_sea_level"}, {"thrust_ratio", "thrust_sea_level"},
         {"isp_sea_level", "thrust_sea_level"}},
        {},
        "each gives the sea-level performance, x of Eq. (5), and a stage has one"};
  }();
  return spec;
}

const BlockSpec& vehicle_block() {
  static const BlockSpec spec{
      "vehicle", "the vehicle", "vehicles",
      "The vehicle described physically; the stages of motion name the vehicle stage they burn and are derived "
      "from it. A spent stage is dropped at the next burn's ignition, or by a stage of motion's drop.",
      {
          quantity("payload", Kind::mass,
                   "What the vehicle carries above its top stage, kept to the end; changing it moves every stage "
                   "of motion's mass (the report's IMA).")
              .required()
              .bounded(Bound::non_negative)
              .binds<&VehicleSettings::payload_kg>(),
          block_list("stages", vehicle_stage_block(), 1, "The vehicle's stages, bottom (first to burn) to top.")
              .required()
              .binds<&VehicleSettings::stages>(),
      },
      {}, {}, {}};
  return spec;
}

const BlockSpec& flight_block() {
  static const BlockSpec spec{
      "flight", "the flight model", "flight models",
      "Which equations fly the mission.",
      {
          choice("model", flight_model_choices(),
                 "planar: the report's Eq. (16)-(20) over a stationary Earth; rotating_earth: a point mass in three "
                 "dimensions over a rotating spherical Earth (needs a launch_site).")
              .defaults_to_text("planar"),
      },
      {}, {}, {}};
  return spec;
}

const BlockSpec& capability_block() {
  static const BlockSpec spec = [] {
    static const std::vector<Choice<bool>> maximized = {{"vehicle.payload", true}};
    FieldSpec bracket;
    bracket.key = "bracket";
    bracket.type = FieldType::quantity_list;
    bracket.unit = Kind::mass;
    bracket.count = 2;
    bracket.description = "Two payloads: one that reaches the goal and a larger one that does not.";
    std::vector<FieldSpec> fields = {
        choice("maximize", maximized, "The value maximized: the vehicle's payload.").required(),
        std::move(bracket).required(),
    };
    std::vector<std::string_view> condition_keys;
    for (const auto& c : capability_conditions()) {
      condition_keys.push_back(c.key);
      fields.push_back(quantity(c.key, c.unit, c.description));
    }
    fields.push_back(quantity("tolerance", Kind::mass, "Bisect until the bracket is at most this wide.").required());
    return BlockSpec{
        "capability", "the payload capability", "payload capabilities",
        "The largest payload for which every target still converges and the final state meets the condition: an "
        "outer bisection around the whole targeting. Needs a vehicle block.",
        std::move(fields), std::move(condition_keys), {}, {}};
  }();
  return spec;
}

// The parameterised models of environment.atmosphere and environment.aerodynamics.
const BlockSpec& exponential_atmosphere_block() {
  static const BlockSpec spec{
      "exponential_atmosphere", "an exponential atmosphere", "exponential atmospheres",
      "Isothermal: rho = density e^(-h/H), p = sea_level_pressure e^(-h/H), c = sqrt(1.4 p / rho).",
      {
          model_key("exponential"),
          quantity("density", Kind::density, "rho at h = 0.").required(),
          quantity("scale_height", Kind::length, "H, of density and pressure alike.").required(),
      },
      {}, {}, {}};
  return spec;
}

const BlockSpec& table_atmosphere_block() {
  static const BlockSpec spec{
      "table_atmosphere", "a tabulated atmosphere", "tabulated atmospheres",
      "A CSV file with the columns altitude_km, pressure_pa, density_kg_m3 (altitudes increasing): log p and "
      "log rho linear in altitude between rows, the first row's values below it, vacuum above the last.",
      {
          model_key("table"),
          text("file", "a file path", "The CSV file, relative to the mission file.").required(),
      },
      {}, {}, {}};
  return spec;
}

const BlockSpec& constant_aerodynamics_block() {
  static const BlockSpec spec{
      "constant_aerodynamics", "constant aerodynamics", "constant aerodynamics",
      "The same coefficients at every Mach number; no induced drag (C_DL = 0).",
      {
          model_key("constant"),
          quantity("drag_coefficient", Kind::dimensionless, "C_D0 of Eq. (7).").required(),
          quantity("lift_slope", Kind::dimensionless, "dC_L/dalpha of Eq. (8), per radian.").defaults_to(0.0),
      },
      {}, {}, {}};
  return spec;
}

const BlockSpec& table_aerodynamics_block() {
  static const BlockSpec spec{
      "table_aerodynamics", "tabulated aerodynamics", "tabulated aerodynamics",
      "A CSV file with the columns mach, cd0, cdl, lift_slope (Mach increasing; lift_slope per radian): each "
      "coefficient linear in Mach between rows, the end rows' values beyond them.",
      {
          model_key("table"),
          text("file", "a file path", "The CSV file, relative to the mission file.").required(),
      },
      {}, {}, {}};
  return spec;
}

const BlockSpec& environment_block() {
  static const BlockSpec spec{
      "environment", "the environment", "environments",
      "The Earth model; every default is the report's.",
      {
          quantity("gravitational_parameter", Kind::gravitational_parameter, "K of Eq. (1) and (2).")
              .defaults_to(3.986012e14)
              .bounded(Bound::positive)
              .binds<&EnvironmentSettings::gravitational_parameter_m3_s2>(),
          quantity("earth_radius", Kind::length, "R, the Earth's radius.")
              .defaults_to(6378145.0)
              .bounded(Bound::positive)
              .binds<&EnvironmentSettings::earth_radius_m>(),
          quantity("sea_level_pressure", Kind::pressure, "p(0) of Eq. (6), whatever the atmosphere model.")
              .defaults_to(101325.0)
              .bounded(Bound::positive)
              .binds<&EnvironmentSettings::sea_level_pressure_pa>(),
          quantity("rotation_rate", Kind::angular_rate,
                   "omega_E, the Earth's rotation: Eq. (25)-(26) after a planar flight, the rotating Earth of "
                   "flight: rotating_earth; 0 is allowed.")
              .defaults_to(7.292116e-5)
              .bounded(Bound::non_negative)
              .binds<&EnvironmentSettings::rotation_rate_rad_s>()
              .of_3d(),
          quantity("j2", Kind::dimensionless, "flight: rotating_earth: J2, the gravity field's oblateness term; 0: a "
                                              "spherical field.")
              .defaults_to(0.0)
              .bounded(Bound::non_negative)
              .binds<&EnvironmentSettings::j2>()
              .of_3d(),
          quantity("density_scale", Kind::dimensionless,
                   "Multiplies the density of the atmosphere model (its pressure and speed of sound unchanged), in "
                   "both flight models: a dispersion, e.g. --vary environment.density_scale=normal(1,0.05).")
              .defaults_to(1.0)
              .bounded(Bound::positive)
              .binds<&EnvironmentSettings::density_scale>()
              .omitted_while_default(),
          block("wind", wind_block(), "flight: rotating_earth only: the wind profile, {table: [[altitude, speed, "
                                      "from], ...]}; absent: no wind.")
              .of_3d(),
          quantity("wind_scale", Kind::dimensionless,
                   "Multiplies the wind table's speeds: a dispersion, e.g. --vary "
                   "environment.wind_scale=normal(1,0.2).")
              .defaults_to(1.0)
              .bounded(Bound::non_negative)
              .binds<&EnvironmentSettings::wind_scale>()
              .omitted_while_default(),
          model("atmosphere", atmosphere_choices(), {&exponential_atmosphere_block(), &table_atmosphere_block()},
                "rally6: Table 1 of the report; vacuum: no air; us1976: the U.S. Standard Atmosphere 1976 (0-86 km, "
                "isothermal above); or a mapping {model: exponential, density, scale_height} or {model: table, "
                "file}.")
              .defaults_to_text("rally6"),
          model("aerodynamics", aerodynamics_choices(), {&constant_aerodynamics_block(), &table_aerodynamics_block()},
                "rally6: Eq. (10) to (12); none: no aerodynamic force; or a mapping {model: constant, "
                "drag_coefficient, lift_slope} or {model: table, file}.")
              .defaults_to_text("rally6"),
      },
      {}, {}, {}};
  return spec;
}

const BlockSpec& integrator_block() {
  static const BlockSpec spec{
      "integrator", "the integrator", "integrators",
      "How the equations of motion are integrated.",
      {
          choice("method", integrator_choices(),
                 "rk4: the report's fixed mesh, one mesh per stage; dopri5: adaptive Dormand-Prince 5(4) with error "
                 "control, never stepping across a discontinuity.")
              .defaults_to_text("rk4"),
          boolean("split_at_events",
                  "rk4: end steps on every discontinuity of the right-hand side (tilt window edges, atmosphere layer "
                  "edges, Mach branch points), keeping the mesh's fourth order. dopri5 always does.")
              .defaults_to_boolean(false),
          quantity("tolerance", Kind::dimensionless,
                   "dopri5: the error allowed per step, relative and absolute (in m, m/s and rad), from 1e-14 to "
                   "1e-2.")
              .defaults_to(1e-10)
              // Below ~1e-14 the error estimate is rounding and the step size collapses; above 1e-2
              // the controller's asymptotics (and the event landing's margin) no longer hold.
              .within(1e-14, 1e-2, false, "a tolerance from 1e-14 to 1e-2")
              .binds<&IntegratorSettings::tolerance>(),
          quantity("output_step", Kind::time, "dopri5: trajectory rows every output_step from launch, from the dense "
                                              "output (with each stage's start and end).")
              .defaults_by("a row at every accepted step")
              .bounded(Bound::positive)
              .binds<&IntegratorSettings::output_step_s>(),
      },
      {}, {}, {}};
  return spec;
}

const BlockSpec& pitch_over_block() {
  static const BlockSpec spec{
      "pitch_over", "a pitch-over", "pitch-overs",
      "Vertical rise from launch, then at the given altitude or time the flight-path angle is set once to "
      "flight_path_angle: the classic gravity-turn start (alpha = 0 after it, unless a tilt window says otherwise).",
      {
          quantity("altitude", Kind::length, "Pitch over when the vertical rise reaches this altitude.")
              .bounded(Bound::positive)
              .binds<&PitchOverSettings::altitude_m>(),
          quantity("time", Kind::time, "Pitch over at this time from launch.")
              .bounded(Bound::positive)
              .binds<&PitchOverSettings::time_s>(),
          quantity("flight_path_angle", Kind::angle, "The flight-path angle set, between 0 and 90 deg.")
              .required()
              // Strictly below pi/2, so the kick ends the vertical rise (flight/pitch_over.h relies on it).
              .within(0.0, M_PI / 2.0, true, "an angle between 0 and 90 deg, both excluded")
              .binds<&PitchOverSettings::flight_path_angle_rad>(),
      },
      {"altitude", "time"}, {}, {}};
  return spec;
}

const BlockSpec& launch_block() {
  static const BlockSpec spec{
      "launch", "the launch", "launches",
      "How the flight starts: t = 0, v = 0, psi = pi/2, altitude and range 0, then optionally a pitch-over.",
      {
          block("pitch_over", pitch_over_block(), "The gravity-turn start.")
              .defaults_by("none: psi stays pi/2 until a tilt window turns the vehicle")
              .binds<&LaunchSettings::pitch_over>(),
      },
      {}, {}, {}};
  return spec;
}

// "1e-06 rad"; a dimensionless goal's (eccentricity) has no unit to name.
std::string default_tolerance_words(const GoalSpec& g) {
  const auto& units = units::info(g.unit).units;
  if (units.empty()) return fmt::format("{}", g.default_tolerance);
  return fmt::format("{} {}", g.default_tolerance, units.front().name);
}

// goal_tolerance for several goals: one per goal key, each of that goal's kind.
const BlockSpec& goal_tolerances_block() {
  static const BlockSpec spec = [] {
    std::vector<FieldSpec> fields;
    // The field table keeps string_views: the default's words must outlive it.
    static std::vector<std::string> default_words;
    default_words.reserve(goals().size());
    for (const auto& g : goals()) {
      default_words.push_back(default_tolerance_words(g));
      fields.push_back(quantity(g.key, g.unit, "How well this goal must hold.").defaults_by(default_words.back()));
    }
    return BlockSpec{"goal_tolerances", "goal tolerances", "goal tolerances",
                     "How well each goal must hold, by the goal's key; a goal not named takes its kind's default.",
                     std::move(fields), {}, {}, {}};
  }();
  return spec;
}

const BlockSpec& target_block() {
  static const BlockSpec spec = [] {
    FieldSpec one_path = text("vary", "a path to a stage value", "One stage value: the secant method, from `guesses`.");
    one_path.pattern = vary_pattern();
    one_path.pattern_words = vary_words();
    one_path.matches = is_vary_path;
    FieldSpec paths = one_path;
    paths.type = FieldType::text_list;
    paths.description = "Several stage values, one goal each: Newton's method, from `start`.";
    FieldSpec vary = either("vary", {std::move(one_path), std::move(paths)},
                            "The stage value to adjust (a path: the secant method), or the values (a list of paths: "
                            "Newton's method, as many goals as paths).");

    FieldSpec varied_value = quantity_of("value", KindFrom::varied_value, "");
    FieldSpec guesses = quantity_list_of(varied_value, 2,
                                         "With one path in `vary`: the two trial values that start the secant method, "
                                         "of the varied value's kind.");
    guesses.key = "guesses";
    FieldSpec start = quantity_list_of(varied_value, 0,
                                       "With a list in `vary`: the starting value of each, in its order, each of its "
                                       "path's kind.");
    start.key = "start";

    std::string tolerance_words;
    std::vector<std::string_view> goal_keys;
    std::vector<FieldSpec> fields = {
        std::move(vary).required(),
        std::move(guesses),
        std::move(start),
        stage_reference("at", "The goals hold at the END of this stage.").defaults_by("the last stage"),
    };
    for (const auto& g : goals()) {
      goal_keys.push_back(g.key);
      fields.push_back(quantity(g.key, g.unit, "A goal: this component of the state at the end of `at`."));
      if (!tolerance_words.empty()) tolerance_words += ", ";
      tolerance_words += default_tolerance_words(g) + " for " + std::string(g.key);
    }
    FieldSpec one_tolerance = quantity_of("tolerance", KindFrom::varied_value,
                                          "EPS: converged when |x_next - x| < tolerance; of the varied value's kind, "
                                          "SI if bare.");
    FieldSpec tolerances = quantity_list_of(one_tolerance, 0,
                                            "With a list in `vary`: one per path, in its order; converged when every "
                                            "step is below its tolerance.");
    fields.push_back(either("tolerance", {std::move(one_tolerance), std::move(tolerances)},
                            "The step that counts as converged, per varied value. Required: a sensible step depends "
                            "on the value's scale.")
                         .required());
    fields.push_back(
        integer("max_iterations", 1, 1000, "Secant updates after the two guesses, or Newton updates.").defaults_to_integer(50));
    static const std::string goal_tolerance_words = tolerance_words;
    fields.push_back(either("goal_tolerance",
                            {quantity_of("goal_tolerance", KindFrom::goal, "Of the goal's kind (one goal)."),
                             block("goal_tolerance", goal_tolerances_block(), "By goal key (one goal or several).")},
                            "The goals must then hold this well, or the target fails.")
                         .defaults_by(goal_tolerance_words));
    return BlockSpec{"target", "a target", "targets",
                     "One step of the self-correcting mode: vary one stage value (the secant method) or several "
                     "(Newton's method) until as many goals hold at the end of `at`.",
                     std::move(fields), {}, std::move(goal_keys), {}};
  }();
  return spec;
}

BlockSpec expected_value(std::string_view name, std::string_view noun, Kind kind, KindFrom from) {
  FieldSpec value = from == KindFrom::fixed ? quantity("value", kind, "The expected value.")
                                            : quantity_of("value", from, "The expected value, of the kind of its target's `vary`.");
  FieldSpec tolerance = from == KindFrom::fixed ? quantity("tolerance", kind, "Passes when |got - value| <= tolerance.")
                                                : quantity_of("tolerance", from, "Passes when |got - value| <= tolerance.");
  if (from == KindFrom::varied_value) {
    // A target that varies a list expects a list: one value (and tolerance) per path.
    FieldSpec values = quantity_list_of(value, 0, "For a target that varies a list: one per path, in its order.");
    value = either("value", {std::move(value), std::move(values)},
                   "The expected converged value: of the kind of the target's `vary`, a list for a list.");
    FieldSpec tolerances = quantity_list_of(tolerance, 0, "For a target that varies a list: one per path, in its order.");
    tolerance = either("tolerance", {std::move(tolerance), std::move(tolerances)},
                       "Passes when |got - value| <= tolerance; for a list, one or one per path.");
  }
  return BlockSpec{name, noun, "expected values",
                   "A value passes when |got - value| <= tolerance or <= rel_tolerance * |value|.",
                   {
                       std::move(value).required(),
                       std::move(tolerance),
                       quantity("rel_tolerance", Kind::dimensionless, "Passes when |got - value| <= rel_tolerance * |value|."),
                   },
                   {}, {"tolerance", "rel_tolerance"}, {}};
}

const BlockSpec& expected_value_block(Kind kind) {
  static const BlockSpec time = expected_value("expected_time", "an expected time", Kind::time, KindFrom::fixed);
  static const BlockSpec speed = expected_value("expected_speed", "an expected speed", Kind::speed, KindFrom::fixed);
  static const BlockSpec angle = expected_value("expected_angle", "an expected angle", Kind::angle, KindFrom::fixed);
  static const BlockSpec length = expected_value("expected_length", "an expected length", Kind::length, KindFrom::fixed);
  static const BlockSpec mass = expected_value("expected_mass", "an expected mass", Kind::mass, KindFrom::fixed);
  static const BlockSpec number = expected_value("expected_number", "an expected number", Kind::dimensionless, KindFrom::fixed);
  switch (kind) {
    case Kind::time: return time;
    case Kind::speed: return speed;
    case Kind::angle: return angle;
    case Kind::length: return length;
    case Kind::mass: return mass;
    case Kind::dimensionless: return number;
    default: throw std::logic_error("field table: no expected-value block for this kind");
  }
}

const BlockSpec& expected_state_block() {
  static const BlockSpec spec = [] {
    std::vector<FieldSpec> fields;
    for (const auto& k : state_keys()) {
      fields.push_back(block(k.key, expected_value_block(k.unit), "The expected value of this state component."));
    }
    return BlockSpec{"expected_state", "an expected state", "expected states",
                     "Any of the state's components, each compared with what the flight gives.", std::move(fields), {}, {},
                     {}};
  }();
  return spec;
}

const BlockSpec& expected_injection_block() {
  static const BlockSpec spec = [] {
    std::vector<FieldSpec> fields;
    for (const auto& k : injection_keys()) {
      fields.push_back(block(k.key, expected_value_block(k.unit), "The expected value of this injection quantity."));
    }
    FieldSpec orbit;
    orbit.key = "orbit";
    orbit.type = FieldType::choice;
    orbit.choices = orbit_names();
    orbit.description = "The expected kind of orbit: closed, suborbital (perigee below the surface) or escape.";
    fields.push_back(std::move(orbit));
    return BlockSpec{"expected_injection", "an expected injection", "expected injections",
                     "The summary's `injection` (the first launch azimuth), each key without its unit suffix.",
                     std::move(fields), {}, {}, {}};
  }();
  return spec;
}

const BlockSpec& expect_block() {
  static const BlockSpec expected_target =
      expected_value("expected_target", "an expected target value", Kind::dimensionless, KindFrom::varied_value);
  static const BlockSpec spec = [] {
    FieldSpec stages = block("stages", expected_state_block(), "The state expected at the end of each named stage.");
    stages.type = FieldType::block_map;
    stages.noun = "a stage id";
    stages.pattern = std::string(kStageIdPattern);
    stages.matches = is_stage_id;
    return BlockSpec{
        "expect", "the expected results", "expected results",
        "What `ascent check` compares with the solved mission.",
        {
            block_list("targets", expected_target, 0, "targets[i] is the converged value expected of targets[i]."),
            block("final", expected_state_block(), "The state expected at the end of the last stage."),
            std::move(stages),
            block("injection", expected_injection_block(), "The injection expected (needs a launch_site)."),
            choice("status", status_choices(), "failed: the mission is expected to fail.").defaults_to_text("ok"),
            text("reason", "a string", "With status: failed, a substring the failure's reason must contain.")
                .defaults_to_text(""),
            block("capability", expected_value_block(Kind::mass), "The payload capability expected."),
        },
        {}, {}, {}};
  }();
  return spec;
}

// ---- optimize: the objective, the bounded variables and the constraints ----

// A.B.C...: the shape of a number path (number_paths.h); which paths a mission has, binding knows.
bool is_number_path(std::string_view s) {
  const auto dot = s.find('.');
  if (dot == std::string_view::npos || !is_stage_id(s.substr(0, dot))) return false;
  std::size_t part = 0;
  for (std::size_t i = dot + 1; i <= s.size(); ++i) {
    if (i == s.size() || s[i] == '.') {
      if (part == 0) return false;
      part = 0;
    } else if (lower_or_digit(s[i]) || s[i] == '_') {
      ++part;
    } else {
      return false;
    }
  }
  return true;
}
constexpr std::string_view kNumberPathPattern = "^[a-z][a-z0-9_]*(\\.[a-z0-9_]+)+$";

const BlockSpec& optimize_variable_block() {
  static const BlockSpec spec = [] {
    FieldSpec path = text("path", "a path to a number of the mission",
                          "The number varied: any number path (burn1.duration, burn1.tilt.amplitude, "
                          "burn1.attitude.pitch.2, vehicle.payload, launch_site.azimuth, ...), but an integer, a "
                          "value the vehicle form derives, or a check (ignition_mass).");
    path.pattern = std::string(kNumberPathPattern);
    path.pattern_words = "SECTION.FIELD..., a path as --set and --vary take it";
    path.matches = is_number_path;
    return BlockSpec{
        "optimize_variable", "a decision variable", "decision variables",
        "A number the optimiser adjusts, from start, within [min, max]; each of the kind of its path's number.",
        {
            std::move(path).required(),
            quantity_of("start", KindFrom::path_value, "Where the search starts, from min to max.").required(),
            quantity_of("min", KindFrom::path_value, "The smallest value allowed, below max and within the "
                                                     "number's own range.")
                .required(),
            quantity_of("max", KindFrom::path_value, "The largest value allowed, above min and within the "
                                                     "number's own range.")
                .required(),
        },
        {}, {}, {}};
  }();
  return spec;
}

BlockSpec goal_bounds(std::string_view name, std::string_view noun, Kind kind) {
  return BlockSpec{name, noun, "goal bounds",
                   "Bounded: min <= the goal <= max; either may be left out, not both.",
                   {
                       quantity("min", kind, "The smallest value the goal may take."),
                       quantity("max", kind, "The largest value the goal may take, at least min."),
                   },
                   {}, {"min", "max"}, {}};
}

// One bounds block per kind of goal, so the schema checks the units of min and max.
const BlockSpec& goal_bounds_block(Kind kind) {
  static const BlockSpec angle = goal_bounds("angle_bounds", "bounds on an angle", Kind::angle);
  static const BlockSpec length = goal_bounds("length_bounds", "bounds on a length", Kind::length);
  static const BlockSpec speed = goal_bounds("speed_bounds", "bounds on a speed", Kind::speed);
  static const BlockSpec mass = goal_bounds("mass_bounds", "bounds on a mass", Kind::mass);
  static const BlockSpec number = goal_bounds("number_bounds", "bounds on a number", Kind::dimensionless);
  switch (kind) {
    case Kind::angle: return angle;
    case Kind::length: return length;
    case Kind::speed: return speed;
    case Kind::mass: return mass;
    case Kind::dimensionless: return number;
    default: throw std::logic_error("field table: no bounds block for this kind of goal");
  }
}

const BlockSpec& optimize_constraint_block() {
  static const BlockSpec spec = [] {
    std::vector<FieldSpec> fields = {
        stage_reference("at", "A goal's constraint holds at the END of this stage (not with a flight limit).")
            .defaults_by("the last stage"),
    };
    std::vector<std::string_view> keys;
    for (const auto& g : goals()) {
      keys.push_back(g.key);
      fields.push_back(either(g.key,
                              {quantity(g.key, g.unit, "Equal: the goal at the end of `at` is this value."),
                               block(g.key, goal_bounds_block(g.unit), "Bounded: {min, max}, either left out.")},
                              "A goal at the end of `at`: a value (equal) or {min, max} (bounded)."));
    }
    for (const auto& l : flight_limits()) {
      keys.push_back(l.key);
      fields.push_back(quantity(l.key, l.unit, l.description));
    }
    fields.push_back(quantity_of("tolerance", KindFrom::goal,
                                 "How far outside the constraint the result may lie, of the goal's (or the limit's) "
                                 "kind, greater than 0.")
                         .defaults_by("the goal's default goal_tolerance, or 1e-6 of a limit"));
    return BlockSpec{"optimize_constraint", "a constraint", "constraints",
                     "One goal at the end of `at`, equal or bounded, or one flight limit.", std::move(fields),
                     std::move(keys), {}, {}, {},
                     "(a bounded goal is written GOAL: {min: ..., max: ...}, an equal one GOAL: value)"};
  }();
  return spec;
}

const BlockSpec& optimize_block() {
  static const BlockSpec spec = [] {
    FieldSpec maximize = choice("maximize", objective_choices(),
                                "The objective, maximised: final_mass, final_time, payload (the vehicle form, with "
                                "vehicle.payload among the variables) or a goal key, at the end of `at`.");
    // payload is offered to minimize too, so that binding can say why it is only maximised.
    FieldSpec minimize = choice("minimize", objective_choices(),
                                "The objective, minimised: final_mass, final_time or a goal key, at the end of `at` "
                                "(payload is only maximised).");
    for (const auto& g : goals()) {
      maximize.choices.push_back(g.key);
      minimize.choices.push_back(g.key);
    }
    return BlockSpec{
        "optimize", "the optimisation", "optimisations",
        "Optimal ascent: the largest (or smallest) objective over bounded values of the mission, the constraints "
        "met. Not with targets or capability.",
        {
            std::move(maximize),
            std::move(minimize),
            stage_reference("at", "With a goal as the objective: the goal at the END of this stage.")
                .defaults_by("the last stage"),
            block_list("vary", optimize_variable_block(), 1, "The decision variables, each path once.").required(),
            block_list("constraints", optimize_constraint_block(), 0, "What the result must meet.")
                .defaults_by("none"),
            choice("method", optimize_method_choices(), "slsqp: NLopt's SLSQP; ipopt: IPOPT.")
                .defaults_to_text("slsqp"),
            quantity("tolerance", Kind::dimensionless,
                     "Relative on the objective: converged when a step changes it by less; greater than 0, at most "
                     "1e-2.")
                .defaults_to(1e-9),
            integer("max_evaluations", 1, 10000000, "At most this many flights, the finite differences' included.")
                .defaults_to_integer(20000),
        },
        {"maximize", "minimize"}, {}, {}};
  }();
  return spec;
}

const BlockSpec& azimuth_range_block() {
  static const BlockSpec spec{
      "azimuth_range", "an azimuth range", "azimuth ranges",
      "Launch azimuths from + i step up to to: n = floor((to - from)/step + 1e-9) + 1 points.",
      {
          quantity("from", Kind::angle, "The first launch azimuth.").required(),
          quantity("to", Kind::angle, "The last launch azimuth, if the steps reach it.").required(),
          quantity("step", Kind::angle, "The spacing, greater than 0.").required(),
      },
      {}, {}, {}};
  return spec;
}

const BlockSpec& launch_site_block() {
  static const BlockSpec spec = [] {
    FieldSpec one = quantity("azimuth", Kind::angle, "One launch azimuth.");
    FieldSpec list = quantity_list_of(one, 0, "Several launch azimuths, in order.");
    FieldSpec range = block("azimuth", azimuth_range_block(), "A range of launch azimuths.");
    FieldSpec azimuth = either("azimuth", {std::move(one), std::move(list), std::move(range)},
                               "a0, the launch azimuth from north through east: one, a list, or a range {from, to, "
                               "step}; the first is the summary's `injection`, every one a row of "
                               "injection-table.csv. flight: rotating_earth flies one.");
    // One azimuth is a number of the mission (launch_site.azimuth, for --set and --vary); a list
    // or a range is not.
    azimuth.unit = Kind::angle;
    azimuth.number.get = [](const void* b) { return static_cast<const LaunchSiteSettings*>(b)->azimuths_rad.front(); };
    azimuth.number.set = [](void* b, double v) {
      auto* site = static_cast<LaunchSiteSettings*>(b);
      if (site->azimuth_form == AzimuthForm::value) site->azimuths_rad.assign(1, v);
    };
    azimuth.number.present = [](const void* b) {
      const auto* site = static_cast<const LaunchSiteSettings*>(b);
      return site->azimuth_form == AzimuthForm::value && site->azimuths_rad.size() == 1;
    };
    return BlockSpec{
        "launch_site", "a launch site", "launch sites",
        "Where the flight starts on the rotating Earth: the final state corrected for the rotation (Eq. 25-26) and "
        "the orbit it enters, in the summary's `injection` and injection-table.csv.",
        {
            quantity("latitude", Kind::angle, "L0, the launch latitude (geocentric), -90 deg to 90 deg; with "
                                              "flight: rotating_earth strictly between.")
                .required()
                // 1e-15 forgives the rounding of 90 deg to radians.
                .within(-M_PI / 2 * (1 + 1e-15), M_PI / 2 * (1 + 1e-15), false, "a latitude from -90 deg to 90 deg")
                .binds<&LaunchSiteSettings::latitude_rad>(),
            quantity("longitude", Kind::angle, "flight: rotating_earth: the pad's longitude, east positive, -180 deg "
                                               "to 180 deg.")
                .defaults_to(0.0)
                .within(-M_PI * (1 + 1e-15), M_PI * (1 + 1e-15), false, "a longitude from -180 deg to 180 deg")
                .binds<&LaunchSiteSettings::longitude_rad>()
                .of_3d(),
            std::move(azimuth).required(),
            stage_reference("rotation_stage", "Planar flight only: y1 of Eq. (25) is the altitude at the END of this "
                                              "stage (flight: rotating_earth flies the rotation instead).")
                .defaults_by("the first stage"),
        },
        {}, {}, {}};
  }();
  return spec;
}

const BlockSpec& guidance_target_block() {
  static const BlockSpec spec{
      "guidance_target", "a guidance target", "guidance targets",
      "The orbit at cutoff, inserted at its perigee.",
      {
          quantity("perigee_altitude", Kind::length, "Perigee altitude above R; at least 100 km, at most apogee.")
              .required()
              .bounded(Bound::positive)
              .binds<&GuidanceTargetSettings::perigee_altitude_m>(),
          quantity("apogee_altitude", Kind::length, "Apogee altitude above R.")
              .required()
              .bounded(Bound::positive)
              .binds<&GuidanceTargetSettings::apogee_altitude_m>(),
          quantity("inclination", Kind::angle,
                   "The target plane's inclination, from |launch latitude| to 180 deg - |launch latitude|: the plane "
                   "of that inclination through the vehicle's position at guidance start whose heading there is "
                   "nearer the vehicle's inertial heading.")
              .defaults_by("the plane of the inertial velocity at guidance start")
              .binds<&GuidanceTargetSettings::inclination_rad>(),
      },
      {}, {}, {}};
  return spec;
}

const BlockSpec& guidance_block() {
  static const BlockSpec spec{
      "guidance", "the guidance", "guidance blocks",
      "Closed-loop guidance of the burns from `from` on (flight: rotating_earth only): the steering recomputed each "
      "cycle from the exact state and the sensed acceleration, cutoff when the time to go reaches zero.",
      {
          choice("law", guidance_law_choices(), "upfg: Unified Powered Flight Guidance (the Space Shuttle's).")
              .required(),
          stage_reference("from", "The first burn guided: that stage of motion and every later burn, without a coast "
                                  "between; not the first stage of motion.")
              .required(),
          block("target", guidance_target_block(), "The orbit at cutoff.")
              .required()
              .binds<&GuidanceSettings::target>(),
          quantity("cycle", Kind::time, "How often the steering is recomputed.")
              .defaults_to(1.0)
              .bounded(Bound::positive)
              .binds<&GuidanceSettings::cycle_s>(),
      },
      {}, {}, {}};
  return spec;
}

}  // namespace

const std::vector<Choice<GuidanceLaw>>& guidance_law_choices() {
  static const std::vector<Choice<GuidanceLaw>> choices = {{"upfg", GuidanceLaw::upfg}};
  return choices;
}

const BlockSpec& mission_block() {
  static const BlockSpec spec = [] {
    FieldSpec name = text("name", "a name", "Names the mission and its default output folder out/<name>.");
    name.pattern = std::string(kNamePattern);
    name.matches = is_name;
    name.max_length = 128;  // a folder name, with room for the temporary sibling of atomic writes
    return BlockSpec{
        "mission", "a mission", "missions",
        "An ascent mission (the RALLY 6 rocket-ascent program): the vehicle's stages of motion, the environment, "
        "the targets to converge and what to expect.",
        {
            std::move(name).required(),
            text("description", "a string", "Free text.").defaults_to_text(""),
            block("flight", flight_block(), "The flight model.")
                .defaults_by("planar")
                .binds<&MissionSettings::flight>()
                .of_3d(),
            block("environment", environment_block(), "The Earth model.")
                .defaults_by("the report's")
                .binds<&MissionSettings::environment>(),
            block("integrator", integrator_block(), "The integration method.")
                .defaults_by("rk4")
                .binds<&MissionSettings::integrator>(),
            block("launch", launch_block(), "How the flight starts.")
                .defaults_by("the report's vertical start")
                .binds<&MissionSettings::launch>(),
            block("vehicle", vehicle_block(), "The vehicle described physically (Table 6); the stages of motion "
                                              "are then derived from it.")
                .defaults_by("none: the stages of motion give their masses, flows and thrusts")
                .binds<&MissionSettings::vehicle>(),
            block_list("stages", stage_block(), 1, "The stages of motion, in flight order.")
                .required()
                .binds<&MissionSettings::stages>(),
            block_list("targets", target_block(), 0, "The self-correcting mode's targets, solved in order.")
                .defaults_by("none"),
            block("launch_site", launch_site_block(), "The launch site on the rotating Earth (Eq. 25-26).")
                .defaults_by("none (no injection)")
                .binds<&MissionSettings::launch_site>(),
            block("capability", capability_block(), "Solve for the largest payload that still reaches a goal.")
                .defaults_by("none"),
            block("optimize", optimize_block(), "Optimal ascent: the best objective over bounded values, the "
                                                "constraints met (instead of targets).")
                .defaults_by("none"),
            block("guidance", guidance_block(), "Closed-loop guidance of the upper burns (flight: rotating_earth).")
                .defaults_by("none: every stage steered open-loop")
                .binds<&MissionSettings::guidance>(),
            block("expect", expect_block(), "What `ascent check` compares.").defaults_by("nothing is checked"),
        },
        {}, {}, {},
        // The optimiser varies what a target or the capability search would solve for.
        {{"targets", "optimize"}, {"capability", "optimize"}}};
  }();
  return spec;
}

const std::vector<std::string_view>& section_names() {
  static const std::vector<std::string_view> names = {"name",    "description", "flight",      "environment",
                                                      "integrator", "stages",    "targets",     "expect",
                                                      "launch",  "launch_site", "vehicle",     "capability",
                                                      "optimize", "guidance"};
  return names;
}

const std::vector<Choice<AtmosphereModel>>& atmosphere_choices() {
  static const std::vector<Choice<AtmosphereModel>> choices = {
      {"rally6", AtmosphereModel::rally6},           {"vacuum", AtmosphereModel::vacuum},
      {"us1976", AtmosphereModel::us1976},           {"exponential", AtmosphereModel::exponential},
      {"table", AtmosphereModel::table}};
  return choices;
}

const std::vector<Choice<AerodynamicsModel>>& aerodynamics_choices() {
  static const std::vector<Choice<AerodynamicsModel>> choices = {{"rally6", AerodynamicsModel::rally6},
                                                                 {"none", AerodynamicsModel::none},
                                                                 {"constant", AerodynamicsModel::constant},
                                                                 {"table", AerodynamicsModel::table}};
  return choices;
}

const std::vector<Choice<IntegratorMethod>>& integrator_choices() {
  static const std::vector<Choice<IntegratorMethod>> choices = {{"rk4", IntegratorMethod::rk4},
                                                                {"dopri5", IntegratorMethod::dopri5}};
  return choices;
}

const std::vector<Choice<bool>>& status_choices() {
  static const std::vector<Choice<bool>> choices = {{"ok", false}, {"failed", true}};
  return choices;
}

const std::vector<Choice<FlightModel>>& flight_model_choices() {
  static const std::vector<Choice<FlightModel>> choices = {{"planar", FlightModel::planar},
                                                           {"rotating_earth", FlightModel::rotating_earth}};
  return choices;
}

const std::vector<Choice<ObjectiveKind>>& objective_choices() {
  static const std::vector<Choice<ObjectiveKind>> choices = {{"final_mass", ObjectiveKind::final_mass},
                                                             {"final_time", ObjectiveKind::final_time},
                                                             {"payload", ObjectiveKind::payload}};
  return choices;
}

const std::vector<Choice<OptimizeMethod>>& optimize_method_choices() {
  static const std::vector<Choice<OptimizeMethod>> choices = {{"slsqp", OptimizeMethod::slsqp},
                                                              {"ipopt", OptimizeMethod::ipopt}};
  return choices;
}

const std::vector<VariedField>& varied_fields() {
  static const std::vector<VariedField> fields = {
      {"duration", StageField::duration},
      {"initial_mass", StageField::initial_mass},
      {"mass_flow", StageField::mass_flow},
      {"vacuum_thrust", StageField::vacuum_thrust},
      {"thrust_ratio", StageField::thrust_ratio},
      {"diameter", StageField::diameter},
      {"tilt.amplitude", StageField::tilt_amplitude},
      {"tilt.start", StageField::tilt_start},
      {"tilt.duration", StageField::tilt_duration},
      {"attitude.pitch", StageField::attitude_pitch, true},
      {"attitude.heading", StageField::attitude_heading, true},
      {"thrust_scale", StageField::thrust_scale},
      {"isp_scale", StageField::isp_scale},
  };
  return fields;
}

std::string varied_path_suffix(const StageParameter& parameter) {
  const std::string_view suffix = varied_suffix(parameter.field);
  for (const auto& v : varied_fields()) {
    if (v.field == parameter.field && v.by_node) return fmt::format("{}.{}", suffix, parameter.node + 1);
  }
  return std::string(suffix);
}

namespace {
// N of ".N" from 1, written without a sign or leading zeros (as paths are named).
std::optional<std::size_t> node_number(std::string_view text) {
  if (text.empty() || text.size() > 9 || text.front() < '1' || text.front() > '9') return std::nullopt;
  std::size_t n = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    n = n * 10 + static_cast<std::size_t>(c - '0');
  }
  return n;
}
}  // namespace

std::optional<StageParameter> varied_parameter_of(std::string_view suffix) {
  for (const auto& v : varied_fields()) {
    if (!v.by_node) {
      if (suffix == v.suffix) return StageParameter{0, v.field, 0};
      continue;
    }
    if (suffix.size() <= v.suffix.size() + 1 || suffix.substr(0, v.suffix.size()) != v.suffix ||
        suffix[v.suffix.size()] != '.') {
      continue;
    }
    if (const auto n = node_number(suffix.substr(v.suffix.size() + 1))) return StageParameter{0, v.field, *n - 1};
  }
  return std::nullopt;
}

std::string_view varied_suffix(StageField field) {
  for (const auto& v : varied_fields()) {
    if (v.field == field) return v.suffix;
  }
  throw std::logic_error("field table: a stage field no path names");
}

units::Kind varied_kind(StageField field) {
  // The kind is the stage (or tilt) field's own, so it is declared only once, above.
  std::string_view suffix = varied_suffix(field);
  const BlockSpec* spec = &stage_block();
  if (suffix.substr(0, 9) == "attitude.") return attitude_node_block().field("angle")->unit;
  if (suffix.substr(0, 5) == "tilt.") {
    spec = &tilt_block();
    suffix.remove_prefix(5);
  }
  return spec->field(suffix)->unit;
}

const std::vector<GoalSpec>& goals() {
  using S = GoalScope;
  // Tolerances by kind: 1e-6 rad, 1 m, 1e-3 m/s as the contract's; eccentricity 1e-6 (a 7 km
  // orbit is 1e-6 of its radius off round); mass 1e-3 kg.
  static const std::vector<GoalSpec> specs = {
      {"flight_path_angle", GoalKind::flight_path_angle, Kind::angle, 1e-6,
       [](const GoalPoint& p) { return p.state.flight_path_angle_rad; }},
      {"altitude", GoalKind::altitude, Kind::length, 1.0, [](const GoalPoint& p) { return p.state.altitude_m; }},
      {"speed", GoalKind::speed, Kind::speed, 1e-3, [](const GoalPoint& p) { return p.state.speed_m_s; }},
      {"range", GoalKind::range, Kind::length, 1.0, [](const GoalPoint& p) { return p.state.range_m; }},
      {"inertial_speed", GoalKind::inertial_speed, Kind::speed, 1e-3,
       [](const GoalPoint& p) { return p.injection.inertial_speed_m_s; }, S::both_with_injection, false, true},
      {"inertial_flight_path_angle", GoalKind::inertial_flight_path_angle, Kind::angle, 1e-6,
       [](const GoalPoint& p) { return p.injection.inertial_flight_path_angle_rad; }, S::both_with_injection, false,
       true},
      {"semi_major_axis", GoalKind::semi_major_axis, Kind::length, 1.0,
       [](const GoalPoint& p) { return p.injection.semi_major_axis_m; }, S::both_with_injection, false, true},
      {"eccentricity", GoalKind::eccentricity, Kind::dimensionless, 1e-6,
       [](const GoalPoint& p) { return p.injection.eccentricity; }, S::both_with_injection, false, true},
      {"inclination", GoalKind::inclination, Kind::angle, 1e-6,
       [](const GoalPoint& p) { return p.injection.inclination_rad; }, S::both_with_injection, false, true},
      {"perigee_altitude", GoalKind::perigee_altitude, Kind::length, 1.0,
       [](const GoalPoint& p) { return p.injection.perigee_altitude_m; }, S::both_with_injection, false, true},
      {"apogee_altitude", GoalKind::apogee_altitude, Kind::length, 1.0,
       [](const GoalPoint& p) { return p.injection.apogee_altitude_m; }, S::both_with_injection, false, true},
      {"mass", GoalKind::mass, Kind::mass, 1e-3, [](const GoalPoint& p) { return p.state.mass_kg; }},
      {"raan", GoalKind::raan, Kind::angle, 1e-6, [](const GoalPoint& p) { return p.injection.raan_rad; },
       S::three_d_only, true, true},
      {"argument_of_perigee", GoalKind::argument_of_perigee, Kind::angle, 1e-6,
       [](const GoalPoint& p) { return p.injection.argument_of_perigee_rad; }, S::three_d_only, true, true},
      {"latitude", GoalKind::latitude, Kind::angle, 1e-6, [](const GoalPoint& p) { return p.state.latitude_rad; },
       S::three_d_only},
      {"longitude", GoalKind::longitude, Kind::angle, 1e-6, [](const GoalPoint& p) { return p.state.longitude_rad; },
       S::three_d_only, true},
      {"heading", GoalKind::heading, Kind::angle, 1e-6, [](const GoalPoint& p) { return p.state.heading_rad; },
       S::three_d_only, true},
      {"crossrange", GoalKind::crossrange, Kind::length, 1.0, [](const GoalPoint& p) { return p.state.crossrange_m; },
       S::three_d_only},
  };
  return specs;
}

const GoalSpec& goal_spec(GoalKind goal) {
  for (const auto& g : goals()) {
    if (g.goal == goal) return g;
  }
  throw std::logic_error("field table: a goal kind without a key");
}

const std::vector<CapabilityConditionSpec>& capability_conditions() {
  static const std::vector<CapabilityConditionSpec> specs = {
      {"min_perigee_altitude", CapabilityCondition::perigee_altitude, Kind::length,
       "The condition: the orbit through the final state has at least this perigee altitude (with a launch_site, "
       "the inertial orbit; else the stationary-Earth one)."},
      {"min_inertial_speed", CapabilityCondition::inertial_speed, Kind::speed,
       "The condition: at least this inertial speed at the final state (with a launch_site, corrected for the "
       "Earth's rotation; else the stationary-Earth speed)."},
  };
  return specs;
}

const CapabilityConditionSpec& capability_condition_spec(CapabilityCondition condition) {
  for (const auto& c : capability_conditions()) {
    if (c.condition == condition) return c;
  }
  throw std::logic_error("field table: a capability condition without a key");
}

const std::vector<FlightLimitSpec>& flight_limits() {
  static const std::vector<FlightLimitSpec> specs = {
      {"max_dynamic_pressure", FlightLimit::max_dynamic_pressure, Kind::pressure,
       "A flight limit: the largest dynamic pressure over the whole flight, as events.max_dynamic_pressure."},
      {"max_acceleration", FlightLimit::max_acceleration, Kind::acceleration,
       "A flight limit: the largest sensed acceleration over the whole flight, as events.max_acceleration."},
  };
  return specs;
}

const FlightLimitSpec& flight_limit_spec(FlightLimit limit) {
  for (const auto& l : flight_limits()) {
    if (l.limit == limit) return l;
  }
  throw std::logic_error("field table: a flight limit without a key");
}

const std::vector<StateKeySpec>& state_keys() {
  static const std::vector<StateKeySpec> keys = {
      {"time", Kind::time, &ExpectedState::time},
      {"speed", Kind::speed, &ExpectedState::speed},
      {"flight_path_angle", Kind::angle, &ExpectedState::flight_path_angle},
      {"altitude", Kind::length, &ExpectedState::altitude},
      {"range", Kind::length, &ExpectedState::range},
      {"mass", Kind::mass, &ExpectedState::mass},
      {"latitude", Kind::angle, &ExpectedState::latitude, true},
      {"longitude", Kind::angle, &ExpectedState::longitude, true},
      {"heading", Kind::angle, &ExpectedState::heading, true},
      {"crossrange", Kind::length, &ExpectedState::crossrange, true},
      {"inertial_speed", Kind::speed, &ExpectedState::inertial_speed, true},
  };
  return keys;
}

const BlockSpec* model_variant(const FieldSpec& field, std::string_view name) {
  for (const BlockSpec* v : field.variants) {
    if (v->fields.front().choices.front() == name) return v;
  }
  return nullptr;
}

const std::vector<InjectionKeySpec>& injection_keys() {
  static const std::vector<InjectionKeySpec> keys = {
      {"inertial_speed", Kind::speed, &ExpectedInjection::inertial_speed},
      {"inertial_flight_path_angle", Kind::angle, &ExpectedInjection::inertial_flight_path_angle},
      {"inertial_azimuth", Kind::angle, &ExpectedInjection::inertial_azimuth},
      {"inclination", Kind::angle, &ExpectedInjection::inclination},
      {"semi_major_axis", Kind::length, &ExpectedInjection::semi_major_axis},
      {"eccentricity", Kind::dimensionless, &ExpectedInjection::eccentricity},
      {"perigee_altitude", Kind::length, &ExpectedInjection::perigee_altitude},
      {"apogee_altitude", Kind::length, &ExpectedInjection::apogee_altitude},
      {"period", Kind::time, &ExpectedInjection::period},
      {"raan", Kind::angle, &ExpectedInjection::raan, true},
      {"argument_of_perigee", Kind::angle, &ExpectedInjection::argument_of_perigee, true},
      {"true_anomaly", Kind::angle, &ExpectedInjection::true_anomaly, true},
  };
  return keys;
}

const std::vector<std::string_view>& orbit_names() {
  static const std::vector<std::string_view> names = {"closed", "suborbital", "escape"};
  return names;
}

std::size_t azimuth_range_count(double from, double to, double step) {
  if (!(step > 0.0) || !(to >= from)) return 0;
  const double n = std::floor((to - from) / step + 1e-9) + 1.0;
  return n < 1e15 ? static_cast<std::size_t>(n) : static_cast<std::size_t>(1e15);
}

namespace {
// The shape of value a field type takes.
enum class Shape { scalar, list, mapping };
Shape shape_of(FieldType type) {
  switch (type) {
    case FieldType::quantity_list:
    case FieldType::text_list:
    case FieldType::block_list: return Shape::list;
    case FieldType::block:
    case FieldType::block_map: return Shape::mapping;
    default: return Shape::scalar;
  }
}
}  // namespace

const FieldSpec* alternative_for(const FieldSpec& either, FieldType shape_of_value) {
  for (const auto& alternative : either.alternatives) {
    if (shape_of(alternative.type) == shape_of(shape_of_value)) return &alternative;
  }
  return nullptr;
}

const FieldSpec* BlockSpec::field(std::string_view key) const {
  for (const auto& f : fields) {
    if (f.key == key) return &f;
  }
  return nullptr;
}

bool BlockSpec::has_required_field() const {
  for (const auto& f : fields) {
    if (f.is_required) return true;
  }
  return false;
}

std::string BlockSpec::key_list() const {
  std::string out;
  for (const auto& f : fields) {
    if (!out.empty()) out += ", ";
    out += f.key;
  }
  return out;
}

std::string row_keys(const BlockSpec& row) {
  std::string out;
  for (const FieldSpec& f : row.fields) out += (out.empty() ? "[" : ", ") + std::string(f.key);
  return out + "]";
}

std::string row_units(const BlockSpec& row) {
  std::string out;
  for (std::size_t i = 0; i < row.fields.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == row.fields.size() ? " and " : ", ") + units::expected_text(row.fields[i].unit);
  }
  return out;
}

std::string expected_text(const BlockSpec& block) {
  return std::string(block.noun) + ": a mapping with keys " + block.key_list();
}

namespace {
// A text field's words with `noun` first: "a stage id matching ...".
std::string text_words(const FieldSpec& field, std::string_view noun) {
  std::string out(noun);
  if (!field.pattern_words.empty()) {
    out += ": " + field.pattern_words;
  } else if (!field.pattern.empty()) {
    out += " matching " + field.pattern.substr(1, field.pattern.size() - 2);  // without ^ and $
  }
  if (!field.excluded.empty()) {
    out += ", not one of";
    for (std::size_t i = 0; i < field.excluded.size(); ++i) out += (i ? ", " : " ") + std::string(field.excluded[i]);
  }
  if (field.max_length > 0) out += fmt::format(", at most {} characters", field.max_length);
  return out;
}
}  // namespace

std::string expected_text(const FieldSpec& field) {
  const auto quantity_text = [&] {
    switch (field.kind_from) {
      case KindFrom::varied_value: return std::string("a value of the varied value's kind: a number in SI or \"<number> <unit>\"");
      case KindFrom::goal: return std::string("a value of the goal's kind: a number in SI or \"<number> <unit>\"");
      case KindFrom::path_value:
        return std::string("a value of the kind of the path's number: a number in SI or \"<number> <unit>\"");
      case KindFrom::fixed: break;
    }
    return units::expected_text(field.unit);
  };
  switch (field.type) {
    case FieldType::quantity:
      return quantity_text();
    case FieldType::quantity_list:
      if (field.count == 0) return fmt::format("a list of one or more values, each {}", quantity_text());
      return fmt::format("a list of {} values, each {}", field.count, quantity_text());
    case FieldType::text_list:
      return "a list of one or more, each " + text_words(field, field.noun);
    case FieldType::either: {
      std::string out;
      for (const auto& alternative : field.alternatives) out += (out.empty() ? "" : ", or ") + expected_text(alternative);
      return out;
    }
    case FieldType::integer:
      return fmt::format("an integer from {} to {}", field.minimum, field.maximum);
    case FieldType::text:
      return text_words(field, field.noun);
    case FieldType::choice: {
      std::string out = "one of";
      for (std::size_t i = 0; i < field.choices.size(); ++i) out += (i ? ", " : " ") + std::string(field.choices[i]);
      return out;
    }
    case FieldType::block:
      return expected_text(*field.block);
    case FieldType::block_list:
      return fmt::format("a list of {}{}, each a mapping with keys {}",
                         field.min_items > 0 ? fmt::format("{} or more ", field.min_items) : "", field.block->plural,
                         field.block->key_list());
    case FieldType::block_map:
      return fmt::format("a mapping from {} to {}", field.noun, expected_text(*field.block));
    case FieldType::boolean:
      return "true or false";
    case FieldType::node_table: {
      const std::vector<FieldSpec>& row = field.block->fields;
      if (row.size() == 2) {
        return fmt::format("a list of {} or more [{}, {}] pairs: {} and {}", field.min_items, row[0].key, row[1].key,
                           units::expected_text(row[0].unit), units::expected_text(row[1].unit));
      }
      return fmt::format("a list of {} or more {} rows, each {}", field.min_items, row_keys(*field.block),
                         row_units(*field.block));
    }
    case FieldType::model: {
      std::string out = "one of";
      for (std::size_t i = 0; i < field.choices.size(); ++i) out += (i ? ", " : " ") + std::string(field.choices[i]);
      for (const BlockSpec* v : field.variants) {
        out += ", or a mapping {model: " + std::string(v->fields.front().choices.front());
        for (std::size_t i = 1; i < v->fields.size(); ++i) out += ", " + std::string(v->fields[i].key);
        out += "}";
      }
      return out;
    }
  }
  throw std::logic_error("field table: unknown field type");
}

}  // namespace ascent::loader
