// The `--set PATH=VALUE` overrides of one load. Each VALUE is parsed as YAML up front; the walker
// takes it when it reaches PATH, in place of what the file has there, so an override is checked
// exactly like the file's own value. Every path the walker passes is remembered: an override no
// one took is reported with the nearest path the mission does have.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/node/node.h>

#include "loader/load_mission.h"
#include "loader/source.h"

namespace ascent::loader {

class Overrides {
 public:
  // Throws InputError (file "--set") when a VALUE is not YAML. A later override of the same path wins.
  explicit Overrides(const std::vector<Override>& overrides);

  struct Value {
    YAML::Node node;
    const Source* source;
  };
  // The override of exactly `path`, if any; it counts as taken.
  std::optional<Value> take(const std::string& path);
  // The path of an override below `path` (path + "."), if any.
  std::optional<std::string> first_below(const std::string& path) const;

  // `path` exists in this mission (present or not), for suggestions.
  void offer(std::string path) { known_paths_.push_back(std::move(path)); }
  // Throws InputError for the first override not taken.
  void check_all_taken() const;
  // An override of exactly `path` was taken: the mission's value there is the command line's.
  bool took(const std::string& path) const;

  // Where values an override brings (or a block it implies) are said to come from.
  const Source& command_line() const { return command_line_; }

 private:
  struct Entry {
    std::string path;
    std::unique_ptr<Source> source;
    YAML::Node node;
    bool taken = false;
  };
  std::vector<Entry> entries_;
  std::vector<std::string> known_paths_;
  Source command_line_ = Source::override_value("", "");
};

}  // namespace ascent::loader
