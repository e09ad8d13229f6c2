// `ascent schema`: the mission JSON Schema on stdout, from which schemas/mission.schema.json is
// regenerated; `ascent schema --paths`: every number path's pattern, from which the README's
// "What can vary" table is regenerated.
#pragma once

namespace CLI {
class App;
}

namespace ascent {

struct SchemaOptions {
  bool paths = false;
};

CLI::App* add_schema_command(CLI::App& app, SchemaOptions& options);
int run_schema(const SchemaOptions& options);

}  // namespace ascent
