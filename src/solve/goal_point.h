// The point a target's goals are measured on: the state where its trial flight ended and, when a
// goal reads it, the injection there: the orbit of the flown inertial state in the 3-D model, or
// Eq. (25)-(26) after the fact in the planar one (y1 from the rotation stage as last flown).
#pragma once

#include "analysis/injection.h"
#include "base/goal_point.h"
#include "flight/flight_outcome.h"
#include "settings/mission_settings.h"
#include "solve/trial_flights.h"

namespace ascent {

// The orbit of a 3-D state record (its ECI position and velocity), launched at `azimuth_rad`.
Injection flown_injection(const EnvironmentSettings& environment, const StateRecord& record, double azimuth_rad);

// Where the planar model's Eq. (25)-(26) correction is taken: the mission's launch site, with y1 =
// `rotation_altitude_m`. The mission has a launch_site.
InjectionSite planar_injection_site(const MissionSettings& mission, double rotation_altitude_m);

// The injection a goal reads at `state` (the end of a stage): the flown orbit in the 3-D model,
// Eq. (25)-(26) with y1 = `rotation_altitude_m` in the planar one. The mission has a launch_site.
Injection injection_at_end(const MissionSettings& mission, const StateRecord& state, double rotation_altitude_m);

GoalPoint goal_point(const MissionSettings& mission, const TrialFlights& flights, const FlightOutcome& outcome,
                     bool with_injection);

}  // namespace ascent
