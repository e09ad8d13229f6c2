#include "output/injection_output.h"

#include <cmath>
#include <iterator>

#include <fmt/format.h>

#include "output/csv_number.h"
#include "output/text_table.h"

namespace ascent {

std::string_view injection_note(const Injection& injection) {
  return injection.flown ? kFlownInjectionNote : kInjectionNote;
}

void write_orbit_keys(JsonWriter& out, const Injection& injection) {
  out.key("inertial_speed_km_s").value(injection.inertial_speed_m_s / 1000.0);
  out.key("inertial_flight_path_angle_rad").value(injection.inertial_flight_path_angle_rad);
  out.key("inertial_azimuth_deg").value(degrees_for_output(injection.inertial_azimuth_rad));
  out.key("inclination_deg").value(degrees_for_output(injection.inclination_rad));
  // The post-hoc correction has no node or perigee direction; a flown state has them (or null).
  if (injection.flown) {
    out.key("raan_deg").value(degrees_for_output(injection.raan_rad));
    out.key("argument_of_perigee_deg").value(degrees_for_output(injection.argument_of_perigee_rad));
    out.key("true_anomaly_deg").value(degrees_for_output(injection.true_anomaly_rad));
  }
  out.key("semi_major_axis_km").value(injection.semi_major_axis_m / 1000.0);
  out.key("eccentricity").value(injection.eccentricity);
  out.key("perigee_altitude_km").value(injection.perigee_altitude_m / 1000.0);
  out.key("apogee_altitude_km").value(injection.apogee_altitude_m / 1000.0);  // null for an escape
  out.key("period_s").value(injection.period_s);                              // null unless closed
  out.key("orbit").value(orbit_kind_name(injection.orbit));
}

void write_injection_json(JsonWriter& out, const Injection& injection, const LaunchSiteSettings& site,
                          const MissionSettings& mission, const Summary& summary) {
  out.begin_object();
  out.key("launch_azimuth_deg").value(degrees_for_output(injection.launch_azimuth_rad));
  out.key("latitude_deg").value(degrees_for_output(site.latitude_rad));
  if (injection.flown) {
    out.key("longitude_deg").value(degrees_for_output(site.longitude_rad));
  } else {
    out.key("rotation_stage").value(mission.stages.at(site.rotation_stage_index).id);
    out.key("rotation_altitude_km").value(summary.stages.at(site.rotation_stage_index).end.altitude_m / 1000.0);
    out.key("rotation_speed_km_s").value(injection.rotation_speed_m_s / 1000.0);
  }
  write_orbit_keys(out, injection);
  out.key("note").value(injection_note(injection));
  out.end_object();
}

std::string injection_table_csv(const Summary& summary) {
  // A flown injection also has the orbit's orientation, after the planar table's columns.
  const bool flown = summary.flight_model == FlightModel::rotating_earth;
  std::string out =
      "launch_azimuth_deg,inertial_speed_km_s,inertial_flight_path_angle_rad,inertial_azimuth_deg,inclination_deg,"
      "semi_major_axis_km,eccentricity,perigee_altitude_km,apogee_altitude_km,period_s,orbit,rotation_speed_km_s";
  out += flown ? ",raan_deg,argument_of_perigee_deg,true_anomaly_deg\n" : "\n";
  for (const Injection& i : summary.injections) {
    std::string line = fmt::format("{}", degrees_for_output(i.launch_azimuth_rad));
    append_csv_number(line, i.inertial_speed_m_s / 1000.0);
    append_csv_number(line, i.inertial_flight_path_angle_rad);
    append_csv_number(line, degrees_for_output(i.inertial_azimuth_rad));
    append_csv_number(line, degrees_for_output(i.inclination_rad));
    append_csv_number(line, i.semi_major_axis_m / 1000.0);
    append_csv_number(line, i.eccentricity);
    append_csv_number(line, i.perigee_altitude_m / 1000.0);
    append_csv_number(line, i.apogee_altitude_m / 1000.0);
    append_csv_number(line, i.period_s);
    line += ',';
    line += orbit_kind_name(i.orbit);
    append_csv_number(line, i.rotation_speed_m_s / 1000.0);
    if (flown) {
      append_csv_number(line, degrees_for_output(i.raan_rad));
      append_csv_number(line, degrees_for_output(i.argument_of_perigee_rad));
      append_csv_number(line, degrees_for_output(i.true_anomaly_rad));
    }
    out += line + '\n';
  }
  return out;
}

std::string injection_text(const Summary& summary, const MissionSettings& mission) {
  if (summary.injections.empty() || !mission.launch_site) return {};
  const LaunchSiteSettings& site = *mission.launch_site;
  const bool flown = summary.flight_model == FlightModel::rotating_earth;
  std::string out =
      flown ? fmt::format("injection, latitude {} deg, longitude {} deg\n  {}.\n", degrees_for_output(site.latitude_rad),
                          degrees_for_output(site.longitude_rad), kFlownInjectionNote)
            : fmt::format(
                  "injection, latitude {} deg, rotation speed {:.6f} km/s taken at the end of {} ({:.4f} km)\n  {}.\n",
                  degrees_for_output(site.latitude_rad), summary.injections.front().rotation_speed_m_s / 1000.0,
                  mission.stages.at(site.rotation_stage_index).id,
                  summary.stages.at(site.rotation_stage_index).end.altitude_m / 1000.0, kInjectionNote);
  using Align = TextTable::Align;
  std::vector<TextTable::Column> columns = {{"launch azimuth (deg)"},      {"speed (km/s)"}, {"flight-path angle (rad)"},
                                            {"azimuth (deg)"},             {"inclination (deg)"}};
  if (flown) {
    for (const char* angle : {"raan (deg)", "arg. of perigee (deg)", "true anomaly (deg)"}) columns.push_back({angle});
  }
  for (const char* rest : {"perigee (km)", "apogee (km)", "period (s)"}) columns.push_back({rest});
  columns.push_back({"orbit", Align::left});
  TextTable table(std::move(columns));
  // Fixed decimals keep the columns aligned; summary.json and injection-table.csv keep every
  // digit (degrees to 12 significant digits, see degrees_for_output).
  const auto fixed = [](double value, int decimals) {
    return std::isfinite(value) ? fmt::format("{:.{}f}", value, decimals) : std::string("-");
  };
  for (const Injection& i : summary.injections) {
    std::vector<std::string> cells = {
        fmt::format("{}", degrees_for_output(i.launch_azimuth_rad)), fixed(i.inertial_speed_m_s / 1000.0, 6),
        fixed(i.inertial_flight_path_angle_rad, 9), fixed(degrees_for_output(i.inertial_azimuth_rad), 4),
        fixed(degrees_for_output(i.inclination_rad), 4)};
    if (flown) {
      for (double angle : {i.raan_rad, i.argument_of_perigee_rad, i.true_anomaly_rad}) {
        cells.push_back(fixed(degrees_for_output(angle), 4));
      }
    }
    for (std::string cell : {fixed(i.perigee_altitude_m / 1000.0, 3), fixed(i.apogee_altitude_m / 1000.0, 3),
                             fixed(i.period_s, 2), std::string(orbit_kind_name(i.orbit))}) {
      cells.push_back(std::move(cell));
    }
    table.add_row(std::move(cells));
  }
  out += table.render("  ");
  return out;
}

}  // namespace ascent
