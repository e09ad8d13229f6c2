#include "cli/run_cli.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "base/input_error.h"
#include "cli/apogee_command.h"
#include "cli/atmosphere_command.h"
#include "cli/check_command.h"
#include "cli/exit_status.h"
#include "cli/export_command.h"
#include "cli/help_footer.h"
#include "cli/interrupt.h"
#include "cli/rotation_study_command.h"
#include "cli/schema_command.h"
#include "cli/solve_command.h"
#include "cli/stats_command.h"
#include "cli/study_command.h"
#include "cli/sweep_command.h"
#include "cli/validate_command.h"
#include "output/output_folder.h"

namespace ascent {
namespace {

// "see 'ascent solve --help'" when the error is inside a command, else "see 'ascent --help'".
std::string help_hint(const CLI::App& app) {
  const std::vector<CLI::App*> commands = app.get_subcommands();
  if (!commands.empty()) return fmt::format("see 'ascent {} --help'", commands.front()->get_name());
  return "see 'ascent --help'";
}

}  // namespace

int run_cli(int argc, char** argv) {
  CLI::App app{"ascent: the RALLY 6 rocket-ascent program (1979), reproduced", "ascent"};
  app.set_version_flag("--version", "ascent " ASCENT_VERSION, "Print the version and exit");
  app.require_subcommand(0, 1);  // none is reported below, naming what was typed instead

  SolveOptions solve;
  SweepOptions sweep;
  CheckOptions check;
  ValidateOptions validate;
  CLI::App* solve_command = add_solve_command(app, solve);
  CLI::App* sweep_command = add_sweep_command(app, sweep);
  CLI::App* check_command = add_check_command(app, check);
  CLI::App* validate_command = add_validate_command(app, validate);
  SchemaOptions schema_options;
  CLI::App* schema_command = add_schema_command(app, schema_options);
  AtmosphereOptions atmosphere;
  CLI::App* atmosphere_command = add_atmosphere_command(app, atmosphere);
  StudyOptions study;
  CLI::App* study_command = add_study_command(app, study);
  ApogeeOptions apogee;
  CLI::App* apogee_command = add_apogee_command(app, apogee);
  RotationStudyOptions rotation_study;
  CLI::App* rotation_study_command = add_rotation_study_command(app, rotation_study);
  StatsOptions stats;
  CLI::App* stats_command = add_stats_command(app, stats);
  ExportOptions export_options;
  CLI::App* export_command = add_export_command(app, export_options);
  // Set after the commands so they stay strict: only the top level collects unknown words, so
  // that `ascent bogus` is reported as such rather than as a missing command.
  app.allow_extras();
  app.footer(top_level_help_footer());

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& help_or_version) {
    return app.exit(help_or_version);  // stdout, exit 0
  } catch (const CLI::ParseError& error) {
    print_error(fmt::format("{} ({})", error.what(), help_hint(app)));
    return exit_invalid_input;
  }
  const std::vector<std::string> unknown = app.remaining();  // by value: a reference would dangle
  if (!unknown.empty()) {
    const std::string& word = unknown.front();
    print_error(fmt::format("unknown {} '{}' (see 'ascent --help')", word.rfind('-', 0) == 0 ? "option" : "command", word));
    return exit_invalid_input;
  }

  try {
    const auto run = [&]() -> std::optional<int> {
      if (solve_command->parsed()) return run_solve(solve);
      if (sweep_command->parsed()) return run_sweep(sweep);
      if (check_command->parsed()) return run_check(check);
      if (validate_command->parsed()) return run_validate(validate);
      if (schema_command->parsed()) return run_schema(schema_options);
      if (atmosphere_command->parsed()) return run_atmosphere(atmosphere);
      if (study_command->parsed()) return run_study(study);
      if (apogee_command->parsed()) return run_apogee(apogee);
      if (rotation_study_command->parsed()) return run_rotation_study_command(rotation_study);
      if (stats_command->parsed()) return run_stats(stats);
      if (export_command->parsed()) return run_export(export_options);
      return std::nullopt;
    };
    if (const std::optional<int> status = run()) {
      // Rows or a report lost on the way out (a full disk, a closed pipe's reader gone) must not
      // pass as success: a sweep's or a check's output is its result.
      if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
        print_error(fmt::format("cannot write standard output: {}", std::strerror(errno)));
        return exit_invalid_input;
      }
      return *status;
    }
  } catch (const InputError& error) {
    print_error(error.what());
    return exit_invalid_input;
  } catch (const OutputError& error) {
    print_error(error.what());
    return exit_invalid_input;
  } catch (const Interrupted&) {
    print_error("interrupted; no output written");
    return exit_interrupted;
  }
  // Every command, from the parser itself, so a new one cannot be left out of the list.
  std::string names;
  for (const CLI::App* command : app.get_subcommands([](CLI::App*) { return true; })) {
    names += (names.empty() ? "" : ", ") + command->get_name();
  }
  print_error(fmt::format("no command given: one of {} (see 'ascent --help')", names));
  return exit_invalid_input;
}

}  // namespace ascent
