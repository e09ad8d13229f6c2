#include "solve/stage_parameter.h"

#include <cmath>
#include <string_view>

#include "loader/field_table.h"

namespace ascent {

namespace {

// The table's entry of a varied field: in the stage's block, or its tilt block ("tilt.start").
const loader::FieldSpec& varied_spec(StageField field, bool& in_tilt) {
  std::string_view suffix = loader::varied_suffix(field);
  const loader::BlockSpec* spec = loader::mission_block().field("stages")->block;
  in_tilt = suffix.substr(0, 5) == "tilt.";
  if (in_tilt) {
    spec = spec->field("tilt")->block;
    suffix.remove_prefix(5);
  }
  return *spec->field(suffix);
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
