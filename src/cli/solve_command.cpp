#include "cli/solve_command.h"

#include <cstdio>
#include <fstream>
#include <optional>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "analysis/angle_of_attack_watch.h"
#include "cli/exit_status.h"
#include "cli/interrupt.h"
#include "cli/optimization_progress.h"
#include "cli/mission_warnings.h"
#include "cli/sweep_command.h"  // available_cpus()
#include "loader/load_mission.h"
#include "loader/mission_yaml.h"
#include "output/injection_output.h"
#include "output/iteration_log.h"
#include "output/output_folder.h"
#include "output/summary_json.h"
#include "output/text_report.h"
#include "output/trajectory_csv.h"
#include "output/vehicle_report.h"
#include "solve/resolved_settings.h"
#include "solve/solve_mission.h"

namespace ascent {
namespace {

std::vector<std::string> stage_ids(const MissionSettings& mission) {
  std::vector<std::string> ids;
  for (const StageSettings& stage : mission.stages) ids.push_back(stage.id);
  return ids;
}

}  // namespace

CLI::App* add_solve_command(CLI::App& app, SolveOptions& options) {
  CLI::App* command = app.add_subcommand("solve", "Validate, fly, converge every target, write the outputs");
  command->add_option("MISSION", options.mission, "Mission file (YAML); - reads standard input")->required();
  command
      ->add_option("--out", options.out, "Output folder, replaced atomically (default: out/<name>)")
      ->type_name("DIR")
      ->check(CLI::Validator([](std::string& dir) { return dir.empty() ? std::string("empty path") : std::string(); },
                             "", "non-empty"));
  // One PATH=VALUE per --set, so the mission file may follow it on the command line.
  command->add_option("--set", options.sets, "Override one value before validation; VALUE is a YAML scalar")
      ->type_name("PATH=VALUE")
      ->allow_extra_args(false);
  command->add_option("--format", options.format, "What stdout carries: the text report or the summary JSON")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  command
      ->add_option("--jobs", options.jobs,
                   "Threads flying an optimisation's finite differences (default: the CPUs this process may "
                   "use); the result is the same for every number")
      ->type_name("N")
      ->check(CLI::Range(1u, 4096u));
  return command;
}

int run_solve(const SolveOptions& options) {
  install_interrupt_handlers();
  std::vector<Override> overrides;
  for (const std::string& set : options.sets) overrides.push_back(parse_override(set));
  const MissionSettings mission = load_mission_file(options.mission, overrides);
  print_mission_warnings(mission);

  // Staged before any flight: an unwritable location must be exit 2 and cost no computing.
  StagedFolder folder(options.out.empty() ? std::filesystem::path("out") / mission.name
                                          : std::filesystem::path(options.out));
  // Rows stream into the staging folder; a failed flight's rows are dropped with the file.
  std::ofstream csv(folder.staged_file("trajectory.csv"), std::ios::binary);
  if (!csv) throw OutputError(fmt::format("cannot write trajectory.csv in {}", folder.staging().string()));
  TrajectoryCsvWriter trajectory(csv, stage_ids(mission), mission.flight.model, mission.guidance.has_value());

  SolveObservers observers;
  observers.on_trial = [&](const TrialEvent& trial) {
    // The target log; an optimiser's flights, if it reports any as trials, have no target to name.
    if (trial.target_index < mission.targets.size()) {
      for (const std::string& line : format_trial_lines(trial, vary_label(mission.targets[trial.target_index]))) {
        fmt::print(stderr, "{}\n", line);
      }
    }
    throw_if_interrupted();
  };
  observers.on_trajectory = [&](const TrajectoryRow& row) {
    trajectory.write(row);
    throw_if_interrupted();
  };
  std::size_t capability_trials = 0;
  observers.on_capability_trial = [&](const CapabilityTrial& trial) {
    fmt::print(stderr, "{}\n", capability_trial_line(++capability_trials, trial, *mission.capability));
    throw_if_interrupted();
  };
  std::optional<OptimizationProgressLog> optimization_log;
  if (mission.optimize) {
    optimization_log.emplace(*mission.optimize);
    observers.on_optimization_progress = [&](const OptimizationProgress& progress) {
      optimization_log->report(progress);
      throw_if_interrupted();
    };
  }
  observers.gradient_jobs = options.jobs > 0 ? options.jobs : available_cpus();
  const Summary summary = solve_mission(mission, observers);
  if (optimization_log && summary.optimization) optimization_log->finish(*summary.optimization);
  // Also here, should the solver have swallowed the exception: an interrupted run publishes nothing.
  throw_if_interrupted();

  csv.close();
  if (!summary.ok()) {
    folder.remove_file("trajectory.csv");  // a failed run leaves only its summary
  } else if (csv.fail()) {
    throw OutputError(fmt::format("cannot write trajectory.csv for '{}'", folder.target().string()));
  }
  const std::string json = summary_json(summary, mission);
  folder.write_file("summary.json", json);
  // One row per launch azimuth, beside the summary (whose `injection` is the first row).
  if (summary.ok() && !summary.injections.empty()) folder.write_file("injection-table.csv", injection_table_csv(summary));
  // The mission as flown, a regression case of its own; a failed run has no flight to give.
  if (summary.ok()) {
    folder.write_file(kResolvedMissionFile, resolved_mission_yaml(resolved_settings(mission, summary, folder.target())));
  }
  folder.commit();

  const std::string result = options.format == "json" ? json : text_report(summary, mission);
  std::fwrite(result.data(), 1, result.size(), stdout);
  std::fflush(stdout);
  for (const AngleOfAttackWarning& warning : summary.angle_of_attack_warnings) {
    print_error("warning: " + describe(warning));
  }
  const Outcome outcome = outcome_of(summary);
  if (!outcome.message.empty()) print_error(outcome.message);
  return outcome.exit_status;
}

}  // namespace ascent
