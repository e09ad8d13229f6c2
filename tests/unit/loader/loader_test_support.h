// Shared by the loader tests: the fixture missions and a way to get the message a text fails with.
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/input_error.h"
#include "loader/load_mission.h"

namespace ascent::testing {

inline std::string read_source_file(const std::string& relative) {
  std::ifstream in(std::string(ASCENT_SOURCE_DIR) + "/" + relative, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + relative);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// tests/fixtures/good/minimal.yaml: a burn with a tilt window, a coast, one target.
inline std::string minimal_mission() { return read_source_file("tests/fixtures/good/minimal.yaml"); }

// `text` with its one occurrence of `from` replaced by `to`; throws when `from` is not there
// exactly once, so a test never passes on a text it did not mean to build.
inline std::string edited(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos || text.find(from, at + 1) != std::string::npos) {
    throw std::logic_error("edited: \"" + from + "\" is not in the text exactly once");
  }
  return text.replace(at, from.size(), to);
}

// The message loading `text` (named m.yaml) fails with, or "loaded" when it loads.
inline std::string error_of(const std::string& text, const std::vector<Override>& overrides = {}) {
  try {
    load_mission_text(text, "m.yaml", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "loaded";
}

inline InputError::Kind kind_of(const std::string& text, const std::vector<Override>& overrides = {}) {
  try {
    load_mission_text(text, "m.yaml", overrides);
  } catch (const InputError& e) {
    return e.kind();
  }
  throw std::logic_error("kind_of: the text loads");
}

}  // namespace ascent::testing
