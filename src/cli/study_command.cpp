#include "cli/study_command.h"

#include <cstdio>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "base/input_error.h"
#include "cli/default_missions.h"
#include "cli/exit_status.h"
#include "loader/load_mission.h"
#include "study/study_tables.h"

namespace ascent {

namespace {

void show_progress(const std::string& label) { fmt::print(stderr, "  {}\n", label); }

}  // namespace

CLI::App* add_study_command(CLI::App& app, StudyOptions& options) {
  CLI::App* command = app.add_subcommand(
      "study", "Compare the integrators on missions with targets: convergence and work-precision tables (markdown)");
  command->add_option("MISSION", options.missions,
                      "Missions with a target (default: the report's Run 1 and Run 2, "
                      "missions/rally6/problem-1.yaml and problem-2.yaml, from the working directory or else "
                      "from the installed share/ascent)");
  command->add_option("--repeats", options.repeats, "Time each flight this many times, keeping the best; 0: no times")
      ->check(CLI::Range(0, 1000));
  return command;
}

int run_study(StudyOptions options) {
  if (options.missions.empty()) {
    options.missions = find_default_study_missions(std::filesystem::current_path(), installed_data_folder());
  }
  std::vector<MissionSettings> missions;
  for (const std::string& file : options.missions) {
    missions.push_back(load_mission_file(file));
    if (missions.back().targets.empty()) {
      throw InputError(InputError::Kind::semantic, file, 0, 0, "targets", "a mission without targets",
                       "a mission with at least one target (the study compares converged values)");
    }
  }
  std::string out;
  for (std::size_t i = 0; i < missions.size(); ++i) {
    fmt::print(stderr, "study of {}:\n", options.missions[i]);
    try {
      const MissionStudy study = run_mission_study(
          missions[i], fmt::format("{} (`{}`)", missions[i].name, options.missions[i]), options.repeats, show_progress);
      out += study_markdown(study, options.repeats > 0) + "\n";
    } catch (const std::runtime_error& failed) {
      print_error(failed.what());
      return exit_failed;
    }
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return exit_ok;
}

}  // namespace ascent
