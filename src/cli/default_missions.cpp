#include "cli/default_missions.h"

#include <system_error>

#include <fmt/format.h>

#include "base/input_error.h"

#ifndef ASCENT_DATA_FROM_BIN
#define ASCENT_DATA_FROM_BIN "../share/ascent"
#endif

namespace ascent {

namespace fs = std::filesystem;

const std::vector<std::string>& default_study_mission_names() {
  static const std::vector<std::string> names = {"missions/rally6/problem-1.yaml", "missions/rally6/problem-2.yaml"};
  return names;
}

namespace {

bool holds_all(const fs::path& folder) {
  std::error_code ec;
  for (const std::string& name : default_study_mission_names()) {
    if (!fs::is_regular_file(folder / name, ec)) return false;
  }
  return true;
}

}  // namespace

std::vector<std::string> find_default_study_missions(const fs::path& working, const fs::path& installed) {
  std::vector<std::string> found = default_study_mission_names();
  if (holds_all(working)) return found;
  if (!installed.empty() && holds_all(installed)) {
    for (std::string& name : found) name = (installed / name).lexically_normal().string();
    return found;
  }
  const std::string where =
      installed.empty() ? fmt::format("in the working directory {}", working.string())
                        : fmt::format("in the working directory {} nor in the installed data folder {}",
                                      working.string(), installed.lexically_normal().string());
  throw InputError(InputError::Kind::unreadable, "study", 0, 0, "",
                   fmt::format("no {} and {} {}", found[0], found[1], where),
                   "the report's Run 1 and Run 2 (run ascent study from the source folder, install ascent with "
                   "cmake --install, or name the missions: ascent study MISSION...)");
}

std::string find_default_mission(const std::string& name, const std::string& command, const fs::path& working,
                                 const fs::path& installed) {
  std::error_code ec;
  if (fs::is_regular_file(working / name, ec)) return name;
  if (!installed.empty() && fs::is_regular_file(installed / name, ec)) return (installed / name).lexically_normal().string();
  const std::string where =
      installed.empty() ? fmt::format("in the working directory {}", working.string())
                        : fmt::format("in the working directory {} nor in the installed data folder {}",
                                      working.string(), installed.lexically_normal().string());
  throw InputError(InputError::Kind::unreadable, command, 0, 0, "", fmt::format("no {} {}", name, where),
                   fmt::format("the report's mission (run ascent {0} from the source folder, install ascent with "
                               "cmake --install, or name the mission: ascent {0} MISSION)",
                               command));
}

fs::path installed_data_folder() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return {};
  return exe.parent_path() / ASCENT_DATA_FROM_BIN;
}

}  // namespace ascent
