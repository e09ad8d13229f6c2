// Reading and writing the numeric stage field a target varies, through the field table's
// accessors, and the range check a trial value must pass (loader/range_check.h, the one check).
#pragma once

#include "loader/range_check.h"
#include "settings/mission_settings.h"

namespace ascent {

double get_stage_parameter(const StageSettings& stage, const StageParameter& parameter);

// Sets the value; a tilt field on a stage without a tilt block creates an all-zero window first
// (the loader rejects such paths, so this only serves programmatic callers). An attitude node
// must exist: the loader resolves only nodes the stage's tables have.
void set_stage_parameter(StageSettings& stage, const StageParameter& parameter, double value);

// The same for a field that is not an attitude node (those need their node: std::logic_error).
double get_stage_parameter(const StageSettings& stage, StageField field);
void set_stage_parameter(StageSettings& stage, StageField field, double value);

using loader::stage_out_of_range;
using loader::staging_out_of_range;

}  // namespace ascent
