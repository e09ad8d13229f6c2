// The semantic phase: the checked tree into MissionSettings, then the checks a schema cannot
// express (references between fields, kinds that follow another field, physical sense). Every
// failure is an InputError of kind semantic located at the offending value.
#pragma once

#include <string>

#include "loader/checked.h"
#include "settings/mission_settings.h"

namespace ascent::loader {

// Resolves references (stage ids, vary paths) and the kinds of guesses, tolerances and expected
// values, filling in every default.
MissionSettings bind_mission(const Checked& mission, const std::string& source);

// The contract's semantic checks on the bound settings; `mission` locates the values.
void check_mission(const MissionSettings& settings, const Checked& mission);

}  // namespace ascent::loader
