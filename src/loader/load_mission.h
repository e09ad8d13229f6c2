// The only part of ascent that knows YAML: mission text -> MissionSettings, or an InputError
// (base/input_error.h).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "settings/mission_settings.h"

namespace ascent {

class JsonWriter;

// One `--set PATH=VALUE`, VALUE read as a YAML scalar.
struct Override {
  std::string path;
  std::string value;
};

// Parses "PATH=VALUE"; throws InputError (file "--set") when there is no '=' or no path.
Override parse_override(std::string_view text);

// Reads, overrides, checks shape and semantics. `path` "-" reads standard input.
MissionSettings load_mission_file(const std::string& path, const std::vector<Override>& overrides = {});
MissionSettings load_mission_text(std::string_view text, const std::string& source_name,
                                  const std::vector<Override>& overrides = {});

// `text` read as the value of a mission's environment.atmosphere (a model's name, or an inline
// YAML mapping such as `{model: exponential, density: 1.225, scale_height: 7.5 km}`), into the
// report's environment otherwise; a table file is read relative to the working directory.
// Throws InputError naming `source_name` and the path `atmosphere`.
EnvironmentSettings load_atmosphere_text(std::string_view text, const std::string& source_name);

// The JSON Schema (draft 7) of the mission shape, generated from the loader's own field table.
std::string mission_schema_json();

// The mission with every default filled in, as a JSON object in SI whose keys are the mission
// file's own: fed back to the loader it gives the same MissionSettings.
void write_resolved_mission(JsonWriter& out, const MissionSettings& mission);

}  // namespace ascent
