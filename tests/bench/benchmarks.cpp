// Throughput benchmarks (Google Benchmark) on Run 1 of Appendix D; see run1_workload.h. Not
// correctness tests: ctest only smoke-runs them (--benchmark_min_time=0.01) so they cannot rot
// (bench.reference_loop_agrees is the check that the reference loop computes ascent's answers; its
// benchmark here only refuses to time a loop that does not). scripts/bench/throughput.sh runs them for real, with callgrind beside
// them, and prints the README's table. Counter: steps, the RK4 steps of one `solve` of Run 1
// (trials and the final flight).
#include <benchmark/benchmark.h>

#include <atomic>
#include <cmath>

#include "integrate/rk4.h"
#include "physics/equations_of_motion.h"
#include "reference_loop.h"
#include "run1_workload.h"
#include "solve/solve_mission.h"
#include "sweep/case_runner.h"
#include "sweep/ordered_pool.h"

namespace ascent::bench {
namespace {

// One right-hand-side evaluation, cycling through every call of a converged Run 1 flight.
// Chained, each call waits for the one before (its input depends on the previous result through
// a term that is exactly 0), as RK4's k2 waits for k1: the latency of a right-hand side rather
// than the throughput of independent calls, which out-of-order execution overlaps.
void right_hand_sides(benchmark::State& state, bool chained) {
  const Run1Workload& w = run1_workload();
  std::size_t k = 0;
  State previous;
  for (auto _ : state) {
    const RhsCall& call = w.rhs_calls[k];
    const PlannedStage& stage = w.converged.stages[call.stage_index];
    State input = call.state;
    if (chained) input.speed_m_s += 0.0 * previous.speed_m_s;
    previous = equations_of_motion(stage.model, w.converged.environment, call.stage_time_s, input);
    benchmark::DoNotOptimize(previous);
    if (++k == w.rhs_calls.size()) k = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_RightHandSide(benchmark::State& state) { right_hand_sides(state, false); }
void BM_RightHandSideChained(benchmark::State& state) { right_hand_sides(state, true); }
BENCHMARK(BM_RightHandSide);
BENCHMARK(BM_RightHandSideChained);

// One RK4 step (four right-hand sides and the state arithmetic), cycling through Run 1's steps.
void BM_Rk4Step(benchmark::State& state) {
  const Run1Workload& w = run1_workload();
  std::size_t k = 0;
  for (auto _ : state) {
    const StepCall& call = w.step_calls[k];
    const PlannedStage& stage = w.converged.stages[call.stage_index];
    auto rhs = [&](double t, const State& s) { return equations_of_motion(stage.model, w.converged.environment, t, s); };
    benchmark::DoNotOptimize(rk4_step(rhs, call.stage_time_s, call.state, call.h_s));
    if (++k == w.step_calls.size()) k = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Rk4Step);

// One converged Run 1 solve as `ascent solve` does it (final flight with budget and events) and
// as a sweep does it (final flight with the stage ends only).
void run1_solve(benchmark::State& state, bool details) {
  const Run1Workload& w = run1_workload();
  SolveObservers observers;
  observers.final_flight_details = details;
  for (auto _ : state) benchmark::DoNotOptimize(solve_mission(w.mission, observers));
  state.SetItemsProcessed(state.iterations());
  state.counters["steps"] = static_cast<double>(w.steps_per_solve);
}
void BM_Run1Solve(benchmark::State& state) { run1_solve(state, true); }
void BM_Run1SolveForSweep(benchmark::State& state) { run1_solve(state, false); }
BENCHMARK(BM_Run1Solve)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Run1SolveForSweep)->Unit(benchmark::kMicrosecond);

// The sweep machinery end to end on one worker thread: cases of Run 1 (burn1.duration varied by
// a millisecond per case), each written into a copy of the mission, solved and formatted as a CSV
// row, rows reordered and concatenated. items_per_second is converged solves per second per core.
void BM_SweepRun1(benchmark::State& state) {
  const Run1Workload& w = run1_workload();
  const std::uint64_t cases = static_cast<std::uint64_t>(state.range(0));
  const sweep::SweepPlan plan = run1_sweep_plan(w.mission, cases);
  std::atomic<bool> stop{false};
  std::uint64_t bytes = 0;
  for (auto _ : state) {
    stop = false;
    sweep::CaseRunner runner(w.mission, plan, stop);
    sweep::PoolCallbacks callbacks;
    callbacks.compute = [&](unsigned, std::uint64_t item, std::string& row) { runner.append_row(item, row); };
    callbacks.emit = [&](std::string_view rows, std::uint64_t) { bytes += rows.size(); };
    callbacks.should_stop = [] { return false; };
    sweep::run_in_order({1, cases}, 1, stop, callbacks);
  }
  benchmark::DoNotOptimize(bytes);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(cases));
}
// Process CPU time: the cases run on a worker thread, not the one timing them.
BENCHMARK(BM_SweepRun1)->Arg(64)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

// The same cases solved by the reference loop (reference_loop.h): the yardstick of the sweep's
// throughput. Before timing, every case's answer is compared with ascent's own solve of it, bit
// for bit: a yardstick that computed something else would measure nothing.
void BM_ReferenceLoopRun1(benchmark::State& state) {
  const Run1Workload& w = run1_workload();
  const std::uint64_t cases = static_cast<std::uint64_t>(state.range(0));
  const sweep::SweepPlan plan = run1_sweep_plan(w.mission, cases);
  const ReferenceProblem problem = reference_problem(w.mission);
  if (const std::string mismatch = reference_mismatch(w.mission, plan); !mismatch.empty()) {
    state.SkipWithError(mismatch.c_str());
    return;
  }
  double sink = 0.0;
  for (auto _ : state) {
    for (std::uint64_t c = 0; c < cases; ++c) sink += reference_solve(problem, plan.columns[0].point(c)).amplitude_rad_s;
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(cases));
}
BENCHMARK(BM_ReferenceLoopRun1)->Arg(64)->Unit(benchmark::kMillisecond);

// Run 1 with the adaptive integrator (missions/rally6/problem-1-dopri5.yaml), as `solve` does it.
void BM_Run1Dopri5Solve(benchmark::State& state) {
  const MissionSettings& mission = run1_dopri5_mission();
  for (auto _ : state) benchmark::DoNotOptimize(solve_mission(mission));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Run1Dopri5Solve)->Unit(benchmark::kMillisecond);

// The same mission flown in 3-D over the rotating Earth from Cape Canaveral, due east (the
// contract's flight: rotating_earth), its tilt solved for psi = 0 as in the planar one: the cost of
// the second flight model against BM_Run1Dopri5Solve (the issue asks for within 3x).
void BM_Run1Dopri5Solve3D(benchmark::State& state) {
  MissionSettings mission = run1_dopri5_mission();
  mission.flight.model = FlightModel::rotating_earth;
  LaunchSiteSettings site;
  site.latitude_rad = 28.5 * M_PI / 180.0;
  site.longitude_rad = -80.6 * M_PI / 180.0;
  site.azimuths_rad = {M_PI / 2.0};
  mission.launch_site = site;
  for (auto _ : state) benchmark::DoNotOptimize(solve_mission(mission));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Run1Dopri5Solve3D)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ascent::bench

BENCHMARK_MAIN();
