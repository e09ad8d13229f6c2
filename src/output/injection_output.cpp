#include "output/injection_output.h"

#include <cmath>
#include <iterator>

#include <fmt/format.h>

#include "output/csv_number.h"
#include "output/text_table.h"

namespace ascent {

void write_injection_json(JsonWriter& out, const Injection& injection, const LaunchSiteSettings& site,
                          const MissionSettings& mission, const Summary& summary) {
  out.begin_object();
  out.key("launch_azimuth_deg").value(degrees_for_output(injection.launch_azimuth_rad));
  out.key("latitude_deg").value(degrees_for_output(site.latitude_rad));
  out.key("rotation_stage").value(mission.stages.at(site.rotation_stage_index).id);
  out.key("rotation_altitude_km").value(summary.stages.at(site.rotation_stage_index).end.altitude_m / 1000.0);
  out.key("rotation_speed_km_s").value(injection.rotation_speed_m_s / 1000.0);
  out.key("inertial_speed_km_s").value(injection.inertial_speed_m_s / 1000.0);
  out.key("inertial_flight_path_angle_rad").value(injection.inertial_flight_path_angle_rad);
  out.key("inertial_azimuth_deg").value(degrees_for_output(injection.inertial_azimuth_rad));
  out.key("inclination_deg").value(degrees_for_output(injection.inclination_rad));
  out.key("semi_major_axis_km").value(injection.semi_major_axis_m / 1000.0);
  out.key("eccentricity").value(injection.eccentricity);
  out.key("perigee_altitude_km").value(injection.perigee_altitude_m / 1000.0);
  out.key("apogee_altitude_km").value(injection.apogee_altitude_m / 1000.0);  // null for an escape
  out.key("period_s").value(injection.period_s);                              // null unless closed
  out.key("orbit").value(orbit_kind_name(injection.orbit));
  out.key("note").value(kInjectionNote);
  out.end_object();
}

std::string injection_table_csv(const Summary& summary) {
  std::string out =
      "launch_azimuth_deg,inertial_speed_km_s,inertial_flight_path_angle_rad,inertial_azimuth_deg,inclination_deg,"
      "semi_major_axis_km,eccentricity,perigee_altitude_km,apogee_altitude_km,period_s,orbit,rotation_speed_km_s\n";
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
    out += line + '\n';
  }
  return out;
}

std::string injection_text(const Summary& summary, const MissionSettings& mission) {
  if (summary.injections.empty() || !mission.launch_site) return {};
  const LaunchSiteSettings& site = *mission.launch_site;
  std::string out = fmt::format(
      "injection, latitude {} deg, rotation speed {:.6f} km/s taken at the end of {} ({:.4f} km)\n  {}.\n",
      degrees_for_output(site.latitude_rad), summary.injections.front().rotation_speed_m_s / 1000.0,
      mission.stages.at(site.rotation_stage_index).id,
      summary.stages.at(site.rotation_stage_index).end.altitude_m / 1000.0, kInjectionNote);
  using Align = TextTable::Align;
  TextTable table({{"launch azimuth (deg)"},
                   {"speed (km/s)"},
                   {"flight-path angle (rad)"},
                   {"azimuth (deg)"},
                   {"inclination (deg)"},
                   {"perigee (km)"},
                   {"apogee (km)"},
                   {"period (s)"},
                   {"orbit", Align::left}});
  // Fixed decimals keep the columns aligned; summary.json and injection-table.csv keep every
  // digit (degrees to 12 significant digits, see degrees_for_output).
  const auto fixed = [](double value, int decimals) {
    return std::isfinite(value) ? fmt::format("{:.{}f}", value, decimals) : std::string("-");
  };
  for (const Injection& i : summary.injections) {
    table.add_row({fmt::format("{}", degrees_for_output(i.launch_azimuth_rad)), fixed(i.inertial_speed_m_s / 1000.0, 6),
                   fixed(i.inertial_flight_path_angle_rad, 9), fixed(degrees_for_output(i.inertial_azimuth_rad), 4),
                   fixed(degrees_for_output(i.inclination_rad), 4), fixed(i.perigee_altitude_m / 1000.0, 3),
                   fixed(i.apogee_altitude_m / 1000.0, 3), fixed(i.period_s, 2), orbit_kind_name(i.orbit)});
  }
  out += table.render("  ");
  return out;
}

}  // namespace ascent
