// `ascent export RUN_FOLDER --format kml|czml [--epoch 2027-01-01T00:00:00Z] [--out FILE]`: a 3-D
// run's trajectory.csv as a ground track for Google Earth (KML 2.2) or Cesium (CZML)
// (report/track_export.h). Stdout, or FILE written whole (cli/atomic_file.h). A planar run, which
// has no ground track, is exit 2.
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace ascent {

struct ExportOptions {
  std::string run;     // an output folder of `ascent solve`, or its trajectory.csv
  std::string format;  // kml or czml
  std::string epoch = "2027-01-01T00:00:00Z";  // CZML's t = 0 (launch)
  std::string out;     // empty: standard output
};

CLI::App* add_export_command(CLI::App& app, ExportOptions& options);

// Exit 0; throws InputError (exit 2) for a run that cannot be exported, OutputError for --out.
int run_export(const ExportOptions& options);

}  // namespace ascent
