// The list of number paths the README's "What can vary" table is generated from
// (loader/path_patterns.h, `ascent schema --paths`) names every path a mission can have.
//
// Reference: number_paths(), the resolver `--set`, `--vary`, `vary:` and `optimize.vary` use. For
// every mission under missions/ and every good fixture, each path it resolves must match one
// pattern, with STAGE_ID / VEHICLE_STAGE_ID standing for an item's id and N for a number from 1;
// so a new key bound in the field table that the pattern walk missed fails here. No tolerance:
// matching is yes/no.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>

#include "loader/load_mission.h"
#include "loader/number_paths.h"
#include "loader/path_patterns.h"

namespace ascent {
namespace {

std::regex as_regex(const std::string& pattern) {
  std::string out;
  for (std::size_t i = 0; i < pattern.size();) {
    if (pattern.compare(i, 16, "VEHICLE_STAGE_ID") == 0) {
      out += "[^.]+";
      i += 16;
    } else if (pattern.compare(i, 8, "STAGE_ID") == 0) {
      out += "[^.]+";
      i += 8;
    } else if (pattern[i] == 'N' && (i + 1 == pattern.size() || pattern[i + 1] == '.') && i > 0 && pattern[i - 1] == '.') {
      out += "[1-9][0-9]*";
      i += 1;
    } else {
      if (pattern[i] == '.') out += '\\';
      out += pattern[i++];
    }
  }
  return std::regex(out);
}

TEST(PathPatterns, EveryPathOfEveryShippedMissionMatchesAPattern) {
  const std::vector<loader::PathPattern> patterns = loader::number_path_patterns();
  std::vector<std::regex> regexes;
  for (const auto& p : patterns) regexes.push_back(as_regex(p.pattern));
  std::size_t checked = 0;
  for (const char* dir : {"missions", "tests/fixtures/good"}) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(std::string(ASCENT_SOURCE_DIR) + "/" + dir)) {
      if (entry.path().extension() != ".yaml") continue;
      const MissionSettings m = load_mission_file(entry.path().string());
      for (const loader::NumberPath& path : loader::number_paths(m)) {
        const bool matched = std::any_of(regexes.begin(), regexes.end(),
                                         [&](const std::regex& r) { return std::regex_match(path.text, r); });
        EXPECT_TRUE(matched) << path.text << " of " << entry.path().filename() << " has no pattern";
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000u) << "the missions and fixtures have more numbers than this";
}

TEST(PathPatterns, EachPatternOnceAndPlaceholdersForItems) {
  const std::vector<loader::PathPattern> patterns = loader::number_path_patterns();
  for (std::size_t i = 0; i < patterns.size(); ++i) {
    for (std::size_t j = i + 1; j < patterns.size(); ++j) EXPECT_NE(patterns[i].pattern, patterns[j].pattern);
  }
  const auto has = [&](const std::string& text) {
    return std::any_of(patterns.begin(), patterns.end(), [&](const loader::PathPattern& p) { return p.pattern == text; });
  };
  EXPECT_TRUE(has("STAGE_ID.tilt.amplitude"));
  EXPECT_TRUE(has("STAGE_ID.attitude.pitch.N"));
  EXPECT_TRUE(has("vehicle.VEHICLE_STAGE_ID.isp_sea_level"));
  EXPECT_TRUE(has("launch_site.azimuth"));
  EXPECT_TRUE(has("vehicle.payload"));
}

}  // namespace
}  // namespace ascent
