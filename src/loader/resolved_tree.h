// The settings put back into the checked tree the loader builds from a file (the inverse of
// binding), every default filled in, numbers in SI. Two writers walk it with the field table:
// write_resolved_mission() as summary.json's `mission_resolved`, and mission_yaml.h as
// mission-resolved.yaml. Loading either gives the same settings back.
#pragma once

#include "loader/checked.h"
#include "settings/mission_settings.h"

namespace ascent {

// Its members come in no order that matters: the writers put them in the table's key order.
loader::Checked resolved_tree(const MissionSettings& mission);

}  // namespace ascent
