// YAML traps: what YAML 1.2 means where yaml-cpp 0.7 (a YAML 1.1 reader) would mean something
// else, and inputs built to hurt a parser or a walker (deep nesting, self-reference, alias bombs,
// huge numbers and strings, bad bytes, files that are not files).
//
// References: YAML 1.2.2 (core schema, section 10.3; c-printable characters, section 5.1; one
// mapping key once, section 3.2.1.1) and interface.md ("Mission files": yes/on are strings, 010 is
// ten or an error, a quoted "120" is a string, merge keys are not supported and say so). Messages
// are compared whole. The two timing bounds are loose on purpose (100x what the loader needs on a
// slow machine): they catch an expansion of 9^12 nodes, which would take hours, not jitter.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "loader/field_table.h"
#include "loader/load_mission.h"
#include "loader_test_support.h"

namespace ascent {
namespace {

using testing::edited;
using testing::error_of;
using testing::kind_of;
using testing::minimal_mission;

MissionSettings load(const std::string& text) { return load_mission_text(text, "m.yaml"); }

// The keys of a block as messages list them, from the table: these tests are about traps, not
// about which keys a block has, so a new key must not break them.
std::string keys_of_mission() { return loader::mission_block().key_list(); }
std::string keys_of_stage() { return loader::mission_block().field("stages")->block->key_list(); }
std::string keys_of_target() { return loader::mission_block().field("targets")->block->key_list(); }

TEST(YamlTraps, YesIsAString) {
  EXPECT_EQ(error_of(edited(minimal_mission(), "thrust_ratio: 1.15\n    diameter: 3 m\n    intervals: 40",
                            "thrust_ratio: on\n    diameter: 3 m\n    intervals: 40")),
            "m.yaml:11:19: burn1.thrust_ratio: found \"on\" (a string: YAML 1.2 reads on as a string, not a boolean), "
            "expected a number");
  // ...and a fine string where a string belongs.
  EXPECT_EQ(load(minimal_mission() + "description: yes\n").description, "yes");
}

TEST(YamlTraps, LeadingZeroIsDecimal) {
  EXPECT_EQ(load(edited(minimal_mission(), "intervals: 40", "intervals: 010")).stages[0].intervals, 10);
  EXPECT_EQ(load(edited(minimal_mission(), "intervals: 40", "intervals: 0o17")).stages[0].intervals, 15);
  EXPECT_EQ(load(edited(minimal_mission(), "intervals: 40", "intervals: 0x1F")).stages[0].intervals, 31);
  EXPECT_EQ(load(edited(minimal_mission(), "intervals: 40", "intervals: 40.0")).stages[0].intervals, 40);
  EXPECT_EQ(load(edited(minimal_mission(), "duration: 120 s", "duration: 0120")).stages[0].duration_s, 120.0);
}

TEST(YamlTraps, QuotedNumberIsAString) {
  EXPECT_EQ(error_of(edited(minimal_mission(), "duration: 120 s", "duration: '120'")),
            "m.yaml:7:15: burn1.duration: found \"120\" (a quoted string: a number needs no quotes, a quantity needs a "
            "unit), expected a time: a number in s or \"<number> <unit>\" with unit s, min");
  EXPECT_EQ(error_of(minimal_mission() + "description: 12\n"),
            "m.yaml:29:14: description: found 12 (a number), expected a string");
  EXPECT_EQ(load(minimal_mission() + "description: \"12\"\n").description, "12");
}

TEST(YamlTraps, NonFiniteNumbers) {
  EXPECT_EQ(error_of(edited(minimal_mission(), "diameter: 3 m\n    intervals: 40", "diameter: -.inf\n    intervals: 40")),
            "m.yaml:12:15: burn1.diameter: found -.inf (not a finite number), expected a length: a number in m or "
            "\"<number> <unit>\" with unit m, km, ft, nmi");
  EXPECT_EQ(error_of(edited(minimal_mission(), "tolerance: 2e-6", "tolerance: .NaN")),
            "m.yaml:28:16: targets.1.tolerance: found .NaN (not a finite number), expected a value of the varied "
            "value's kind: a number in SI or \"<number> <unit>\"");
  EXPECT_EQ(error_of(edited(minimal_mission(), "intervals: 40", "intervals: .inf")),
            "m.yaml:13:16: burn1.intervals: found .inf (not a finite number), expected an integer from 1 to 1000000");
}

TEST(YamlTraps, HugeNumbers) {
  EXPECT_EQ(error_of(edited(minimal_mission(), "duration: 120 s", "duration: 1e999")),
            "m.yaml:7:15: burn1.duration: found 1e999 (beyond the range of a double), expected a time: a number in s or "
            "\"<number> <unit>\" with unit s, min");
  EXPECT_EQ(error_of(edited(minimal_mission(), "intervals: 40", "intervals: 99999999999999999999")),
            "m.yaml:13:16: burn1.intervals: found 99999999999999999999, expected an integer from 1 to 1000000");
  // A thousand digits: cut in the message, and no time spent on them.
  EXPECT_EQ(error_of(edited(minimal_mission(), "intervals: 40", "intervals: " + std::string(1000, '7'))),
            "m.yaml:13:16: burn1.intervals: found " + std::string(60, '7') +
                "... (beyond the range of a double), expected an integer from 1 to 1000000");
}

TEST(YamlTraps, MergeKeysAreRejected) {
  const std::string text = edited(minimal_mission(), "  - id: coast1\n", "  - id: coast1\n    <<: {intervals: 10}\n");
  EXPECT_EQ(error_of(text), "m.yaml:19:5: coast1: found the merge key <<, expected each key written out (merge keys are "
                            "not supported)");
  EXPECT_EQ(kind_of(text), InputError::Kind::syntax);
  // Quoted, it is an ordinary (and here unknown) key.
  EXPECT_EQ(error_of(edited(minimal_mission(), "  - id: coast1\n", "  - id: coast1\n    '<<': 1\n")),
            "m.yaml:19:5: coast1: found an unknown key \"<<\", expected one of " + keys_of_stage());
}

TEST(YamlTraps, DuplicateKeysAreRejected) {
  EXPECT_EQ(error_of(minimal_mission() + "name: again\n"),
            "m.yaml:29:1: found the key \"name\" a second time (first at line 4), expected each key once in a mapping");
  EXPECT_EQ(error_of(edited(minimal_mission(), "guesses: [-0.001, -0.005]", "guesses: [-0.001, -0.005]\n    {a: 1, a: 2}: 3")),
            "m.yaml:27:5: targets.1: found a mapping as a key, expected a string as the key");
}

TEST(YamlTraps, OneDocumentPerFile) {
  EXPECT_EQ(error_of(minimal_mission() + "---\n"), "m.yaml:30:1: found a second YAML document, expected one mission per file");
  EXPECT_EQ(load("---\n" + minimal_mission() + "...\n").name, "fixture");  // explicit markers are fine
}

TEST(YamlTraps, EmptyFiles) {
  const std::string expected =
      "found an empty file (no YAML document), expected a mission: a mapping with keys " + keys_of_mission();
  EXPECT_EQ(error_of(""), "m.yaml: " + expected);
  EXPECT_EQ(error_of("# yaml-language-server: $schema=../schemas/mission.schema.json\n\n"), "m.yaml: " + expected);
  EXPECT_EQ(error_of("~\n"), "m.yaml:1:1: found no value, expected a mission: a mapping with keys " + keys_of_mission());
}

// EmptyValueReportedAtTheNextLine (fixed): yaml-cpp marks the null of "key:" with nothing after
// it at the next token, which may be lines below or past the end of the file; the error must
// name the key's own line and column. A null written out stays where it was written.
TEST(YamlTraps, EmptyValueReportedAtTheNextLine) {
  EXPECT_EQ(error_of(edited(minimal_mission(), "name: fixture\n", "name: fixture\ndescription:\n\n\n")),
            "m.yaml:5:1: description: found no value, expected a string");
  EXPECT_EQ(error_of(edited(minimal_mission(), "    intervals: 40\n", "    intervals:\n")),
            "m.yaml:13:5: burn1.intervals: found no value, expected an integer from 1 to 1000000");
  EXPECT_EQ(error_of(minimal_mission() + "description:\n"), "m.yaml:29:1: description: found no value, expected a string");
  EXPECT_EQ(error_of(minimal_mission() + "description: ~\n"), "m.yaml:29:14: description: found no value, expected a string");
}

TEST(YamlTraps, DeepNestingIsAnErrorNotACrash) {
  const std::string text = "name: x\nstages: " + std::string(10000, '[') + "\n";
  EXPECT_EQ(error_of(text), "m.yaml:3:1: found collections nested 500 levels deep, where the YAML parser stops, expected a "
                            "mission nested a few levels deep");
  EXPECT_EQ(kind_of(text), InputError::Kind::syntax);
  EXPECT_EQ(error_of("a: " + std::string(100000, '{')).substr(0, 40), "m.yaml:1:100004: found collections neste");
}

// A node that contains itself: the walker must not follow it, wherever it sits.
TEST(YamlTraps, SelfReferencingAnchors) {
  EXPECT_EQ(error_of("a: &x [*x]\n"), "m.yaml:1:1: found an unknown key \"a\", expected one of " + keys_of_mission());
  const std::string base = minimal_mission();
  EXPECT_EQ(error_of(base.substr(0, base.find("targets:")) + "targets: &t [*t]\n"),
            "m.yaml:24:10: targets.1: found a list, expected a target: a mapping with keys " + keys_of_target());
  EXPECT_EQ(error_of(edited(base, "guesses: [-0.001, -0.005]", "guesses: &g [*g, *g]")),
            // An alias is placed where its anchor is: the list itself, in column 14.
            "m.yaml:26:14: targets.1.guesses.1: found a list, expected a value of the varied value's kind: a number in "
            "SI or \"<number> <unit>\"");
  EXPECT_EQ(error_of(edited(base, "    tilt:\n      amplitude: -0.001 rad/s\n", "    tilt: &w\n      amplitude: *w\n")),
            "m.yaml:14:11: burn1.tilt.amplitude: found a mapping, expected an angular rate: a number in rad/s or "
            "\"<number> <unit>\" with unit rad/s, deg/s");
  EXPECT_EQ(error_of(edited(base, "name: fixture\n", "name: fixture\nexpect: &e {final: *e}\n")),
            "m.yaml:5:13: expect.final: found an unknown key \"final\", expected one of time, speed, "
            "flight_path_angle, altitude, range, mass, latitude, longitude, heading, crossrange, inertial_speed");
}

// The billion laughs, three levels further: 9^12 strings if anything expanded it.
std::string alias_bomb(const std::string& key) {
  std::string text = key + ": [&l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]";
  for (int level = 1; level < 12; ++level) {
    text += ", &l" + std::to_string(level) + " [";
    for (int i = 0; i < 9; ++i) text += (i ? ", *l" : "*l") + std::to_string(level - 1);
    text += "]";
  }
  return text + "]\n";
}

// An expanded bomb would take gigabytes and hours: a regression shows as ctest's timeout, not
// as an assertion on time (machines are shared).
TEST(YamlTraps, AliasBombsCostNothing) {
  EXPECT_EQ(error_of(minimal_mission() + alias_bomb("description")),
            "m.yaml:29:14: description: found a list, expected a string");
  EXPECT_EQ(error_of(minimal_mission() + alias_bomb("lol")),
            "m.yaml:29:1: found an unknown key \"lol\", expected one of " + keys_of_mission());
  const std::string base = minimal_mission();
  EXPECT_EQ(error_of(base.substr(0, base.find("targets:")) + alias_bomb("targets")),
            "m.yaml:24:11: targets.1: found a list, expected a target: a mapping with keys " + keys_of_target());
}

TEST(YamlTraps, VeryLongStrings) {
  const std::string megabyte(1 << 20, 'x');
  EXPECT_EQ(load(minimal_mission() + "description: " + megabyte + "\n").description, megabyte);
  // YAML limits an implicit key to 1024 characters; an explicit one (? key) may be longer.
  EXPECT_EQ(error_of(minimal_mission() + megabyte + ": 1\n"),
            "m.yaml:29:1048577: found invalid YAML (illegal map value), expected a YAML 1.2 document");
  EXPECT_EQ(error_of(minimal_mission() + "? " + megabyte + "\n: 1\n"),
            "m.yaml:29:3: found an unknown key \"" + std::string(60, 'x') +
                "\"..., expected one of " + keys_of_mission());
  EXPECT_EQ(error_of(edited(minimal_mission(), "name: fixture", "name: " + std::string(129, 'n'))),
            "m.yaml:4:7: name: found \"" + std::string(60, 'n') + "\"... (129 characters), expected a name matching "
            "[a-z0-9][a-z0-9._-]*, at most 128 characters");
  EXPECT_EQ(load(edited(minimal_mission(), "name: fixture", "name: " + std::string(128, 'n'))).name, std::string(128, 'n'));
}

TEST(YamlTraps, TextMustBePrintableUtf8) {
  EXPECT_EQ(error_of(minimal_mission() + "description: \xC3\x28\n"),
            "m.yaml:29:14: found the byte 0xC3, which is not UTF-8, expected UTF-8 text");
  EXPECT_EQ(error_of(minimal_mission() + "description: \xED\xA0\x80\n"),  // a surrogate, encoded
            "m.yaml:29:14: found the byte 0xED, which is not UTF-8, expected UTF-8 text");
  EXPECT_EQ(error_of(minimal_mission() + "description: \xC0\xAF\n"),  // an overlong '/'
            "m.yaml:29:14: found the byte 0xC0, which is not UTF-8, expected UTF-8 text");
  EXPECT_EQ(error_of(std::string("name: a\0b\n", 10)),
            "m.yaml:1:8: found the control character U+0000, expected printable text (YAML allows no control characters "
            "but tab and line breaks)");
  // Columns count characters: the bad byte after 13 + 2 characters (two of them two bytes long).
  EXPECT_EQ(error_of("description: \xC3\xA9\xC3\xA9\x80\n").substr(0, 12), "m.yaml:1:16:");
  // UTF-8 with a byte-order mark, CRLF line ends and non-ASCII text are fine.
  std::string crlf;
  for (char c : minimal_mission()) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  EXPECT_EQ(load(crlf).stages[1].id, "coast1");
  EXPECT_EQ(error_of(edited(crlf, "intervals: 40", "intervals: 0")).substr(0, 13), "m.yaml:13:16:");
  EXPECT_EQ(load("\xEF\xBB\xBF" + minimal_mission()).name, "fixture");
  EXPECT_EQ(error_of("\xEF\xBB\xBF" + edited(minimal_mission(), "intervals: 40", "intervals: 0")).substr(0, 13), "m.yaml:13:16:");
  EXPECT_EQ(load(minimal_mission() + "description: caf\xC3\xA9\n").description, "caf\xC3\xA9");
}

TEST(YamlTraps, FilesThatAreNotMissionFiles) {
  const std::string dir = std::string(ASCENT_SOURCE_DIR) + "/tests/fixtures";
  try {
    load_mission_file(dir);
    FAIL() << "a directory loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.what(), dir + ": found a directory, expected a mission file (YAML)");
    EXPECT_EQ(e.kind(), InputError::Kind::unreadable);
    EXPECT_EQ(e.line(), 0);
  }
  const std::string missing = dir + "/no-such-mission.yaml";
  try {
    load_mission_file(missing);
    FAIL() << "a missing file loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.what(), missing + ": found no such file, expected a mission file (YAML)");
    EXPECT_EQ(e.kind(), InputError::Kind::unreadable);
  }
}

TEST(YamlTraps, TagsAreRejected) {
  EXPECT_EQ(error_of(edited(minimal_mission(), "intervals: 40", "intervals: !!int 40")),
            "m.yaml:13:16: burn1.intervals: found the tag \"!!int\", expected a value without a tag (YAML tags are not "
            "supported)");
  EXPECT_EQ(error_of(edited(minimal_mission(), "    tilt:\n", "    tilt: !window\n")),
            "m.yaml:14:11: burn1.tilt: found the tag \"!window\", expected a value without a tag (YAML tags are not "
            "supported)");
}

}  // namespace
}  // namespace ascent
