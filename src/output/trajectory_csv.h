// trajectory.csv: one row per TrajectoryRow of the final flight. SI inside, km and km/s at this
// boundary, numbers shortest round-trip (locale-free), non-finite values as empty fields.
#pragma once

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "solve/solve_mission.h"

namespace ascent {

// The header line, without the newline; the contract fixes these columns and their order. The
// 3-D model (flight: rotating_earth) adds its columns at the end; a planar file has none of them.
std::string_view trajectory_csv_header(FlightModel model = FlightModel::planar, bool guided = false);

// One data line, without the newline; `stage_id` fills the `stage` column.
std::string format_trajectory_row(const TrajectoryRow& row, std::string_view stage_id,
                                  FlightModel model = FlightModel::planar, bool guided = false);

// Streams rows to `out` as they arrive, so a long flight never sits in memory.
class TrajectoryCsvWriter {
 public:
  // Writes the header at once; `stage_ids` maps TrajectoryRow::stage_index to the stage column.
  // `guided`: a guided mission's columns (time to go, thrust axis) after the 3-D ones.
  TrajectoryCsvWriter(std::ostream& out, std::vector<std::string> stage_ids, FlightModel model = FlightModel::planar,
                      bool guided = false);
  void write(const TrajectoryRow& row);

 private:
  std::ostream& out_;
  std::vector<std::string> stage_ids_;
  FlightModel model_;
  bool guided_ = false;
};

}  // namespace ascent
