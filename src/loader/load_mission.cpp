// Loading a mission: read, parse one YAML document, apply --set and check the shape (walk), then
// bind and run the semantic checks. Each step throws InputError; nothing is flown here.
#include "loader/load_mission.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <fmt/format.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/node/impl.h>

#include "base/input_error.h"
#include "base/interrupt.h"
#include "loader/bind.h"
#include "loader/field_table.h"
#include "loader/overrides.h"
#include "loader/set_of_varied.h"
#include "loader/source.h"
#include "loader/walk.h"

namespace ascent {

namespace {

// A mission is a few kilobytes; refusing anything far larger keeps `ascent validate /dev/zero`
// or a misnamed data file from eating memory before it is rejected anyway.
constexpr std::size_t kMaxFileBytes = 16 * 1024 * 1024;

const std::string kExpectedFile = "a mission file (YAML)";

// A read or an open that a signal cut short (EINTR: a FIFO whose writer has not written yet) is
// an interrupt, exit 130, not an unreadable file (exit 2): issue 23, item 9.
[[noreturn]] void unreadable(const std::string& name, std::string found) {
  throw_if_interrupted();
  throw InputError(InputError::Kind::unreadable, name, 0, 0, "", std::move(found), kExpectedFile);
}

std::string read_all(std::istream& in, const std::string& name) {
  std::string text;
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxFileBytes) unreadable(name, fmt::format("a file larger than {} MiB", kMaxFileBytes >> 20));
  }
  // A signal may also end the read as if at end of file: the text is then only part of the file.
  throw_if_interrupted();
  if (in.bad()) unreadable(name, "a file that cannot be read");
  return text;
}

}  // namespace

MissionSettings load_mission_file(const std::string& path, const std::vector<Override>& overrides) {
  if (path == "-") {
    return load_mission_text(read_all(std::cin, "<stdin>"), "<stdin>", overrides);
  }
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (status.type() == std::filesystem::file_type::not_found) unreadable(path, "no such file");
  if (status.type() == std::filesystem::file_type::directory) unreadable(path, "a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) unreadable(path, fmt::format("a file that cannot be opened ({})", std::strerror(errno)));
  return load_mission_text(read_all(in, path), path, overrides);
}

MissionSettings load_mission_text(std::string_view text, const std::string& source_name,
                                  const std::vector<Override>& overrides) {
  using namespace loader;
  const Source file = Source::file(source_name, text);
  Overrides sets(overrides);
  const std::vector<YAML::Node> documents = parse_documents(file, "");
  if (documents.empty()) {
    throw InputError(InputError::Kind::shape, source_name, 0, 0, "", "an empty file (no YAML document)",
                     expected_text(mission_block()));
  }
  if (documents.size() > 1) {
    const Place second = file.place(documents[1].Mark());
    throw InputError(InputError::Kind::syntax, source_name, second.line, second.column, "",
                     "a second YAML document", "one mission per file");
  }
  const Checked mission = [&] {
    try {
      return walk_mission(documents.front(), file, sets);
    } catch (const YAML::Exception& e) {
      // The walker reads nodes only in ways that do not throw; should one still, it is bad input.
      const Place where = file.place(e.mark);
      throw InputError(InputError::Kind::syntax, source_name, where.line, where.column, "", "invalid YAML (" + e.msg + ")",
                       "a YAML 1.2 document");
    }
  }();
  MissionSettings settings = bind_mission(mission, source_name);
  reject_set_of_varied(settings, mission, sets);
  check_mission(settings, mission);
  return settings;
}

}  // namespace ascent
