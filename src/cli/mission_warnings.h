// The loader's warnings on a mission that loads (loader/plausibility.h), on stderr: not errors,
// so the exit status and stdout are those of the command.
#pragma once

#include "settings/mission_settings.h"

namespace ascent {

// "ascent: warning: m.yaml: burn1.duration: ..." for each implausible value.
void print_mission_warnings(const MissionSettings& mission);

}  // namespace ascent
