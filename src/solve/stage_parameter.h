// Reading and writing the numeric stage field a target varies, and checking that a trial value
// leaves the stage flyable.
#pragma once

#include <string>
#include <vector>

#include "settings/mission_settings.h"

namespace ascent {

double get_stage_parameter(const StageSettings& stage, StageField field);

// Sets the field; a tilt field on a stage without a tilt block creates an all-zero window first
// (the loader rejects such paths, so this only serves programmatic callers).
void set_stage_parameter(StageSettings& stage, StageField field, double value);

// Empty when the stage can be flown; otherwise why not, e.g. "duration -3 s is not positive".
std::string stage_out_of_range(const StageSettings& stage);

// Empty when no stage begins heavier than the one before it ends (settings/staging_mass.h);
// otherwise where and by how much, e.g. "coast1 begins with 61689.9 kg, 453.592 kg more than
// burn1 ends with".
std::string staging_out_of_range(const std::vector<StageSettings>& stages);

}  // namespace ascent
