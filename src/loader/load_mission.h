// The only part of ascent that knows YAML: mission text -> MissionSettings, or an InputError.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "settings/mission_settings.h"

namespace ascent {

class JsonWriter;

// Bad input: names the file, line and column, the path of the value, what was found and what
// was expected. Every such error ends the program with exit status 2.
class InputError : public std::runtime_error {
 public:
  enum class Kind { unreadable, syntax, shape, semantic };
  InputError(Kind kind, std::string file, int line, int column, std::string path, std::string found,
             std::string expected);
  Kind kind() const { return kind_; }
  const std::string& file() const { return file_; }
  int line() const { return line_; }      // 1-based; 0 when not tied to a place in the file
  int column() const { return column_; }  // 1-based
  const std::string& path() const { return path_; }
  const std::string& found() const { return found_; }
  const std::string& expected() const { return expected_; }

 private:
  Kind kind_;
  std::string file_;
  int line_;
  int column_;
  std::string path_;
  std::string found_;
  std::string expected_;
};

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
