// The output folder of `solve`, written atomically: every file goes into a fresh sibling folder
// (same parent, so the final rename never crosses a filesystem), which is renamed into place only
// when complete. A reader sees the old run, or the new one, never a mix; an interrupted or failed
// run leaves no trace.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace ascent {

// The output location cannot be written. Reported before any flight where possible; exit 2.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StagedFolder {
 public:
  // Checks that `target` may be written (absent, or a folder holding only files ascent writes,
  // so that a slip like `--out .` cannot delete a user's files), creates its parent and the fresh
  // staging folder. Throws OutputError.
  explicit StagedFolder(const std::filesystem::path& target);
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;
  // Removes the staging folder unless committed.
  ~StagedFolder();

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& staging() const { return staging_; }
  // Where a file of the folder is, while staged.
  std::filesystem::path staged_file(std::string_view name) const { return staging_ / std::string(name); }

  void write_file(std::string_view name, std::string_view contents);
  void remove_file(std::string_view name);

  // Moves the staging folder into place. An existing target is exchanged with it in one step and
  // removed after, so it is never half replaced nor missing, and nothing is left beside it.
  // Throws OutputError; then the old target is still there.
  void commit();

 private:
  void commit_by_renaming_away();

  std::string shown_;  // the path as the user typed it, for messages
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

// The mission as a successful solve flew it (solve/resolved_settings.h), beside summary.json.
inline constexpr std::string_view kResolvedMissionFile = "mission-resolved.yaml";

// The files a folder may hold for ascent to replace it.
bool is_ascent_output_file(std::string_view name);

}  // namespace ascent
