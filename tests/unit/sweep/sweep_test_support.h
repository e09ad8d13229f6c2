// Shared by the sweep tests: the report's missions as the loader reads them, and the message an
// input error carries.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "base/input_error.h"
#include "loader/load_mission.h"

namespace ascent::testing {

// missions/rally6/<name>.yaml, loaded with `overrides` (--set).
inline MissionSettings report_mission(const std::string& name, const std::vector<Override>& overrides = {}) {
  return load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/missions/rally6/" + name + ".yaml", overrides);
}

// missions/vehicle/<name>.yaml, likewise.
inline MissionSettings vehicle_mission(const std::string& name, const std::vector<Override>& overrides = {}) {
  return load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/missions/vehicle/" + name + ".yaml", overrides);
}

// The message `action` throws as an InputError, or "no error".
inline std::string input_error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace ascent::testing
