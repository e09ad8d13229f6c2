// Every bad mission in tests/fixtures/bad/ fails with exactly the message, and the kind, its row
// in tests/fixtures/bad/README.md gives.
//
// Reference: the index itself, where each message was checked by hand against the contract
// (interface.md: "Errors name the file, line and column, the path of the value, what was found
// and what was expected") and against the fixture (line, column, numbers). The same index drives
// the Python cross-check (tests/schema/check_schema.py), so C++ and the schema side cannot drift
// apart. Messages are compared as whole strings: there is no tolerance in a message.
#include <filesystem>
#include <map>
#include <regex>
#include <set>

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "loader/load_mission.h"
#include "loader_test_support.h"

namespace ascent {
namespace {

struct Row {
  std::string loader;
  std::string message;  // after the file's name
};

std::map<std::string, Row> read_index() {
  std::map<std::string, Row> rows;
  std::istringstream index(testing::read_source_file("tests/fixtures/bad/README.md"));
  // | `file` | what | loader | schema | `message` |
  const std::regex row(R"(^\| `([^`]+)` \| [^|]+ \| (\w+) \| [\w-]+ \| `(.*)` \|$)");
  std::string line;
  std::smatch m;
  while (std::getline(index, line)) {
    if (std::regex_match(line, m, row)) rows[m[1]] = Row{m[2], m[3]};
  }
  return rows;
}

const char* kind_name(InputError::Kind kind) {
  switch (kind) {
    case InputError::Kind::unreadable: return "unreadable";
    case InputError::Kind::syntax: return "syntax";
    case InputError::Kind::shape: return "shape";
    case InputError::Kind::semantic: return "semantic";
  }
  return "?";
}

TEST(BadFixtures, EveryFileIsIndexedAndEveryRowHasAFile) {
  const auto rows = read_index();
  std::set<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(ASCENT_SOURCE_DIR) + "/tests/fixtures/bad")) {
    if (entry.path().extension() == ".yaml") files.insert(entry.path().filename().string());
  }
  ASSERT_GE(files.size(), 50u);
  for (const auto& f : files) EXPECT_EQ(rows.count(f), 1u) << f << " has no row in README.md";
  for (const auto& [f, row] : rows) EXPECT_EQ(files.count(f), 1u) << "README.md lists " << f << ", which does not exist";
}

TEST(BadFixtures, EachFailsWithItsMessage) {
  for (const auto& [file, row] : read_index()) {
    const std::string path = std::string(ASCENT_SOURCE_DIR) + "/tests/fixtures/bad/" + file;
    try {
      load_mission_file(path);
      ADD_FAILURE() << file << " loaded";
    } catch (const InputError& e) {
      EXPECT_EQ(e.what(), path + row.message) << file;
      EXPECT_STREQ(kind_name(e.kind()), row.loader.c_str()) << file;
      EXPECT_EQ(e.file(), path) << file;
    }
  }
}

}  // namespace
}  // namespace ascent
