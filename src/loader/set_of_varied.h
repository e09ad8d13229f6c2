// A `--set` of a value a target (or optimize) varies would be overwritten by the first trial, so
// the override would silently do nothing; it is an input error, as `--vary` of such a path is in
// a sweep.
#pragma once

#include "loader/checked.h"
#include "loader/overrides.h"
#include "settings/mission_settings.h"

namespace ascent::loader {

// Throws InputError (semantic) at the target's `vary` (or the optimize variable's `path`) when an
// override set a path that it varies. `mission` is the checked document `settings` was bound from.
void reject_set_of_varied(const MissionSettings& settings, const Checked& mission, const Overrides& overrides);

}  // namespace ascent::loader
