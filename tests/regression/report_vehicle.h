// The report's example vehicle (Table 6) as the program was fed in Appendix D, built directly as
// settings so the regression tests do not depend on the loader. Source: the reference reading of
// Appendix D (four stages of motion: burn, coast, burn, coast). The pounds are converted either
// with the exact factors (as ascent's missions are) or with the listing's own 2.20462 lb/kg and
// 4.4482 N/lbf, which is what the printed numbers came from.
#pragma once

#include <optional>

#include "settings/mission_settings.h"

namespace ascent::testing {

struct UnitFactors {
  double kg_per_lb;
  double n_per_lbf;
};
constexpr UnitFactors kExactUnits{0.45359237, 4.4482216152605};
constexpr UnitFactors kListingUnits{1.0 / 2.20462, 4.4482};  // MASS divides by 2.20462

inline StageSettings report_stage(const char* id, double duration_s, double mass_lb, double flow_lb_s,
                                  double thrust_lbf, double ratio, int intervals, UnitFactors units) {
  StageSettings s;
  s.id = id;
  s.duration_s = duration_s;
  s.initial_mass_kg = mass_lb * units.kg_per_lb;
  s.mass_flow_kg_s = flow_lb_s * units.kg_per_lb;
  s.vacuum_thrust_n = thrust_lbf * units.n_per_lbf;
  s.thrust_ratio = ratio;
  s.diameter_m = 3.0;
  s.intervals = intervals;
  return s;
}

// Tilt windows are given as the report types them: (C, t0 from the stage's start, td).
inline MissionSettings report_mission(std::optional<TiltSettings> burn1_tilt, std::optional<TiltSettings> burn2_tilt,
                                      UnitFactors units = kExactUnits) {
  MissionSettings m;
  m.name = "report-vehicle";
  m.stages = {report_stage("burn1", 120, 400000, 2200, 665000, 1.15, 40, units),
              report_stage("coast1", 10, 136000, 0, 0, 1.15, 10, units),
              report_stage("burn2", 150, 120000, 700, 220000, 1.0, 10, units),
              report_stage("coast2", 10, 10000, 0, 0, 1.0, 10, units)};
  m.stages[0].tilt = burn1_tilt;
  m.stages[2].tilt = burn2_tilt;
  return m;
}

inline TargetSettings psi_target(std::size_t stage_index, StageField field, double g1, double g2) {
  TargetSettings t;
  t.vary = {{"", {stage_index, field}, g1, 2e-6}};
  t.second_guess = g2;
  t.at_stage_index = 3;
  t.goals = {{GoalKind::flight_path_angle, 0.0, 1e-6, {}}};
  return t;
}

}  // namespace ascent::testing
