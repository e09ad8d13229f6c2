#include "solve/stage_parameter.h"

#include <cmath>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "loader/field_table.h"

namespace ascent {

namespace {

struct VariedSpec {
  const loader::FieldSpec* field = nullptr;
  bool in_tilt = false;
};

// The table's entry of a varied field: in the stage's block, or its tilt block ("tilt.start").
// Looked up once per field: a trial sets one, and a sweep runs millions of trials.
const loader::FieldSpec& varied_spec(StageField field, bool& in_tilt) {
  static const std::vector<VariedSpec> specs = [] {
    std::vector<VariedSpec> out;
    for (const loader::VariedField& v : loader::varied_fields()) {
      if (v.by_node) continue;  // attitude nodes: attitude_node() below
      std::string_view suffix = v.suffix;
      const loader::BlockSpec* spec = loader::mission_block().field("stages")->block;
      VariedSpec s;
      s.in_tilt = suffix.substr(0, 5) == "tilt.";
      if (s.in_tilt) {
        spec = spec->field("tilt")->block;
        suffix.remove_prefix(5);
      }
      s.field = spec->field(suffix);
      const auto index = static_cast<std::size_t>(v.field);
      if (out.size() <= index) out.resize(index + 1);
      out[index] = s;
    }
    return out;
  }();
  const VariedSpec& s = specs.at(static_cast<std::size_t>(field));
  if (s.field == nullptr) throw std::logic_error("stage parameter: an attitude node needs its node index");
  in_tilt = s.in_tilt;
  return *s.field;
}

bool is_attitude(StageField field) { return field == StageField::attitude_pitch || field == StageField::attitude_heading; }

// The node a parameter names (Stage: const or not); at() keeps a programmatic caller's bad index
// from writing anywhere.
template <class Stage>
auto& attitude_node(Stage& stage, const StageParameter& p) {
  if (!stage.attitude) throw std::logic_error("stage parameter: " + stage.id + " has no attitude tables");
  auto& table = p.field == StageField::attitude_pitch ? stage.attitude->pitch : stage.attitude->heading;
  return table.at(p.node);
}

}  // namespace

double get_stage_parameter(const StageSettings& stage, const StageParameter& parameter) {
  if (!is_attitude(parameter.field)) return get_stage_parameter(stage, parameter.field);
  return attitude_node(stage, parameter).angle_rad;
}

void set_stage_parameter(StageSettings& stage, const StageParameter& parameter, double value) {
  if (!is_attitude(parameter.field)) return set_stage_parameter(stage, parameter.field, value);
  attitude_node(stage, parameter).angle_rad = value;
}

double get_stage_parameter(const StageSettings& stage, StageField field) {
  bool in_tilt = false;
  const loader::FieldSpec& spec = varied_spec(field, in_tilt);
  if (!in_tilt) return spec.number.get(&stage);
  const TiltSettings tilt = stage.tilt.value_or(TiltSettings{});
  return spec.number.get(&tilt);
}

void set_stage_parameter(StageSettings& stage, StageField field, double value) {
  bool in_tilt = false;
  const loader::FieldSpec& spec = varied_spec(field, in_tilt);
  if (!in_tilt) return spec.number.set(&stage, value);
  spec.number.set(stage.tilt ? &*stage.tilt : &stage.tilt.emplace(), value);
}

}  // namespace ascent
