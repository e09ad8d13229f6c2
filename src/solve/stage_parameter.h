// Reading and writing the numeric stage field a target varies, through the field table's
// accessors, and the range check a trial value must pass (loader/range_check.h, the one check).
#pragma once

#include "loader/range_check.h"
#include "settings/mission_settings.h"

namespace ascent {

double get_stage_parameter(const StageSettings& stage, StageField field);

// Sets the field; a tilt field on a stage without a tilt block creates an all-zero window first
// (the loader rejects such paths, so this only serves programmatic callers).
void set_stage_parameter(StageSettings& stage, StageField field, double value);

using loader::stage_out_of_range;
using loader::staging_out_of_range;

}  // namespace ascent
