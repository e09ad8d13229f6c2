// Runs one phase of the throughput workload a fixed number of times, for callgrind to count its
// instructions exactly (wall-clock time on a shared machine is noisy; instruction counts repeat):
//   valgrind --tool=callgrind --instr-atstart=no ascent_instruction_probe PHASE COUNT
// collects only inside the phase (callgrind client requests), so the run's total Ir divided by
// COUNT (and, for rhs and step, by the calls per pass) is the phase's cost. Phases:
//   rhs     every right-hand-side call of a converged Run 1 flight, COUNT passes
//   step    every RK4 step of it, COUNT passes
//   solve   COUNT converged Run 1 solves as a sweep does them (final flight: stage ends only)
//   sweep   COUNT cases of the Run 1 sweep (run1_workload.h) on one worker thread, rows included
//   reference  the same COUNT cases solved by the reference loop (reference_loop.h)
//   agree   no count of anything: exits 1 unless the reference loop's answers for COUNT cases are
//           ascent's bit for bit (ctest's bench.reference_loop_agrees), so the yardstick measures
//           the same work
// It prints what a pass holds, so the script can divide: "calls_per_pass N", and for solve the RK4
// steps of one, "steps_per_item N".
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <string>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#endif

#include "integrate/rk4.h"
#include "physics/equations_of_motion.h"
#include "reference_loop.h"
#include "run1_workload.h"
#include "solve/solve_mission.h"
#include "sweep/case_runner.h"
#include "sweep/ordered_pool.h"

namespace {

using namespace ascent;
using namespace ascent::bench;

double rhs_passes(const Run1Workload& w, long count) {
  double sink = 0.0;
  for (long n = 0; n < count; ++n) {
    for (const RhsCall& call : w.rhs_calls) {
      const PlannedStage& stage = w.converged.stages[call.stage_index];
      sink += equations_of_motion(stage.model, w.converged.environment, call.stage_time_s, call.state).speed_m_s;
    }
  }
  return sink;
}

double step_passes(const Run1Workload& w, long count) {
  double sink = 0.0;
  for (long n = 0; n < count; ++n) {
    for (const StepCall& call : w.step_calls) {
      const PlannedStage& stage = w.converged.stages[call.stage_index];
      auto rhs = [&](double t, const State& s) { return equations_of_motion(stage.model, w.converged.environment, t, s); };
      sink += rk4_step(rhs, call.stage_time_s, call.state, call.h_s).speed_m_s;
    }
  }
  return sink;
}

double solves(const Run1Workload& w, long count) {
  SolveObservers observers;
  observers.final_flight_details = false;
  double sink = 0.0;
  for (long n = 0; n < count; ++n) sink += solve_mission(w.mission, observers).targets.front().values[0];
  return sink;
}

double sweep_cases(const Run1Workload& w, const sweep::SweepPlan& plan, long count) {
  std::atomic<bool> stop{false};
  sweep::CaseRunner runner(w.mission, plan, stop);
  sweep::PoolCallbacks callbacks;
  double bytes = 0.0;
  callbacks.compute = [&](unsigned, std::uint64_t item, std::string& row) { runner.append_row(item, row); };
  callbacks.emit = [&](std::string_view rows, std::uint64_t) { bytes += static_cast<double>(rows.size()); };
  callbacks.should_stop = [] { return false; };
  sweep::run_in_order({1, static_cast<std::uint64_t>(count)}, 1, stop, callbacks);
  return bytes;
}

double reference_cases(const Run1Workload& w, const sweep::SweepPlan& plan, long count) {
  const ReferenceProblem problem = reference_problem(w.mission);
  double sink = 0.0;
  for (long c = 0; c < count; ++c) {
    sink += reference_solve(problem, plan.columns[0].point(static_cast<std::uint64_t>(c))).amplitude_rad_s;
  }
  return sink;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s rhs|step|solve|sweep|reference|agree COUNT\n", argv[0]);
    return 2;
  }
  const std::string phase = argv[1];
  const long count = std::atol(argv[2]);
  const Run1Workload& w = run1_workload();  // loading and recording stay outside the count
  double sink = 0.0;
  if (phase == "rhs") {
    std::printf("calls_per_pass %zu\n", w.rhs_calls.size());
    CALLGRIND_START_INSTRUMENTATION;
    sink = rhs_passes(w, count);
    CALLGRIND_STOP_INSTRUMENTATION;
  } else if (phase == "step") {
    std::printf("calls_per_pass %zu\n", w.step_calls.size());
    CALLGRIND_START_INSTRUMENTATION;
    sink = step_passes(w, count);
    CALLGRIND_STOP_INSTRUMENTATION;
  } else if (phase == "solve") {
    std::printf("calls_per_pass 1\nsteps_per_item %llu\n", static_cast<unsigned long long>(w.steps_per_solve));
    CALLGRIND_START_INSTRUMENTATION;
    sink = solves(w, count);
    CALLGRIND_STOP_INSTRUMENTATION;
  } else if (phase == "sweep") {
    const sweep::SweepPlan plan = run1_sweep_plan(w.mission, static_cast<std::uint64_t>(count));
    std::printf("calls_per_pass 1\n");
    CALLGRIND_START_INSTRUMENTATION;
    sink = sweep_cases(w, plan, count);
    CALLGRIND_STOP_INSTRUMENTATION;
  } else if (phase == "agree") {
    const std::string mismatch = reference_mismatch(w.mission, run1_sweep_plan(w.mission, static_cast<std::uint64_t>(count)));
    if (!mismatch.empty()) {
      std::fprintf(stderr, "the reference loop disagrees with ascent: %s\n", mismatch.c_str());
      return 1;
    }
    std::printf("the reference loop gives ascent's answers for %ld cases, bit for bit\n", count);
    return 0;
  } else if (phase == "reference") {
    const sweep::SweepPlan plan = run1_sweep_plan(w.mission, static_cast<std::uint64_t>(count));
    std::printf("calls_per_pass 1\n");
    CALLGRIND_START_INSTRUMENTATION;
    sink = reference_cases(w, plan, count);
    CALLGRIND_STOP_INSTRUMENTATION;
  } else {
    std::fprintf(stderr, "unknown phase %s\n", phase.c_str());
    return 2;
  }
  std::printf("checksum %.17g\n", sink);  // keeps the work from being optimised away
  return 0;
}
