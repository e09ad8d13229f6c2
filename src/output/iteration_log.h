// The live iteration log of the self-correcting mode (stderr), as the 1979 listing printed it:
// XN is the secant's next iterate, YO the residual of the value just flown. The two guesses, and
// a trial no iterate follows (the converged value flown once more, or a trial that failed), show
// the value flown instead. A secant run reads:
//   targets.1 burn1.tilt.amplitude  trial 1: value -0.001, residual 1.2613
//   targets.1 burn1.tilt.amplitude  trial 2: value -0.005, residual 0.5201
//   targets.1 burn1.tilt.amplitude  XN EQ. -0.0078034, YO EQ. 0.5201
//   targets.1 burn1.tilt.amplitude  XN EQ. -0.0080612, YO EQ. 0.0213
//   ...
//   targets.1 burn1.tilt.amplitude  trial 7: value -0.0080681, residual 1.5e-07
// A trial that failed says why, and where the solver steps back to (solve/secant.h):
//   targets.1 burn1.tilt.amplitude  trial 2: value -0.005 failed: flight failed in stage coast2 at
//     t = 238 s: ground impact (...); stepping back to -0.003, halfway to the best trial so far
#pragma once

#include <string>
#include <vector>

#include "solve/solve_mission.h"

namespace ascent {

// Newton's method (a list in `vary`) logs every flight on one line:
//   targets.1 [burn1.tilt.amplitude, burn2.tilt.amplitude]  trial 3: values [-0.006, -0.00703], residuals [1e-07, -3.5]
// with the residuals in the order of the goals (the field table's goals() order).
// The lines (without newlines) that one trial adds to the log. `vary_path` is the target's
// `vary` as written (for a list, "[a, b]").
std::vector<std::string> format_trial_lines(const TrialEvent& trial, const std::string& vary_path);

// One iteration of an optimisation, for the live progress (ten significant digits, the objective
// in the report's units: km for an altitude):
//   optimising: iteration 12, 340 flights, final_mass 7480.2 kg, max violation/tolerance 0.03
// The violation part is left out when the mission has no constraints.
std::string format_optimization_progress(const OptimizationProgress& progress, const OptimizeSettings& optimize);

// A target's `vary` as the log shows it: the path, or "[a, b]" for a list.
std::string vary_label(const TargetSettings& target);

}  // namespace ascent
