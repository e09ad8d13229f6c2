#include "run1_workload.h"

#include <fmt/format.h>

#include "integrate/rk4.h"
#include "loader/load_mission.h"
#include "physics/equations_of_motion.h"
#include "reference_loop.h"
#include "solve/solve_mission.h"
#include "solve/stage_parameter.h"

namespace ascent::bench {
namespace {

std::uint64_t steps_between(const MissionSettings& mission, std::size_t first, std::size_t last) {
  std::uint64_t steps = 0;
  for (std::size_t i = first; i <= last; ++i) steps += static_cast<std::uint64_t>(mission.stages[i].intervals);
  return steps;
}

Run1Workload make_workload() {
  Run1Workload w;
  w.mission = load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/missions/rally6/problem-1.yaml");
  const Summary summary = solve_mission(w.mission);
  if (!summary.ok()) throw std::runtime_error("benchmark: Run 1 did not converge: " + summary.reason);
  w.steps_per_solve = steps_of_solve(w.mission, summary);

  std::vector<StageSettings> stages = w.mission.stages;
  for (std::size_t k = 0; k < w.mission.targets.size(); ++k) {
    const TargetSettings& target = w.mission.targets[k];
    for (std::size_t j = 0; j < target.vary.size(); ++j) {
      const StageParameter& vary = target.vary[j].parameter;
      set_stage_parameter(stages[vary.stage_index], vary, summary.targets[k].values[j]);
    }
  }
  w.converged = make_flight_plan(w.mission.environment, stages);

  // The converged flight again, as fly_stages flies it, recording what each call is given.
  State x = launch_state();
  for (std::size_t i = 0; i < w.converged.stages.size(); ++i) {
    const PlannedStage& stage = w.converged.stages[i];
    const double h = stage.duration_s / stage.intervals;
    auto rhs = [&](double t, const State& s) {
      w.rhs_calls.push_back({i, t, s});
      return equations_of_motion(stage.model, w.converged.environment, t, s);
    };
    for (int j = 0; j < stage.intervals; ++j) {
      w.step_calls.push_back({i, j * h, h, x});
      x = rk4_step(rhs, j * h, x, h);
    }
  }
  return w;
}

}  // namespace

const Run1Workload& run1_workload() {
  static const Run1Workload workload = make_workload();
  return workload;
}

std::uint64_t steps_of_solve(const MissionSettings& mission, const Summary& summary) {
  std::uint64_t steps = 0;
  std::size_t stored = 0;
  for (std::size_t k = 0; k < summary.targets.size(); ++k) {
    const TargetSettings& target = mission.targets[k];
    std::size_t first = target.vary.front().parameter.stage_index;
    for (const TargetVariable& v : target.vary) first = std::min(first, v.parameter.stage_index);
    if (first > stored) {
      steps += steps_between(mission, stored, first - 1);
      stored = first;
    }
    steps += summary.targets[k].iterations.size() * steps_between(mission, stored, target.at_stage_index);
  }
  return steps + steps_between(mission, 0, mission.stages.size() - 1);
}

sweep::SweepPlan run1_sweep_plan(const MissionSettings& mission, std::uint64_t cases) {
  const std::string vary = fmt::format("burn1.duration=119.9:{:.3f}:0.001", 119.9 + 0.001 * static_cast<double>(cases - 1));
  return sweep::make_sweep_plan(mission, {vary}, std::nullopt, 0);
}

std::string reference_mismatch(const MissionSettings& mission, const sweep::SweepPlan& plan) {
  const ReferenceProblem problem = reference_problem(mission);
  SolveObservers observers;
  observers.final_flight_details = false;
  for (std::uint64_t c = 0; c < plan.case_count; ++c) {
    MissionSettings m = mission;
    m.stages[0].duration_s = plan.columns[0].point(c);
    const Summary ascent = solve_mission(m, observers);
    const ReferenceAnswer reference = reference_solve(problem, m.stages[0].duration_s);
    if (!ascent.ok() || !reference.converged) return fmt::format("case {}: a solve did not converge", c + 1);
    const StateRecord& f = *ascent.final;
    if (ascent.targets[0].values[0] != reference.amplitude_rad_s || f.speed_m_s != reference.speed_m_s ||
        f.flight_path_angle_rad != reference.flight_path_angle_rad || f.altitude_m != reference.altitude_m ||
        f.range_m != reference.range_m) {
      return fmt::format("case {}: the reference loop gives amplitude {} and altitude {} m, ascent {} and {} m", c + 1,
                         reference.amplitude_rad_s, reference.altitude_m, ascent.targets[0].values[0], f.altitude_m);
    }
  }
  return "";
}

const MissionSettings& run1_dopri5_mission() {
  static const MissionSettings mission =
      load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/missions/rally6/problem-1-dopri5.yaml");
  return mission;
}

}  // namespace ascent::bench
