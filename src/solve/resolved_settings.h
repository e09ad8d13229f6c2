// The mission as a solve flew it: the settings behind mission-resolved.yaml. Every converged
// target value, and a capability's payload, is written where the final flight used it, so that
// flying the result needs no iteration and gives the same trajectory, bit for bit.
#pragma once

#include <filesystem>

#include "settings/mission_settings.h"
#include "solve/summary.h"

namespace ascent {

// `mission` as loaded (every --set applied) and the ok Summary its solve returned (anything else
// is a logic_error). In the result:
// - each target's converged values are in its stages; in the vehicle form a varied duration is
//   derived into the later stages again, as the solve derived them;
// - with a capability block, the payload found is the vehicle's, its stages derived again, and
//   the targets' values are those of the final flight at that payload;
// - no targets, no capability and no optimize block (the optimum is in the settings as given);
//   `expect` keeps everything but its targets and capability;
// - `name` has "-resolved" appended (so its default output folder is another) and
//   `description` says, on one line, what was solved;
// - table files are named relative to `folder`, where the file is written, so that the folder
//   and the tables can move together.
MissionSettings resolved_settings(const MissionSettings& mission, const Summary& summary,
                                  const std::filesystem::path& folder);

}  // namespace ascent
