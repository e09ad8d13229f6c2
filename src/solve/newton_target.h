// A target of several values for as many goals solved by Newton's method (solve/newton.h), its
// trials flown through the trial pipeline (solve/trial.h); when it stops short, the sentence that
// says why.
#pragma once

#include <cstddef>

#include "settings/mission_settings.h"
#include "solve/solve_mission.h"
#include "solve/summary.h"
#include "solve/trial.h"

namespace ascent {

// Appends the target's result to `summary.targets`; false, with the summary marked failed, when
// it did not converge. Every trial flight (the Jacobian's columns and the line search's candidates
// too) goes to `observers.on_trial`; the summary keeps the accepted iterates and the failed trials.
bool solve_newton_target(const MissionSettings& mission, std::size_t target_index, TargetTrials& trials,
                         const SolveObservers& observers, Summary& summary);

}  // namespace ascent
