#include "study/rotation_study.h"

#include <cmath>
#include <filesystem>
#include <iterator>

#include <fmt/format.h>

#include "output/csv_number.h"
#include "solve/resolved_settings.h"
#include "solve/solve_mission.h"
#include "sweep/sweep_csv.h"

namespace ascent {

namespace {

constexpr double kPi = 3.14159265358979323846;
double degrees(double rad) { return rad * 180.0 / kPi; }
// The azimuth as typed: 30 deg comes back from rad as 29.999999999999996, so rounded to 1e-9 deg.
double azimuth_degrees(double rad) { return std::round(degrees(rad) * 1e9) / 1e9; }

// The five compared quantities of an injection, in the CSV's units and order.
struct Compared {
  double inertial_speed_km_s, inertial_flight_path_angle_deg, perigee_altitude_km, apogee_altitude_km,
      inclination_deg;
};

Compared compared(const Injection& i) {
  return {i.inertial_speed_m_s / 1000.0, degrees(i.inertial_flight_path_angle_rad), i.perigee_altitude_m / 1000.0,
          i.apogee_altitude_m / 1000.0, degrees(i.inclination_rad)};
}

double at(const Compared& c, int k) {
  switch (k) {
    case 0: return c.inertial_speed_km_s;
    case 1: return c.inertial_flight_path_angle_deg;
    case 2: return c.perigee_altitude_km;
    case 3: return c.apogee_altitude_km;
    default: return c.inclination_deg;
  }
}

constexpr int kQuantities = 5;
const char* const kNames[kQuantities] = {"inertial_speed_km_s", "inertial_flight_path_angle_deg",
                                         "perigee_altitude_km", "apogee_altitude_km", "inclination_deg"};

SolveObservers quiet() {
  SolveObservers o;
  o.final_flight_details = false;
  return o;
}

// The three cells of quantity k of a row: planar, flown, flown - planar (NaN: an empty cell).
void cells(const RotationStudyRow& row, int k, double out[3]) {
  const double nan = std::nan("");
  out[0] = at(compared(row.planar), k);
  out[1] = row.flown ? at(compared(*row.flown), k) : nan;
  out[2] = row.flown ? out[1] - out[0] : nan;
}

}  // namespace

const std::string& rotation_study_header() {
  static const std::string header = [] {
    std::string h = "azimuth_deg";
    for (const char* name : kNames) h += fmt::format(",planar_{0},flown_{0},delta_{0}", name);
    return h + ",flown_status";
  }();
  return header;
}

MissionSettings rotating_earth_mission(const MissionSettings& fixed, double azimuth_rad) {
  MissionSettings m = fixed;
  m.flight.model = FlightModel::rotating_earth;
  m.launch_site->azimuths_rad = {azimuth_rad};
  m.launch_site->azimuth_form = AzimuthForm::value;
  return m;
}

RotationStudy run_rotation_study(const MissionSettings& mission, const std::vector<double>& azimuths_rad,
                                 double tolerance) {
  if (mission.flight.model != FlightModel::planar) throw std::invalid_argument("run_rotation_study: a 3-D mission");
  if (!mission.launch_site) throw std::invalid_argument("run_rotation_study: a mission without a launch_site");
  if (azimuths_rad.empty()) throw std::invalid_argument("run_rotation_study: no azimuths");
  MissionSettings m = mission;
  m.expect.reset();
  // Exactly flown (issue 23): on the report's RK4 mesh the 3-D flight's mesh error is larger than
  // the difference the study measures (at 210 deg the mesh alone moved v_I by 1.46 km/s), so the
  // tilt is solved and both flights flown with dopri5, whatever the mission's integrator says.
  m.integrator.method = IntegratorMethod::dopri5;
  m.integrator.tolerance = tolerance;
  m.integrator.output_step_s.reset();
  m.launch_site->azimuths_rad = azimuths_rad;
  m.launch_site->azimuth_form = AzimuthForm::list;

  RotationStudy study;
  const Summary solved = solve_mission(m, quiet());
  if (!solved.ok()) throw RotationStudyFailed(fmt::format("the planar solve of {} failed: {}", m.name, solved.reason));
  study.fixed = m.targets.empty() && !m.capability ? m : resolved_settings(m, solved, std::filesystem::current_path());
  study.fixed.name = m.name;
  study.fixed.expect.reset();

  study.planar = solve_mission(study.fixed, quiet());
  if (!study.planar.ok() || study.planar.injections.size() != azimuths_rad.size()) {
    throw RotationStudyFailed(fmt::format("the planar flight of {} with its converged values failed: {}", m.name,
                                          study.planar.reason));
  }
  for (std::size_t k = 0; k < azimuths_rad.size(); ++k) {
    RotationStudyRow row;
    row.azimuth_rad = azimuths_rad[k];
    row.planar = study.planar.injections[k];
    const Summary flown = solve_mission(rotating_earth_mission(study.fixed, azimuths_rad[k]), quiet());
    if (flown.ok() && !flown.injections.empty()) {
      row.flown = flown.injections.front();
      row.flown_status = "ok";
    } else {
      row.flown_status = flown.reason.empty() ? std::string("failed") : flown.reason;
    }
    study.rows.push_back(std::move(row));
  }
  return study;
}

std::string rotation_study_csv(const std::vector<RotationStudyRow>& rows) {
  std::string out = rotation_study_header() + "\n";
  for (const RotationStudyRow& row : rows) {
    fmt::format_to(std::back_inserter(out), "{}", azimuth_degrees(row.azimuth_rad));
    for (int k = 0; k < kQuantities; ++k) {
      double c[3];
      cells(row, k, c);
      for (double v : c) append_csv_number(out, v);
    }
    out += ',';
    sweep::append_csv_field(out, row.flown_status);
    out += '\n';
  }
  return out;
}

std::string rotation_study_markdown(const std::vector<RotationStudyRow>& rows) {
  // Rounded for reading: km/s to the metre per second, km to 0.1 km, degrees to 1e-3 (the CSV
  // has every digit).
  const int decimals[kQuantities] = {4, 3, 1, 1, 3};
  std::string out = "| azimuth (deg)";
  // Short titles (v_I inertial speed, psi_I inertial flight-path angle, i inclination), each unit.
  const char* const titles[kQuantities] = {"v_I", "ψ_I", "perigee", "apogee", "i"};
  const char* const units[kQuantities] = {"km/s", "deg", "km", "km", "deg"};
  for (int k = 0; k < kQuantities; ++k) {
    out += fmt::format(" | {0} planar ({1}) | {0} flown ({1}) | Δ{0} ({1})", titles[k], units[k]);
  }
  out += " | 3-D flight |\n|";
  for (int k = 0; k < 1 + 3 * kQuantities; ++k) out += "---:|";
  out += "---|\n";
  for (const RotationStudyRow& row : rows) {
    out += fmt::format("| {}", azimuth_degrees(row.azimuth_rad));
    for (int k = 0; k < kQuantities; ++k) {
      double c[3];
      cells(row, k, c);
      for (int j = 0; j < 3; ++j) {
        if (std::isfinite(c[j])) {
          out += fmt::format(" | {}{:.{}f}", j == 2 && c[j] >= 0 ? "+" : "", c[j], decimals[k]);
        } else {
          out += " | ";
        }
      }
    }
    std::string status = row.flown_status;
    for (std::size_t p = status.find('|'); p != std::string::npos; p = status.find('|', p + 2)) status.replace(p, 1, "\\|");
    out += fmt::format(" | {} |\n", status);
  }
  return out;
}

}  // namespace ascent
