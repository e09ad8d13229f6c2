#include "report/ground_track.h"

#include <optional>

#include <fmt/format.h>

#include "base/input_error.h"

namespace ascent::report {

std::vector<TrackStage> ground_track(const CsvTable& table) {
  if (!table.column("latitude_deg") || !table.column("longitude_deg")) {
    throw InputError(InputError::Kind::semantic, table.file, 1, 1, "",
                     "a planar run's trajectory (no latitude_deg and longitude_deg columns), which has no ground track",
                     "the trajectory.csv of a 3-D run (flight: {model: rotating_earth})");
  }
  std::size_t columns[5];
  const char* const kNames[5] = {"stage", "time_s", "longitude_deg", "latitude_deg", "altitude_km"};
  for (std::size_t i = 0; i < 5; ++i) {
    const std::optional<std::size_t> c = table.column(kNames[i]);
    if (!c) {
      throw InputError(InputError::Kind::semantic, table.file, 1, 1, "", fmt::format("no '{}' column", kNames[i]),
                       "the columns of ascent's trajectory.csv");
    }
    columns[i] = *c;
  }
  const auto number = [&](const CsvRecord& record, std::size_t i) {
    const std::string& field = record.fields[columns[i]];
    const std::optional<double> x = parse_number(field);
    if (!x) {
      throw InputError(InputError::Kind::semantic, table.file, record.line, static_cast<int>(columns[i]) + 1, kNames[i],
                       fmt::format("\"{}\"", field), "a number");
    }
    return *x;
  };

  std::vector<TrackStage> stages;
  for (const CsvRecord& record : table.records) {
    const std::string& id = record.fields[columns[0]];
    if (stages.empty() || stages.back().id != id) stages.push_back({id, {}});
    stages.back().points.push_back({number(record, 1), number(record, 2), number(record, 3), number(record, 4) * 1000.0});
  }
  if (stages.empty()) {
    throw InputError(InputError::Kind::semantic, table.file, 0, 0, "", "a trajectory without rows", "a flown trajectory");
  }
  return stages;
}

}  // namespace ascent::report
