#include "output/trajectory_csv.h"

#include <stdexcept>

#include <fmt/format.h>

#include "output/csv_number.h"

namespace ascent {

std::string_view trajectory_csv_header() {
  // The contract's thirteen columns, then the extras: the velocity budget so far and the sensed
  // acceleration (solve/solve_mission.h, TrajectoryRow).
  return "stage,time_s,speed_km_s,flight_path_angle_rad,altitude_km,range_km,mass_kg,alpha_rad,thrust_n,"
         "drag_n,lift_n,mach,dynamic_pressure_pa,"
         "ideal_delta_v_km_s,gravity_loss_km_s,drag_loss_km_s,steering_loss_km_s,back_pressure_loss_km_s,"
         "acceleration_g";
}

std::string format_trajectory_row(const TrajectoryRow& row, std::string_view stage_id) {
  fmt::memory_buffer line;
  // Stage ids match [a-z][a-z0-9_]*, so the column never needs CSV quoting.
  line.append(stage_id);
  append_csv_state(line, row.state);
  append_csv_number(line, row.alpha_rad);
  append_csv_number(line, row.thrust_n);
  append_csv_number(line, row.drag_n);
  append_csv_number(line, row.lift_n);
  append_csv_number(line, row.mach);
  append_csv_number(line, row.dynamic_pressure_pa);
  append_csv_number(line, row.ideal_delta_v_m_s / 1000.0);
  append_csv_number(line, row.gravity_loss_m_s / 1000.0);
  append_csv_number(line, row.drag_loss_m_s / 1000.0);
  append_csv_number(line, row.steering_loss_m_s / 1000.0);
  append_csv_number(line, row.back_pressure_loss_m_s / 1000.0);
  append_csv_number(line, row.acceleration_g);
  return fmt::to_string(line);
}

TrajectoryCsvWriter::TrajectoryCsvWriter(std::ostream& out, std::vector<std::string> stage_ids)
    : out_(out), stage_ids_(std::move(stage_ids)) {
  out_ << trajectory_csv_header() << '\n';
}

void TrajectoryCsvWriter::write(const TrajectoryRow& row) {
  if (row.stage_index >= stage_ids_.size()) {
    throw std::logic_error(fmt::format("trajectory row for stage {} of {}", row.stage_index, stage_ids_.size()));
  }
  out_ << format_trajectory_row(row, stage_ids_[row.stage_index]) << '\n';
}

}  // namespace ascent
