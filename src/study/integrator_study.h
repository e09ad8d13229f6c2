// The accuracy study of the integrators on a mission with targets (the report's runs): what the
// report's fixed RK4 mesh gives, what finer meshes (plain and split at events) and the adaptive
// method give, and what each costs. `ascent study` prints it as markdown (study/study_tables.h);
// tests/regression/test_integrator_study.cpp asserts on the same numbers.
//
// Two measurements per method:
//  * convergence: the mission solved (every target converged, secant tolerance tightened so the
//    secant's own error is far below the integration's) and flown from launch with the converged
//    values: the converged values and the final state;
//  * work-precision: one flight from launch with the values fixed (the reference's converged
//    values, no targets), so the final state's error is the integration's alone: its error, its
//    right-hand-side evaluations and its time.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "flight/flight_outcome.h"
#include "settings/mission_settings.h"
#include "solve/summary.h"

namespace ascent {

struct StudyMethod {
  std::string label;  // "rk4 x4", "rk4 split x4", "dopri5 1e-08"
  IntegratorSettings integrator;
  int mesh_factor = 1;  // every stage's intervals multiplied by this (rk4)
};

// The report's mesh and 2x, 4x, ..., 64x its intervals, plain and split at events, then dopri5 at
// tolerances 1e-6 ... 1e-12.
std::vector<StudyMethod> study_methods();

// The reference the errors are measured against: dopri5 at 1e-13 (below the smallest tolerance
// of the table; its own error, estimated against split RK4 at 256x, is ~1e-11 of the final state).
StudyMethod study_reference();

// The mission as `method` flies it: its integrator, and its intervals multiplied.
MissionSettings with_method(const MissionSettings& mission, const StudyMethod& method);

// The mission with every target's converged value (from `solved`) written into its stages and
// the targets removed: one flight of fixed values.
MissionSettings with_converged_values(const MissionSettings& mission, const Summary& solved);

// The secant tolerance the study solves with: 1e-13 (SI) per target, so the converged values
// carry the integration's error, not the secant's (the mission's own 2e-6 rad/s would leave up to
// ~1e-4 relative in a tilt amplitude).
inline constexpr double kStudySecantTolerance = 1e-13;

struct StudyRun {
  StudyMethod method;
  Summary solved;                     // the mission solved with this method
  std::vector<double> target_values;  // the converged values, one per target (SI)
};

StudyRun solve_with(const MissionSettings& mission, const StudyMethod& method);

struct StudyFlight {
  StudyMethod method;
  FlightOutcome outcome;  // of one flight from launch of the fixed-value mission
  StateRecord final;      // its final state (mass from the last stage's mass law)
  double seconds = 0.0;   // wall time of one flight (the best of `repeats`); 0 when not timed
};

// One flight from launch of `fixed` (a mission without targets) with `method`; timed over
// `repeats` flights when repeats > 0.
StudyFlight fly_with(const MissionSettings& fixed, const StudyMethod& method, int repeats = 0);

// The error of a final state against a reference: the largest of |dv|/|v|, |dy|/|y|, |dx|/|x|
// and |dpsi| (in rad: psi is near 0 at the runs' ends, so relative to 1 rad).
double final_state_error(const StateRecord& got, const StateRecord& reference);

}  // namespace ascent
