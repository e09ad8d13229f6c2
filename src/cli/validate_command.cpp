#include "cli/validate_command.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "base/input_error.h"
#include "cli/exit_status.h"
#include "cli/mission_warnings.h"
#include "loader/load_mission.h"

namespace ascent {

CLI::App* add_validate_command(CLI::App& app, ValidateOptions& options) {
  CLI::App* command = app.add_subcommand("validate", "Check mission files against the schema and the semantic rules, no flight");
  command->add_option("MISSION", options.missions, "Mission files (YAML); - reads standard input")->required();
  return command;
}

int run_validate(const ValidateOptions& options) {
  bool any_invalid = false;
  // Every file is reported, not only the first bad one: fixing a batch takes one run.
  for (const std::string& file : options.missions) {
    try {
      print_mission_warnings(load_mission_file(file));
      fmt::print("OK {}\n", file);
    } catch (const InputError& error) {
      print_error(error.what());
      any_invalid = true;
    }
  }
  return any_invalid ? exit_invalid_input : exit_ok;
}

}  // namespace ascent
