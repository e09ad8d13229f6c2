#include "solve/stage_parameter.h"

#include <cmath>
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
  in_tilt = s.in_tilt;
  return *s.field;
}

}  // namespace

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
