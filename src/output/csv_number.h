// One CSV number, as every CSV ascent writes has it (trajectory.csv, injection-table.csv, the
// sweep's rows, `ascent apogee`): a separating comma, then fmt's `{}`, the shortest form that reads
// back to the same double, whatever the locale; nothing for a non-finite value (an empty field).
#pragma once

#include <cmath>
#include <iterator>

#include <fmt/format.h>

#include "solve/summary.h"

namespace ascent {

// Buffer: std::string or fmt::memory_buffer.
template <class Buffer>
void append_csv_number(Buffer& line, double number) {
  line.push_back(',');
  if (std::isfinite(number)) fmt::format_to(std::back_inserter(line), "{}", number);
}

// A state's six columns as trajectory.csv and the sweep's rows print them: time_s, speed_km_s,
// flight_path_angle_rad, altitude_km, range_km, mass_kg (km divided at this boundary, as
// summary.json divides).
template <class Buffer>
void append_csv_state(Buffer& line, const StateRecord& s) {
  append_csv_number(line, s.time_s);
  append_csv_number(line, s.speed_m_s / 1000.0);
  append_csv_number(line, s.flight_path_angle_rad);
  append_csv_number(line, s.altitude_m / 1000.0);
  append_csv_number(line, s.range_m / 1000.0);
  append_csv_number(line, s.mass_kg);
}

}  // namespace ascent
