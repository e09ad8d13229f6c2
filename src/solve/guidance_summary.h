// The summary's `guidance` block from a guided flight's outcome: the target as flown (its plane's
// inclination), the cutoff, and the insertion error, flown minus target, from the two-body
// elements of the flown ECI state at cutoff (analysis/inertial_orbit.h; J2 notwithstanding).
#pragma once

#include <optional>

#include "flight/flight_outcome.h"
#include "settings/mission_settings.h"
#include "solve/summary.h"

namespace ascent {

// Empty without guidance, or when guidance never cut off.
std::optional<GuidanceSummary> guidance_summary(const MissionSettings& mission, const FlightOutcome& outcome);

}  // namespace ascent
