// The point a target's goals are measured on: the state where its trial flight ended and, when a
// goal reads it, the injection there: the orbit of the flown inertial state in the 3-D model, or
// Eq. (25)-(26) after the fact in the planar one (y1 from the rotation stage as last flown).
#pragma once

#include "base/goal_point.h"
#include "flight/flight_outcome.h"
#include "settings/mission_settings.h"
#include "solve/trial_flights.h"

namespace ascent {

// The orbit of a 3-D state record (its ECI position and velocity), launched at `azimuth_rad`.
Injection flown_injection(const EnvironmentSettings& environment, const StateRecord& record, double azimuth_rad);

GoalPoint goal_point(const MissionSettings& mission, const TrialFlights& flights, const FlightOutcome& outcome,
                     bool with_injection);

}  // namespace ascent
