#include "output/trajectory_csv.h"

#include <stdexcept>

#include <fmt/format.h>

#include "output/csv_number.h"
#include "output/degrees_output.h"

namespace ascent {

namespace {

// The columns after `stage`, each with its value in the unit its name says: the contract's
// thirteen, then the extras (the velocity budget so far and the sensed acceleration). A new
// column is one line here (and its row in README's trajectory.csv table, which a test checks).
struct Column {
  std::string_view name;
  double (*value)(const TrajectoryRow&);
};
constexpr Column kColumns[] = {
    {"time_s", [](const TrajectoryRow& r) { return r.state.time_s; }},
    {"speed_km_s", [](const TrajectoryRow& r) { return r.state.speed_m_s / 1000.0; }},
    {"flight_path_angle_rad", [](const TrajectoryRow& r) { return r.state.flight_path_angle_rad; }},
    {"altitude_km", [](const TrajectoryRow& r) { return r.state.altitude_m / 1000.0; }},
    {"range_km", [](const TrajectoryRow& r) { return r.state.range_m / 1000.0; }},
    {"mass_kg", [](const TrajectoryRow& r) { return r.state.mass_kg; }},
    {"alpha_rad", [](const TrajectoryRow& r) { return r.alpha_rad; }},
    {"thrust_n", [](const TrajectoryRow& r) { return r.thrust_n; }},
    {"drag_n", [](const TrajectoryRow& r) { return r.drag_n; }},
    {"lift_n", [](const TrajectoryRow& r) { return r.lift_n; }},
    {"mach", [](const TrajectoryRow& r) { return r.mach; }},
    {"dynamic_pressure_pa", [](const TrajectoryRow& r) { return r.dynamic_pressure_pa; }},
    {"ideal_delta_v_km_s", [](const TrajectoryRow& r) { return r.ideal_delta_v_m_s / 1000.0; }},
    {"gravity_loss_km_s", [](const TrajectoryRow& r) { return r.gravity_loss_m_s / 1000.0; }},
    {"drag_loss_km_s", [](const TrajectoryRow& r) { return r.drag_loss_m_s / 1000.0; }},
    {"steering_loss_km_s", [](const TrajectoryRow& r) { return r.steering_loss_m_s / 1000.0; }},
    {"back_pressure_loss_km_s", [](const TrajectoryRow& r) { return r.back_pressure_loss_m_s / 1000.0; }},
    {"acceleration_g", [](const TrajectoryRow& r) { return r.acceleration_g; }},
};

// After those, in the 3-D model only (a planar file keeps its columns): where the vehicle is over
// the rotating Earth, and the ECI state itself. NaN (an empty field) where undefined, such as the
// heading of a vertical v_rel.
constexpr Column kColumns3d[] = {
    {"latitude_deg", [](const TrajectoryRow& r) { return degrees_for_output(r.state.latitude_rad); }},
    {"longitude_deg", [](const TrajectoryRow& r) { return degrees_for_output(r.state.longitude_rad); }},
    {"heading_deg", [](const TrajectoryRow& r) { return degrees_for_output(r.state.heading_rad); }},
    {"crossrange_km", [](const TrajectoryRow& r) { return r.state.crossrange_m / 1000.0; }},
    {"inertial_speed_km_s", [](const TrajectoryRow& r) { return r.state.inertial_speed_m_s / 1000.0; }},
    {"x_eci_km", [](const TrajectoryRow& r) { return r.state.position_m.x / 1000.0; }},
    {"y_eci_km", [](const TrajectoryRow& r) { return r.state.position_m.y / 1000.0; }},
    {"z_eci_km", [](const TrajectoryRow& r) { return r.state.position_m.z / 1000.0; }},
    {"vx_eci_km_s", [](const TrajectoryRow& r) { return r.state.velocity_m_s.x / 1000.0; }},
    {"vy_eci_km_s", [](const TrajectoryRow& r) { return r.state.velocity_m_s.y / 1000.0; }},
    {"vz_eci_km_s", [](const TrajectoryRow& r) { return r.state.velocity_m_s.z / 1000.0; }},
    {"impact_latitude_deg", [](const TrajectoryRow& r) { return degrees_for_output(r.impact_latitude_rad); }},
    {"impact_longitude_deg", [](const TrajectoryRow& r) { return degrees_for_output(r.impact_longitude_rad); }},
    {"rotation_loss_km_s", [](const TrajectoryRow& r) { return r.rotation_loss_m_s / 1000.0; }},
};

// After those, in a guided mission only: the time to go (empty outside guided burns) and the
// unit thrust axis in ECI, so a reader can re-fly the steering.
constexpr Column kColumnsGuided[] = {
    {"time_to_go_s", [](const TrajectoryRow& r) { return r.time_to_go_s; }},
    {"body_x_eci", [](const TrajectoryRow& r) { return r.body_axis.x; }},
    {"body_y_eci", [](const TrajectoryRow& r) { return r.body_axis.y; }},
    {"body_z_eci", [](const TrajectoryRow& r) { return r.body_axis.z; }},
};

bool three_d(FlightModel model) { return model == FlightModel::rotating_earth; }

std::string make_header(FlightModel model, bool guided) {
  std::string out = "stage";
  for (const Column& c : kColumns) out += "," + std::string(c.name);
  if (three_d(model)) {
    for (const Column& c : kColumns3d) out += "," + std::string(c.name);
  }
  if (guided) {
    for (const Column& c : kColumnsGuided) out += "," + std::string(c.name);
  }
  return out;
}

}  // namespace

std::string_view trajectory_csv_header(FlightModel model, bool guided) {
  static const std::string planar = make_header(FlightModel::planar, false);
  static const std::string rotating_earth = make_header(FlightModel::rotating_earth, false);
  static const std::string rotating_earth_guided = make_header(FlightModel::rotating_earth, true);
  if (guided && three_d(model)) return rotating_earth_guided;
  return three_d(model) ? rotating_earth : planar;
}

std::string format_trajectory_row(const TrajectoryRow& row, std::string_view stage_id, FlightModel model, bool guided) {
  fmt::memory_buffer line;
  // Stage ids match [a-z][a-z0-9_]*, so the column never needs CSV quoting.
  line.append(stage_id);
  for (const Column& c : kColumns) append_csv_number(line, c.value(row));
  if (three_d(model)) {
    for (const Column& c : kColumns3d) append_csv_number(line, c.value(row));
    if (guided) {
      for (const Column& c : kColumnsGuided) append_csv_number(line, c.value(row));
    }
  }
  return fmt::to_string(line);
}

TrajectoryCsvWriter::TrajectoryCsvWriter(std::ostream& out, std::vector<std::string> stage_ids, FlightModel model,
                                         bool guided)
    : out_(out), stage_ids_(std::move(stage_ids)), model_(model), guided_(guided) {
  out_ << trajectory_csv_header(model_, guided_) << '\n';
}

void TrajectoryCsvWriter::write(const TrajectoryRow& row) {
  if (row.stage_index >= stage_ids_.size()) {
    throw std::logic_error(fmt::format("trajectory row for stage {} of {}", row.stage_index, stage_ids_.size()));
  }
  out_ << format_trajectory_row(row, stage_ids_[row.stage_index], model_, guided_) << '\n';
}

}  // namespace ascent
