// A mission's stages of motion laid out in time: what one flight needs, built once per trial.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "guidance/upfg.h"
#include "physics/forces.h"
#include "physics/rotating_earth.h"
#include "settings/mission_settings.h"

namespace ascent {

struct PlannedStage {
  StageModel model;
  double start_time_s = 0.0;  // from launch: the sum of the earlier stages' durations (TBS)
  double duration_s = 0.0;    // TBD
  int intervals = 1;          // NI
};

// Closed-loop guidance as the flight needs it: the target, the cycle, the guided stages
// [first, end) and each one as stated (what guidance knows: thrust, exhaust speed, mass,
// duration; flight/guided_stage.h).
struct PlannedGuidance {
  double perigee_radius_m = 0.0, apogee_radius_m = 0.0;
  bool has_inclination = false;
  double inclination_rad = 0.0;
  double cycle_s = 1.0;
  std::size_t first = 0, end = 0;
  std::vector<UpfgBurn> stated;  // one per guided stage, first..end-1
  bool guides(std::size_t i) const { return i >= first && i < end; }
};

struct FlightPlan {
  FlightModel model = FlightModel::planar;
  LaunchFrame frame;  // rotating_earth: the pad and the launch plane
  EnvironmentSettings environment;
  IntegratorSettings integrator;             // default: the report's RK4 mesh
  std::optional<PitchOverSettings> pitch_over;  // launch.pitch_over
  std::vector<PlannedStage> stages;
  std::optional<PlannedGuidance> guidance;  // rotating_earth with a guidance block
};

// The report's flight: RK4 on each stage's mesh, no pitch-over.
FlightPlan make_flight_plan(const EnvironmentSettings& environment, const std::vector<StageSettings>& stages);

// The mission's flight with `stages` (the mission's own, or a trial's): its environment,
// integrator and launch.
FlightPlan make_flight_plan(const MissionSettings& mission, const std::vector<StageSettings>& stages);

// The same plan with its stages made from `stages` (as many as it has; else invalid_argument),
// in place: what a trial that changed a stage value needs, without a new plan's allocations and
// copy of the environment. Equal to make_flight_plan of the same mission with `stages`.
void rewrite_stages(FlightPlan& plan, const std::vector<StageSettings>& stages);

// Whether two plans' stages hold the same numbers, bit for bit: with the same environment,
// integrator and launch, such plans fly the same flight.
bool same_stages(const std::vector<PlannedStage>& a, const std::vector<PlannedStage>& b);

}  // namespace ascent
