// The injections a solve reports: analysis/injection.h's injection_at for every launch azimuth of
// the mission's launch_site, at the solved flight's final state. Here and not in analysis/,
// because it reads the solve's Summary; analysis/ sees only the state it is given.
#pragma once

#include <vector>

#include "base/injection_record.h"
#include "settings/mission_settings.h"
#include "solve/summary.h"

namespace ascent {

// One injection per launch azimuth of the mission's launch_site, for the flight `summary`
// describes (its final state; y1 from the end of the rotation stage); empty without a
// launch_site or a completed final flight.
std::vector<Injection> launch_site_injections(const MissionSettings& mission, const Summary& summary);

}  // namespace ascent
