// What a flight of stages of motion returns, whichever integrator flew it.
#pragma once

#include <cstddef>
#include <string>

#include "base/termination.h"
#include "physics/eci_state.h"
#include "physics/state.h"

namespace ascent {

// The integration's cost, summed over the stages flown.
struct IntegrationCounts {
  std::size_t rhs_evaluations = 0;  // calls of the equations of motion
  std::size_t steps = 0;            // accepted steps (RK4: mesh steps and the pieces events cut them into)
  std::size_t rejected_steps = 0;   // dopri5: steps whose error estimate was too large
  std::size_t events = 0;           // state events landed on (layer edges, branch points, pitch-over)
};

// What a guided flight reports: the summary's `guidance` block and a failure's reason.
struct GuidanceOutcome {
  bool flown = false;        // guidance ran (its first cycle was reached)
  bool cut_off = false;      // the time to go reached zero
  std::size_t cutoff_stage = 0;
  double cutoff_time_s = 0.0;      // from launch
  double cutoff_stage_time_s = 0.0;
  int cycles = 0;
  double propellant_remaining_kg = 0.0;
  double velocity_to_go_m_s = 0.0;  // at a burn-out
  std::string failure;             // guidance_failed's reason
  double target_inclination_rad = 0.0;  // of the target plane (given, or the velocity's at start)
  EciState cutoff_state;                // the flown state at cutoff
};

struct FlightOutcome {
  Termination termination = Termination::ok;
  std::size_t stage_index = 0;  // where it ended: the last stage flown, or where it failed
  double time_s = 0.0;          // from launch
  State state;                  // at the end of the last stage flown, or the last good point
                                // (in 3-D its planar view: air-relative speed and psi, altitude)
  EciState eci;                 // 3-D: the state itself there
  IntegrationCounts counts;
  GuidanceOutcome guidance;     // a guided flight's cutoff, or why guidance failed
  // integration_failed because the stage used up its steps: the cap it reached (see
  // IntegratorSettings::max_steps_per_stage); 0 otherwise.
  std::size_t step_cap_reached = 0;
};

// An observer that sees nothing: trial flights use it, so they cost only the integration.
struct NoFlightObserver {
  template <class X>
  void operator()(std::size_t /*stage_index*/, double /*stage_time_s*/, double /*time_s*/, const X& /*x*/) const {}
};

}  // namespace ascent
