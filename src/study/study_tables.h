// The integrator study (study/integrator_study.h) of one mission, measured and printed as the
// markdown the README's accuracy section shows.
#pragma once

#include <string>
#include <vector>

#include "settings/mission_settings.h"
#include "study/integrator_study.h"

namespace ascent {

struct StudyRow {
  StudyRun run;        // the mission solved with the method
  StudyFlight flight;  // one flight with the reference's converged values
  double target_error = 0.0;       // |C - C_ref| / |C_ref| of the first target
  double solved_error = 0.0;       // final_state_error of the solved mission's final state
  double fixed_error = 0.0;        // final_state_error of the fixed-value flight
  double observed_order = 0.0;     // rk4: log2 of the fixed-value error ratio to the mesh with half the
                                   // intervals (NaN for the report's mesh and for dopri5)
};

struct MissionStudy {
  std::string title;  // "Run 1 (missions/rally6/problem-1.yaml)"
  StudyRun reference;
  StudyFlight reference_flight;
  std::vector<StudyRow> rows;  // in the order of study_methods()
};

// Solves and flies the mission with every method of study_methods() and with the reference
// (std::runtime_error if the reference solve fails: there is nothing to measure against);
// `repeats` > 0 times each fixed-value flight (the best of that many). `progress`, if set, is
// called with each method's label before it runs.
MissionStudy run_mission_study(const MissionSettings& mission, const std::string& title, int repeats,
                               void (*progress)(const std::string& label) = nullptr);

// The table of one mission, then the lines that read it (what the report's mesh costs, where
// fourth order holds, which method reaches 1e-8 first).
std::string study_markdown(const MissionStudy& study, bool with_times);

// The row of the least RHS evaluations per flight among rows whose fixed-value error is at most
// `error` and whose method satisfies `pick`; null if none.
const StudyRow* cheapest_within(const MissionStudy& study, double error, bool (*pick)(const StudyMethod&));

}  // namespace ascent
