#include "study/integrator_study.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "flight/flight_plan.h"
#include "flight/fly.h"
#include "solve/solve_mission.h"
#include "solve/stage_parameter.h"

namespace ascent {

namespace {

StudyMethod rk4_method(int factor, bool split) {
  StudyMethod m;
  m.label = fmt::format("rk4{} x{}", split ? " split" : "", factor);
  m.integrator.method = IntegratorMethod::rk4;
  m.integrator.split_at_events = split;
  m.mesh_factor = factor;
  return m;
}

StudyMethod dopri5_method(double tolerance) {
  StudyMethod m;
  m.label = fmt::format("dopri5 {:.0e}", tolerance);
  m.integrator.method = IntegratorMethod::dopri5;
  m.integrator.tolerance = tolerance;
  return m;
}

}  // namespace

std::vector<StudyMethod> study_methods() {
  std::vector<StudyMethod> methods;
  for (bool split : {false, true})
    for (int factor = 1; factor <= 64; factor *= 2) methods.push_back(rk4_method(factor, split));
  for (int e = 6; e <= 12; ++e) methods.push_back(dopri5_method(std::pow(10.0, -e)));
  return methods;
}

StudyMethod study_reference() { return dopri5_method(1e-13); }

MissionSettings with_method(const MissionSettings& mission, const StudyMethod& method) {
  MissionSettings m = mission;
  m.integrator = method.integrator;
  for (StageSettings& s : m.stages) s.intervals *= method.mesh_factor;
  return m;
}

MissionSettings with_converged_values(const MissionSettings& mission, const Summary& solved) {
  MissionSettings m = mission;
  for (std::size_t k = 0; k < m.targets.size() && k < solved.targets.size(); ++k) {
    for (std::size_t j = 0; j < m.targets[k].vary.size() && j < solved.targets[k].values.size(); ++j) {
      const StageParameter& p = m.targets[k].vary[j].parameter;
      set_stage_parameter(m.stages[p.stage_index], p, solved.targets[k].values[j]);
    }
  }
  m.targets.clear();
  m.expect.reset();
  return m;
}

StudyRun solve_with(const MissionSettings& mission, const StudyMethod& method) {
  MissionSettings m = with_method(mission, method);
  for (TargetSettings& t : m.targets) {
    for (TargetVariable& v : t.vary) v.tolerance = kStudySecantTolerance;
  }
  m.expect.reset();
  StudyRun run;
  run.method = method;
  SolveObservers quiet;
  quiet.final_flight_details = false;
  run.solved = solve_mission(m, quiet);
  for (const TargetResult& t : run.solved.targets) {
    for (double value : t.values) run.target_values.push_back(value);
  }
  return run;
}

StudyFlight fly_with(const MissionSettings& fixed, const StudyMethod& method, int repeats) {
  const MissionSettings m = with_method(fixed, method);
  const FlightPlan plan = make_flight_plan(m, m.stages);
  StudyFlight flight;
  flight.method = method;
  const auto fly = [&] { return fly_stages(plan, 0, m.stages.size() - 1, launch_state(), NoFlightObserver{}); };
  flight.outcome = fly();
  const StageSettings& last = m.stages.back();
  const State& s = flight.outcome.state;
  flight.final = {flight.outcome.time_s, s.speed_m_s, s.flight_path_angle_rad, s.altitude_m, s.range_m,
                  last.initial_mass_kg - last.mass_flow_kg_s * last.duration_s};
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    fly();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (r == 0 || seconds < flight.seconds) flight.seconds = seconds;
  }
  return flight;
}

double final_state_error(const StateRecord& got, const StateRecord& reference) {
  const auto relative = [](double a, double b) { return std::fabs(a - b) / std::fabs(b); };
  return std::max({relative(got.speed_m_s, reference.speed_m_s), relative(got.altitude_m, reference.altitude_m),
                   relative(got.range_m, reference.range_m),
                   std::fabs(got.flight_path_angle_rad - reference.flight_path_angle_rad)});
}

}  // namespace ascent
