// The payload capability (issue #4): the largest payload for which every target of the mission
// still converges and the final state still meets a condition (a perigee altitude, an inertial
// speed), found by an outer bisection around the whole targeting. Each trial sets the payload,
// derives the stages of motion again (every stage mass moves, as the report's IMA moves them) and
// runs solve_mission() without the capability block.
//
// Bisection rather than a secant on the margin: a payload at which the targeting itself fails
// (no tilt reaches psi = 0) has no margin to interpolate, only a verdict, and bisection needs no
// more. The bracket [reaches, does not reach] shrinks to `tolerance`; the capability reported is
// its lower end, a payload actually flown and shown to reach.
#pragma once

#include "settings/mission_settings.h"
#include "solve/solve_mission.h"
#include "solve/summary.h"

namespace ascent {

// "perigee altitude", "inertial speed": the condition in messages.
const char* capability_condition_words(CapabilityCondition condition);

// The condition's value for a flown mission, SI: with a launch site the injection's (the inertial
// state, Eq. 25-26), else the stationary-Earth final state's (the report's v', and the vis-viva
// orbit through it). NaN when the final flight did not complete.
double capability_condition_value(CapabilityCondition condition, const MissionSettings& mission,
                                  const Summary& summary);

// `mission.capability` must be set. The Summary is the flight at the capability payload, with
// `capability` filled in; capability_not_bracketed when the bracket's lower payload does not
// reach the goal or its upper one does.
Summary solve_payload_capability(const MissionSettings& mission, const SolveObservers& observers = {});

}  // namespace ascent
