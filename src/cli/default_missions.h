// Where `ascent study` finds its default missions (the report's Run 1 and Run 2) when none are
// named: in the working directory, as from the source folder, else in the data folder installed
// beside the executable (`cmake --install` puts missions/ in <prefix>/share/ascent). An installed
// ascent therefore runs `ascent study` from any folder.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ascent {

// The study's default missions, as paths relative to a folder holding missions/.
const std::vector<std::string>& default_study_mission_names();

// The default missions found in `working` or else `installed` (the paths as found: relative to
// the working directory when there); throws InputError (unreadable, exit 2) naming both folders
// when neither holds them all.
std::vector<std::string> find_default_study_missions(const std::filesystem::path& working,
                                                     const std::filesystem::path& installed);

// `name` (a path relative to a folder holding missions/) found in `working` or else `installed`,
// as find_default_study_missions finds the study's; `command` names the command in the message.
std::string find_default_mission(const std::string& name, const std::string& command,
                                 const std::filesystem::path& working, const std::filesystem::path& installed);

// <the running executable's folder>/<ASCENT_DATA_FROM_BIN>: the data folder `cmake --install`
// fills; empty when the executable's path cannot be read.
std::filesystem::path installed_data_folder();

}  // namespace ascent
