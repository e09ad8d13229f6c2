#include "output/text_report.h"

#include <fmt/format.h>

#include "output/failure_message.h"
#include "output/guidance_report.h"
#include "output/injection_output.h"
#include "output/optimization_report.h"
#include "loader/si_units.h"
#include "output/text_table.h"
#include "output/vehicle_report.h"

namespace ascent {
namespace {

// "12 rad/s", or "12" for a dimensionless value. Shortest round-trip, so a value can be pasted
// back into a mission file unchanged.
std::string with_unit(double value, const char* unit) {
  return *unit ? fmt::format("{} {}", value, unit) : fmt::format("{}", value);
}

std::string header_with_unit(const char* name, const char* unit) {
  return *unit ? fmt::format("{} ({})", name, unit) : std::string(name);
}

// A goal as the mission gave it: an angle written in degrees in degrees (40 deg, not
// 0.6981317007977318 rad), lengths and speeds in the burnout table's units (185.2 km, not
// 185200 m). The residuals below stay SI.
std::string goal_text(const TargetGoal& goal) {
  if (goal.kind == GoalKind::flight_path_angle && goal.written_unit == "deg") {
    return with_unit(degrees_for_output(goal.value), "deg");
  }
  const ReportValue shown = in_report_units(goal.kind, goal.value);
  return with_unit(shown.value, shown.unit);
}

void append_target(std::string& out, std::size_t index, const TargetResult& result, const MissionSettings& mission) {
  // The summary lists the targets attempted, in the mission's order, so index i is targets[i].
  const TargetSettings* target = index < mission.targets.size() ? &mission.targets[index] : nullptr;
  const auto value_unit = [&](std::size_t j) { return target ? si_unit(target->vary.at(j).parameter.field) : ""; };
  const auto residual_unit = [&](std::size_t i) { return target ? si_unit(target->goals.at(i).kind) : ""; };
  const bool several = result.several;

  out += fmt::format("target {}: vary {}", index + 1, several ? "[" + vary_text(result) + "]" : vary_text(result));
  if (target && target->at_stage_index < mission.stages.size()) {
    std::string goals;
    for (std::size_t i = 0; i < target->goals.size(); ++i) {
      goals += fmt::format("{}{} = {}", i ? ", " : "", goal_name(target->goals[i].kind), goal_text(target->goals[i]));
    }
    out += fmt::format(" for {} at the end of {}", goals, mission.stages[target->at_stage_index].id);
  }
  out += '\n';

  // One variable: "value", "residual"; several: a column per path and per goal.
  std::vector<TextTable::Column> columns = {{"trial"}};
  for (std::size_t j = 0; j < result.values.size(); ++j) {
    columns.push_back({header_with_unit(several ? result.vary_paths[j].c_str() : "value", value_unit(j))});
  }
  for (std::size_t i = 0; i < result.residuals.size(); ++i) {
    const std::string name = several && target ? std::string(goal_name(target->goals.at(i).kind)) + " residual" : "residual";
    columns.push_back({header_with_unit(name.c_str(), residual_unit(i))});
  }
  TextTable iterates(std::move(columns));
  for (std::size_t k = 0; k < result.iterations.size(); ++k) {
    const TargetIterate& iterate = result.iterations[k];
    std::vector<std::string> cells = {fmt::format("{}", k + 1)};
    for (double v : iterate.values) cells.push_back(fmt::format("{}", v));
    for (std::size_t i = 0; i < iterate.residuals.size(); ++i) {
      // A failed trial has no residual: its first residual column says why (summary.json has the sentence).
      if (iterate.failure) {
        cells.push_back(i == 0 ? fmt::format("failed: {}", termination_name(*iterate.failure)) : "");
      } else {
        cells.push_back(fmt::format("{}", iterate.residuals[i]));
      }
    }
    iterates.add_row(std::move(cells));
  }
  out += iterates.render("  ");
  std::string values, residuals;
  for (std::size_t j = 0; j < result.values.size(); ++j) {
    values += fmt::format("{}{} = {}", j ? ", " : "", result.vary_paths[j], with_unit(result.values[j], value_unit(j)));
  }
  for (std::size_t i = 0; i < result.residuals.size(); ++i) {
    const std::string name = several && target ? std::string(goal_name(target->goals.at(i).kind)) + " " : "";
    residuals += fmt::format("{}{}{}", i ? ", " : "", name, with_unit(result.residuals[i], residual_unit(i)));
  }
  out += fmt::format("  {}: {}, residual{} {}\n", result.converged ? "converged" : "not converged", values,
                     several ? "s" : "", residuals);
}

void append_burnout_table(std::string& out, const Summary& summary) {
  using Align = TextTable::Align;
  const bool three_d = summary.flight_model == FlightModel::rotating_earth;
  std::vector<TextTable::Column> columns = {{"stage", Align::left}, {"time (s)"},    {"speed (km/s)"},
                                            {"flight-path angle (rad)"}, {"altitude (km)"}, {"range (km)"},
                                            {"mass (kg)"}};
  if (three_d) {
    for (const char* name : {"latitude (deg)", "longitude (deg)", "heading (deg)", "crossrange (km)",
                             "inertial speed (km/s)"}) {
      columns.push_back({name});
    }
  }
  TextTable table(std::move(columns));
  // Fixed decimals keep the columns aligned: 1 ms, 1 mm/s, 1 nrad, 0.1 m, 0.1 m, 10 g; in 3-D
  // 1e-6 deg (0.1 m on the ground), 0.1 m and 1 mm/s.
  const auto fixed = [](double value, int decimals) {
    return std::isfinite(value) ? fmt::format("{:.{}f}", value, decimals) : std::string("-");
  };
  for (const StageEnd& stage : summary.stages) {
    const StateRecord& s = stage.end;
    std::vector<std::string> cells = {stage.id,
                                      fmt::format("{:.3f}", s.time_s),
                                      fmt::format("{:.6f}", s.speed_m_s / 1000.0),
                                      fmt::format("{:.9f}", s.flight_path_angle_rad),
                                      fmt::format("{:.4f}", s.altitude_m / 1000.0),
                                      fmt::format("{:.4f}", s.range_m / 1000.0),
                                      fmt::format("{:.2f}", s.mass_kg)};
    if (three_d) {
      cells.push_back(fixed(degrees_for_output(s.latitude_rad), 6));
      cells.push_back(fixed(degrees_for_output(s.longitude_rad), 6));
      cells.push_back(fixed(degrees_for_output(s.heading_rad), 6));  // "-" where v_rel is vertical
      cells.push_back(fixed(s.crossrange_m / 1000.0, 4));
      cells.push_back(fixed(s.inertial_speed_m_s / 1000.0, 6));
    }
    table.add_row(std::move(cells));
  }
  out += table.render();
}

}  // namespace

std::string text_report(const Summary& summary, const MissionSettings& mission) {
  std::string out = summary.ok() ? fmt::format("{}: ok\n", summary.mission) : failure_message(summary) + '\n';
  for (std::size_t i = 0; i < summary.targets.size(); ++i) {
    out += '\n';
    append_target(out, i, summary.targets[i], mission);
  }
  out += '\n';
  if (summary.optimization) out += optimization_text(*summary.optimization, mission);
  out += vehicle_text(summary, mission);  // the capability and the derived stages, if any
  if (summary.stages.empty()) {
    out += "no burnout table: the final flight did not complete\n";
  } else {
    out += "burnout, at the end of each stage of motion\n";
    append_burnout_table(out, summary);
  }
  if (summary.guidance) out += '\n' + guidance_text(*summary.guidance);
  if (!summary.injections.empty()) out += '\n' + injection_text(summary, mission);
  return out;
}

}  // namespace ascent
