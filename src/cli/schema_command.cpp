#include "cli/schema_command.h"

#include <cstdio>

#include <CLI/CLI.hpp>

#include "cli/exit_status.h"
#include "loader/load_mission.h"
#include "loader/path_patterns.h"
#include "sweep/settings_path.h"

namespace ascent {

CLI::App* add_schema_command(CLI::App& app, SchemaOptions& options) {
  CLI::App* command = app.add_subcommand("schema", "Print the JSON Schema (draft 7) of mission files");
  command->add_flag("--paths", options.paths,
                    "Print instead every number path (--set, --vary, vary:) as a Markdown table");
  return command;
}

int run_schema(const SchemaOptions& options) {
  std::string schema =
      options.paths ? loader::number_path_patterns_markdown() + sweep::target_path_patterns_markdown() : mission_schema_json();
  if (schema.empty() || schema.back() != '\n') schema += '\n';
  std::fwrite(schema.data(), 1, schema.size(), stdout);
  return exit_ok;
}

}  // namespace ascent
