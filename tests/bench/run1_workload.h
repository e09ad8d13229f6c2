// The workload every throughput figure is measured on: Run 1 of Appendix D
// (missions/rally6/problem-1.yaml: four stages of motion, 70 RK4 steps, the tilt amplitude solved
// by the secant method for psi = 0 at 290 s). The right-hand-side and step figures replay the
// arguments a real converged flight passes, stage by stage (the cost of the RHS depends on
// altitude: above 140 km there is no air to evaluate), not one state over and over.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "flight/flight_plan.h"
#include "physics/state.h"
#include "settings/mission_settings.h"
#include "solve/summary.h"
#include "sweep/sweep_plan.h"

namespace ascent::bench {

// One call of the right-hand side: f(stage time, state) for stage `stage_index`.
struct RhsCall {
  std::size_t stage_index;
  double stage_time_s;
  State state;
};

// One RK4 step: from `state` at stage time `stage_time_s` by `h_s`.
struct StepCall {
  std::size_t stage_index;
  double stage_time_s;
  double h_s;
  State state;
};

struct Run1Workload {
  MissionSettings mission;   // as loaded
  FlightPlan converged;      // the plan with the converged tilt amplitude in place
  std::vector<RhsCall> rhs_calls;    // every RHS call of the converged flight, in order
  std::vector<StepCall> step_calls;  // every step of it
  std::uint64_t steps_per_solve = 0; // RK4 steps one converged solve takes, trials and final flight
};

// Loads Run 1 from the source tree and flies it once to record the calls.
const Run1Workload& run1_workload();

// The RK4 steps a solve takes: for each target, its trials over the stages first..at and the
// flight to where it starts, then the final flight over every stage (solve/solve_mission.cpp).
std::uint64_t steps_of_solve(const MissionSettings& mission, const Summary& summary);

// The sweep the throughput figure runs: Run 1 with burn1.duration 119.9 s ... 120.1 s (every
// case converges like Run 1 itself, in a different number of trials now and then).
sweep::SweepPlan run1_sweep_plan(const MissionSettings& mission, std::uint64_t cases);

// Empty when the reference loop (reference_loop.h) gives every case of `plan` exactly ascent's
// answer (the tilt amplitude and the final state, bit for bit), else what differs first.
std::string reference_mismatch(const MissionSettings& mission, const sweep::SweepPlan& plan);

// Run 1 with the adaptive integrator: missions/rally6/problem-1-dopri5.yaml.
const MissionSettings& run1_dopri5_mission();

}  // namespace ascent::bench
