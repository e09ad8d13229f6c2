// A 3-D run's trajectory.csv read back as the points of its ground track, for `ascent export`:
// every row a point, in order, grouped into the runs of consecutive rows of one stage (a stage
// boundary appears twice in trajectory.csv, as the last row of one stage and the first of the
// next, so the lines join).
#pragma once

#include <string>
#include <vector>

#include "report/csv_records.h"

namespace ascent::report {

struct TrackPoint {
  double time_s = 0.0;
  double longitude_deg = 0.0;  // as trajectory.csv writes them: geocentric, east and north positive
  double latitude_deg = 0.0;
  double height_m = 0.0;       // altitude_km · 1000, above the spherical Earth the flight model flies
};

struct TrackStage {
  std::string id;
  std::vector<TrackPoint> points;  // at least one
};

// The stages of `table` (trajectory.csv), in the order flown. Throws InputError: for a planar
// run's trajectory (no latitude_deg and longitude_deg columns: it has no ground track), a missing
// column, or a field that is not a number (file, line and column).
std::vector<TrackStage> ground_track(const CsvTable& table);

}  // namespace ascent::report
