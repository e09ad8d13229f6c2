// The one range check: whether settings can be flown, wherever their values came from (the file,
// --set, a target's trial, a sweep case, and next an optimiser). The single-value bounds are the
// field table's (`Bound`); the rules across values (mass stays positive, a tilt window inside its
// stage, thrust from propellant, no mass gained at staging) are written here once. The loader
// reports a broken rule at the value's line and column (semantic_checks.cpp); trials and sweep
// cases report it in words, e.g. "duration -3 s is not positive".
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "loader/field_table.h"
#include "settings/mission_settings.h"

namespace ascent::loader {

// A tilt window fits its stage when start + duration <= duration (1 + kTiltWindowSlack): a window
// ending within rounding of the stage's end (12.3 s + 7.7 s in 20 s) fits.
constexpr double kTiltWindowSlack = 1e-12;
bool tilt_window_fits(const TiltSettings& tilt, double stage_duration_s);

// How `value` breaks its field's bound ("is not positive", "is negative", "is not finite", "is not
// a tolerance from 1e-14 to 1e-2"); empty if it does not.
std::string bound_broken(const FieldSpec& field, double value);

// The bounds of two numbers that the field table's single bound cannot say, where every value is
// checked (the file, --set, a target's trial, a sweep case, an optimiser's variable):
//  * launch_site.latitude with flight: rotating_earth: strictly between -90 deg and 90 deg (the
//    open interval), as east and north are undefined at a pole; the table's bound admits the
//    poles, where the planar model's Eq. (25)-(26) still hold;
//  * launch_site.azimuth (each of a list or a range too): |azimuth| <= 360 deg, as the contract
//    says; an azimuth is a direction, and 1e308 rad is no direction (its degrees overflowed).
// model_bound_words: what the path may be ("a latitude between ..."), or empty when it has no such
// rule; model_bound_broken: empty when `value` keeps it, else "is not " + the words.
std::string model_bound_words(const MissionSettings& mission, std::string_view path);
std::string model_bound_broken(const MissionSettings& mission, std::string_view path, double value);

// Empty when the stage can be flown; otherwise why not, e.g. "tilt duration -1 s is not positive".
std::string stage_out_of_range(const StageSettings& stage);

// Empty when no stage begins heavier than the one before it ends (settings/staging_mass.h);
// otherwise where and by how much, e.g. "coast1 begins with 61689.9 kg, 453.592 kg more than
// burn1 ends with".
std::string staging_out_of_range(const std::vector<StageSettings>& stages);

// Empty when every number of the mission is in its range and the rules across them hold;
// otherwise the first that is not, naming it: "burn1: duration -3 s is not positive",
// "environment.earth_radius 0 m is not positive".
std::string settings_out_of_range(const MissionSettings& mission);

}  // namespace ascent::loader
