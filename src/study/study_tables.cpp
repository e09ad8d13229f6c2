#include "study/study_tables.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace ascent {

namespace {

bool is_rk4(const StudyMethod& m) { return m.integrator.method == IntegratorMethod::rk4; }
bool is_dopri5(const StudyMethod& m) { return m.integrator.method == IntegratorMethod::dopri5; }

std::string error_text(double e) { return e == 0.0 ? "0" : fmt::format("{:.1e}", e); }

}  // namespace

MissionStudy run_mission_study(const MissionSettings& mission, const std::string& title, int repeats,
                               void (*progress)(const std::string& label)) {
  MissionStudy study;
  study.title = title;
  const StudyMethod reference = study_reference();
  if (progress) progress(reference.label + " (reference)");
  study.reference = solve_with(mission, reference);
  if (!study.reference.solved.ok() || study.reference.target_values.empty())
    throw std::runtime_error(mission.name + ": the reference solve failed: " + study.reference.solved.reason);
  const MissionSettings fixed = with_converged_values(mission, study.reference.solved);
  study.reference_flight = fly_with(fixed, reference);
  const double c_ref = study.reference.target_values.empty() ? std::nan("") : study.reference.target_values.front();

  for (const StudyMethod& method : study_methods()) {
    if (progress) progress(method.label);
    StudyRow row;
    row.run = solve_with(mission, method);
    row.flight = fly_with(fixed, method, repeats);
    row.target_error = row.run.target_values.empty() ? std::nan("")
                                                     : std::fabs(row.run.target_values.front() - c_ref) / std::fabs(c_ref);
    row.solved_error = row.run.solved.final ? final_state_error(*row.run.solved.final, *study.reference.solved.final)
                                            : std::nan("");
    // A flight that failed (ground impact, say) has no final state to measure.
    row.fixed_error = row.flight.outcome.termination == Termination::ok
                          ? final_state_error(row.flight.final, study.reference_flight.final)
                          : std::nan("");
    row.observed_order = std::nan("");
    if (is_rk4(method) && method.mesh_factor > 1) {
      const StudyRow& coarser = study.rows.back();  // the same kind of mesh with half the intervals
      row.observed_order = std::log2(coarser.fixed_error / row.fixed_error);
    }
    study.rows.push_back(std::move(row));
  }
  return study;
}

const StudyRow* cheapest_within(const MissionStudy& study, double error, bool (*pick)(const StudyMethod&)) {
  const StudyRow* best = nullptr;
  for (const StudyRow& row : study.rows) {
    if (!pick(row.run.method) || !(row.fixed_error <= error)) continue;
    if (!best || row.flight.outcome.counts.rhs_evaluations < best->flight.outcome.counts.rhs_evaluations) best = &row;
  }
  return best;
}

std::string study_markdown(const MissionStudy& study, bool with_times) {
  const double c_ref = study.reference.target_values.front();
  const StateRecord& y_ref = *study.reference.solved.final;
  std::string out = fmt::format("### {}\n\n", study.title);
  out += fmt::format(
      "Reference: {}, converged tilt amplitude {:.10e} rad/s, final altitude {:.6f} km, speed {:.7f} km/s, range "
      "{:.5f} km.\n\n",
      study.reference.method.label, c_ref, y_ref.altitude_m / 1000.0, y_ref.speed_m_s / 1000.0, y_ref.range_m / 1000.0);
  out += "| method | tilt amplitude (rad/s) | its error | final altitude (km) | altitude error (m) | final-state error "
         "| RHS evaluations per flight |";
  out += with_times ? " ms per flight |" : "";
  out += " error, fixed amplitude | observed order |\n";
  out += "|---|---:|---:|---:|---:|---:|---:|";
  out += with_times ? "---:|" : "";
  out += "---:|---:|\n";
  for (const StudyRow& row : study.rows) {
    const Summary& s = row.run.solved;
    if (!s.ok() || !s.final) {
      out += fmt::format("| {} | failed: {} |\n", row.run.method.label, s.reason);
      continue;
    }
    out += fmt::format("| {} | {:.9e} | {} | {:.6f} | {:.3g} | {} | {} |", row.run.method.label,
                       row.run.target_values.front(), error_text(row.target_error), s.final->altitude_m / 1000.0,
                       s.final->altitude_m - y_ref.altitude_m, error_text(row.solved_error),
                       row.flight.outcome.counts.rhs_evaluations);
    if (with_times) out += fmt::format(" {:.3f} |", row.flight.seconds * 1000.0);
    out += fmt::format(" {} | {} |\n", error_text(row.fixed_error),
                       std::isnan(row.observed_order) ? std::string() : fmt::format("{:.2f}", row.observed_order));
  }
  out += "\n";
  const StudyRow& report_mesh = study.rows.front();
  if (!report_mesh.run.solved.ok() || !report_mesh.run.solved.final || report_mesh.run.target_values.empty()) {
    out += fmt::format("The report's mesh failed: {}.\n", report_mesh.run.solved.reason);
  } else {
    out += fmt::format(
        "The report's mesh: tilt amplitude off by {} relative ({:.3g} rad/s), final altitude by {:.3g} m; flown with "
        "the reference's amplitude it misses the final state by {} (the target absorbs part of the mesh's error into "
        "the amplitude).\n",
        error_text(report_mesh.target_error), report_mesh.run.target_values.front() - c_ref,
        report_mesh.run.solved.final->altitude_m - y_ref.altitude_m, error_text(report_mesh.fixed_error));
  }
  const StudyRow* rk4 = cheapest_within(study, 1e-8, is_rk4);
  const StudyRow* dopri5 = cheapest_within(study, 1e-8, is_dopri5);
  const auto cheapest = [](const StudyRow* row, const char* none) {
    return row ? fmt::format("{} ({} RHS evaluations)", row->run.method.label, row->flight.outcome.counts.rhs_evaluations)
               : std::string(none);
  };
  out += fmt::format("Cheapest to reach 1e-8 at the reference's amplitude: {}; the cheapest RK4 mesh: {}.\n",
                     cheapest(dopri5, "no dopri5 tolerance of the table"), cheapest(rk4, "none of the table"));
  return out;
}

}  // namespace ascent
