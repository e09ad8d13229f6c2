#include "cli/export_command.h"

#include <cstdint>
#include <filesystem>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "base/input_error.h"
#include "cli/atomic_file.h"
#include "cli/exit_status.h"
#include "report/csv_records.h"
#include "report/ground_track.h"
#include "report/track_export.h"
#include "report/utc_time.h"

namespace ascent {
namespace fs = std::filesystem;
namespace {

// The run's trajectory.csv; a folder without one is a run that failed (its summary.json says
// why) or not a run at all.
std::string trajectory_file(const std::string& run) {
  if (!fs::is_directory(run)) return run;  // a trajectory.csv named directly
  const fs::path folder(run);
  const fs::path file = folder / "trajectory.csv";
  if (fs::exists(file)) return file.string();
  const bool failed_run = fs::exists(folder / "summary.json");
  throw InputError(InputError::Kind::unreadable, run, 0, 0, "",
                   failed_run ? "a run without trajectory.csv (a failed run: see its summary.json)"
                              : "a folder without trajectory.csv",
                   "the output folder of a successful `ascent solve` of a 3-D mission");
}

// The document's name: the run folder's, as `solve --out` named it (out/<mission name> by default).
std::string run_name(const std::string& run) {
  fs::path path = fs::absolute(run).lexically_normal();
  if (!fs::is_directory(run)) path = path.parent_path();
  if (path.filename().empty()) path = path.parent_path();  // a trailing separator
  return path.filename().string();
}

}  // namespace

CLI::App* add_export_command(CLI::App& app, ExportOptions& options) {
  CLI::App* command = app.add_subcommand(
      "export", "A 3-D run's trajectory as a ground track for Google Earth (KML) or Cesium (CZML)");
  command->add_option("RUN_FOLDER", options.run, "The output folder of ascent solve (or its trajectory.csv)")
      ->required();
  command->add_option("--format", options.format, "kml or czml")->required()->check(CLI::IsMember({"kml", "czml"}));
  command->add_option("--epoch", options.epoch, "CZML: the UTC time of launch (t = 0)")
      ->type_name("YYYY-MM-DDTHH:MM:SSZ")
      ->capture_default_str();
  command->add_option("--out", options.out, "Write FILE (whole, or not at all) instead of standard output")
      ->type_name("FILE")
      ->check(CLI::Validator([](std::string& file) { return file.empty() ? std::string("empty path") : std::string(); },
                             "", "non-empty"));
  command->footer(
      "Examples:\n"
      "  ascent export out/due-east --format kml --out due-east.kml\n"
      "  ascent export out/due-east --format czml --epoch 2027-06-01T12:00:00Z --out due-east.czml\n"
      "\n"
      "Exit status: 0, or 2 for a planar or failed run, a bad --epoch or an --out that cannot be written.");
  return command;
}

int run_export(const ExportOptions& options) {
  // The epoch is checked first: a typo in it costs no reading.
  const std::int64_t epoch = report::parse_utc(options.epoch, "--epoch");
  const std::vector<report::TrackStage> stages = report::ground_track(report::read_csv_file(trajectory_file(options.run)));
  const std::string name = run_name(options.run);
  const std::string text =
      options.format == "kml" ? report::track_kml(stages, name) : report::track_czml(stages, name, epoch);
  if (options.out.empty()) {
    fmt::print("{}", text);
  } else {
    write_file_atomically(options.out, text);
  }
  return exit_ok;
}

}  // namespace ascent
