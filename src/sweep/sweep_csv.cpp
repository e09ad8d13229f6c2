#include "sweep/sweep_csv.h"

#include <cmath>
#include <iterator>

#include <fmt/format.h>

#include "output/csv_number.h"
#include "output/degrees_output.h"

namespace ascent::sweep {

void append_csv_field(std::string& out, std::string_view field) {
  if (field.find_first_of(",\"\r\n") == std::string_view::npos) {
    out.append(field);
    return;
  }
  out.push_back('"');
  for (char c : field) {
    if (c == '"') out.push_back('"');
    out.push_back(c);
  }
  out.push_back('"');
}

std::size_t result_value_columns(const MissionSettings& mission) {
  if (mission.optimize) return 1 + mission.optimize->vary.size();
  std::size_t columns = 0;
  for (const TargetSettings& t : mission.targets) columns += t.vary.size();
  return columns;
}

void result_values(const Summary& summary, const MissionSettings& mission, std::vector<double>& values) {
  values.clear();
  if (mission.optimize && summary.optimization) {
    values.push_back(summary.optimization->objective_value);
    for (const OptimizationVariable& v : summary.optimization->variables) values.push_back(v.value);
  } else {
    for (const TargetResult& target : summary.targets) values.insert(values.end(), target.values.begin(), target.values.end());
  }
  // The header fixes the row's width; a summary that does not fill it leaves the rest empty.
  values.resize(result_value_columns(mission), std::nan(""));
}

void orbit_values(const Summary& summary, CaseOutcome& outcome) {
  outcome.inertial_speed_m_s = summary.final ? summary.final->inertial_speed_m_s : StateRecord::none;
  if (summary.injections.empty()) {
    outcome.perigee_altitude_m = outcome.apogee_altitude_m = outcome.inclination_rad = StateRecord::none;
    return;
  }
  const Injection& orbit = summary.injections.front();  // the 3-D model's one: flown, not corrected
  outcome.perigee_altitude_m = orbit.perigee_altitude_m;
  outcome.apogee_altitude_m = orbit.apogee_altitude_m;
  outcome.inclination_rad = orbit.inclination_rad;
}

std::string sweep_csv_header(const MissionSettings& mission, const SweepPlan& plan) {
  std::string header = "case";
  for (const VarySpec& column : plan.columns) {
    header.push_back(',');
    append_csv_field(header, column.path.text);
  }
  header += ",status,reason";
  if (mission.optimize) {
    header += ",objective_value";
    for (const OptimizeVariable& v : mission.optimize->vary) {
      header.push_back(',');
      append_csv_field(header, "value_" + v.path);
    }
  }
  for (std::size_t k = 0; k < mission.targets.size(); ++k) {
    const TargetSettings& t = mission.targets[k];
    if (t.method == TargetMethod::secant) {
      header += fmt::format(",target{}_value", k + 1);
    } else {
      for (std::size_t j = 0; j < t.vary.size(); ++j) header += fmt::format(",target{}_value_{}", k + 1, j + 1);
    }
  }
  header += ",final_time_s,final_speed_km_s,final_flight_path_angle_rad,final_altitude_km,final_range_km";
  header += ",final_mass_kg";  // the extras
  if (has_orbit_columns(mission)) {
    header += ",final_inertial_speed_km_s,final_perigee_altitude_km,final_apogee_altitude_km,final_inclination_deg";
  }
  if (mission.guidance) {
    header += ",cutoff_time_s,propellant_remaining_kg,perigee_error_km,apogee_error_km,inclination_error_deg";
  }
  header += '\n';
  return header;
}

void append_sweep_row(std::string& out, std::uint64_t case_number, const std::vector<double>& values,
                      std::size_t target_count, const CaseOutcome& outcome) {
  fmt::format_to(std::back_inserter(out), "{}", case_number);
  for (double value : values) append_csv_number(out, value);
  out += outcome.ok ? ",ok," : ",failed,";
  append_csv_field(out, outcome.reason);
  if (outcome.ok) {
    for (double value : outcome.target_values) append_csv_number(out, value);
    append_csv_state(out, outcome.final);
    if (outcome.orbit_columns) {
      append_csv_number(out, outcome.inertial_speed_m_s / 1000.0);
      append_csv_number(out, outcome.perigee_altitude_m / 1000.0);
      append_csv_number(out, outcome.apogee_altitude_m / 1000.0);
      append_csv_number(out, degrees_for_output(outcome.inclination_rad));  // as summary.json writes it
    }
  } else {
    // Every value column empty: the targets', the five final ones, the extra and the orbit's.
    out.append(target_count + 6 + (outcome.orbit_columns ? 4 : 0), ',');
  }
  if (outcome.guided) {
    if (outcome.ok && outcome.guidance) {
      const GuidanceSummary& g = *outcome.guidance;
      append_csv_number(out, g.cutoff_time_s);
      append_csv_number(out, g.propellant_remaining_kg);
      append_csv_number(out, g.perigee_error_m / 1000.0);
      append_csv_number(out, g.apogee_error_m / 1000.0);
      append_csv_number(out, g.inclination_error_rad * 180.0 / M_PI);
    } else {
      out.append(5, ',');
    }
  }
  out.push_back('\n');
}

}  // namespace ascent::sweep
