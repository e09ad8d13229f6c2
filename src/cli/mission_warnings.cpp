#include "cli/mission_warnings.h"

#include <cstdio>
#include <string>

#include <fmt/format.h>

#include "loader/plausibility.h"

namespace ascent {

void print_mission_warnings(const MissionSettings& mission) {
  for (const std::string& warning : loader::implausible_values(mission)) {
    fmt::print(stderr, "ascent: warning: {}: {}\n", mission.source, warning);
  }
}

}  // namespace ascent
