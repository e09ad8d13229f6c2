// The YAML writer of mission-resolved.yaml (loader/mission_yaml.h): what it quotes, how it writes
// numbers, the order of its keys, and that the loader reads back what it wrote.
//
// References: the loader itself (yaml-cpp's double-quoted escapes and loader/yaml_scalar.h's
// YAML 1.2 resolution decide what a text must look like to come back as the same string or
// double); the field table (loader/field_table.cpp) for the key order; summary.json's
// `mission_resolved` (write_resolved_mission), already held to loading back to the same settings
// (resolved_mission_test.cpp), as the measure of "the same settings" here. No tolerance anywhere:
// numbers are written shortest round-trip and must read back as the same double (==, and the
// sign of zero), strings as the same bytes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>

#include "loader/field_table.h"
#include "loader/load_mission.h"
#include "loader/mission_yaml.h"
#include "loader_test_support.h"
#include "base/json_writer.h"

namespace ascent {
namespace {

using loader::yaml_number;
using loader::yaml_string;
using testing::minimal_mission;

std::string json_of(const MissionSettings& m) {
  JsonWriter out;
  write_resolved_mission(out, m);
  return out.str();
}

MissionSettings reloaded(const MissionSettings& m) { return load_mission_text(resolved_mission_yaml(m), "r.yaml"); }

// The keys of the lines indented by `indent` (a list item's first key after its "- ").
std::vector<std::string> keys_at(const std::string& yaml, std::size_t indent) {
  std::vector<std::string> keys;
  std::istringstream in(yaml);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::size_t start = line.find_first_not_of(' ');
    if (line.compare(start, 2, "- ") == 0) start += 2;
    if (start != indent) continue;
    keys.push_back(line.substr(start, line.find(':', start) - start));
  }
  return keys;
}

// The table's keys of `spec`, in its order, that `present` holds: what the writer must give.
std::vector<std::string> table_order(const loader::BlockSpec& spec, const std::vector<std::string>& present) {
  std::vector<std::string> keys;
  for (const loader::FieldSpec& f : spec.fields) {
    for (const std::string& p : present) {
      if (p == f.key) keys.push_back(p);
    }
  }
  return keys;
}

TEST(MissionYaml, WordsArePlainAndEverythingElseIsQuoted) {
  for (const char* word : {"burn1", "rk4", "rally6", "vehicle.payload", "burn1.tilt.amplitude", "a_b-c", "e5", "inf", "nan"}) {
    EXPECT_EQ(yaml_string(word), word);
  }
  // What YAML 1.2 or 1.1 readers resolve to another type, what starts or means YAML syntax, and
  // what is not one word.
  EXPECT_EQ(yaml_string(""), "\"\"");
  EXPECT_EQ(yaml_string("yes"), "\"yes\"");
  EXPECT_EQ(yaml_string("Off"), "\"Off\"");
  EXPECT_EQ(yaml_string("null"), "\"null\"");
  EXPECT_EQ(yaml_string("true"), "\"true\"");
  EXPECT_EQ(yaml_string("1979-run"), "\"1979-run\"");
  EXPECT_EQ(yaml_string(".inf"), "\".inf\"");
  EXPECT_EQ(yaml_string("~"), "\"~\"");
  EXPECT_EQ(yaml_string("../tables/atmo.csv"), "\"../tables/atmo.csv\"");
  EXPECT_EQ(yaml_string("a: b"), "\"a: b\"");
  EXPECT_EQ(yaml_string("x #y"), "\"x #y\"");
  EXPECT_EQ(yaml_string("- x"), "\"- x\"");
  EXPECT_EQ(yaml_string("it's"), "\"it's\"");
  // Escapes: quote, backslash, line breaks and tab by name, other controls, DEL and C1 (NEL
  // among them) by \x, the Unicode line and paragraph separators by \u. Other UTF-8 stays.
  EXPECT_EQ(yaml_string("say \"hi\""), "\"say \\\"hi\\\"\"");
  EXPECT_EQ(yaml_string("C:\\dir"), "\"C:\\\\dir\"");
  EXPECT_EQ(yaml_string("a\nb\tc\rd"), "\"a\\nb\\tc\\rd\"");
  EXPECT_EQ(yaml_string(std::string("a\x01" "b\x7F", 4)), "\"a\\x01b\\x7F\"");
  EXPECT_EQ(yaml_string("\xC2\x85"), "\"\\x85\"");
  EXPECT_EQ(yaml_string("\xE2\x80\xA8"), "\"\\u2028\"");
  EXPECT_EQ(yaml_string("\xCF\x88 = 0"), "\"\xCF\x88 = 0\"");
}

TEST(MissionYaml, AwkwardStringsReadBackAsTheSameBytes) {
  MissionSettings m = load_mission_text(minimal_mission(), "m.yaml");
  for (const std::string& text :
       {std::string("rally6-problem-1 resolved: burn1.tilt.amplitude = -0.008 rad/s for flight_path_angle = 0 rad"),
        std::string("\"quoted\" and 'single' and back\\slash"), std::string("  leading and trailing  "),
        std::string("# not a comment"), std::string("[not, a, list]"), std::string("{not: a map}"),
        std::string("& * ! | > % @ `"), std::string("yes"), std::string("null"), std::string("~"), std::string("0x1F"),
        std::string("1e5"), std::string("-.inf"), std::string("line\nbreak\tand tab\r\nand crlf"),
        std::string("ctrl \x01\x1F del \x7F c1 \xC2\x80\xC2\x9F", 21), std::string("nel \xC2\x85 ls \xE2\x80\xA8 ps \xE2\x80\xA9"),
        std::string("bom \xEF\xBB\xBF psi \xCF\x88 emoji \xF0\x9F\x9A\x80"), std::string("")}) {
    m.description = text;
    EXPECT_EQ(reloaded(m).description, text) << resolved_mission_yaml(m);
  }
}

TEST(MissionYaml, StageIdsThatAreYamlWordsStayStrings) {
  // Ids are [a-z][a-z0-9_]*, so null, true, yes and on are ids; as values, as the keys of
  // expect.stages and as the target's `at` they must come back as the same ids.
  std::string text = minimal_mission();
  MissionSettings m = load_mission_text(text, "m.yaml");
  ASSERT_GE(m.stages.size(), 2u);
  m.stages[0].id = "null";
  m.stages[1].id = "on";
  ExpectedState state;
  state.time = ExpectedValue{1.0, 1.0, std::nullopt};
  m.expect = ExpectSettings{};
  m.expect->stages = {{0, state}, {1, state}};
  m.expect->targets.clear();
  for (std::size_t i = 0; i < m.targets.size(); ++i) m.expect->targets.push_back({{{0.0, 1.0, std::nullopt}}});
  for (TargetSettings& t : m.targets) {
    for (TargetVariable& v : t.vary) v.path = m.stages[v.parameter.stage_index].id + v.path.substr(v.path.find('.'));
  }
  const MissionSettings back = reloaded(m);
  EXPECT_EQ(back.stages[0].id, "null");
  EXPECT_EQ(back.stages[1].id, "on");
  ASSERT_EQ(back.expect->stages.size(), 2u);
  EXPECT_EQ(back.expect->stages[1].stage_index, 1u);
  EXPECT_EQ(json_of(back), json_of(m));
}

TEST(MissionYaml, NumbersAreShortestRoundTripAndReadBackEqual) {
  EXPECT_EQ(yaml_number(1e-10), "1e-10");
  EXPECT_EQ(yaml_number(-0.008068093438306705), "-0.008068093438306705");
  EXPECT_EQ(yaml_number(6378145.0), "6378145");
  EXPECT_EQ(yaml_number(0.1), "0.1");
  EXPECT_EQ(yaml_number(-0.0), "-0");
  EXPECT_EQ(yaml_number(std::numeric_limits<double>::infinity()), ".inf");
  EXPECT_EQ(yaml_number(-std::numeric_limits<double>::infinity()), "-.inf");
  EXPECT_EQ(yaml_number(std::nan("")), ".nan");

  // Through the loader, as expected values (which take any finite number) and as the stage
  // values and integers the flight uses.
  const double values[] = {1e-10,
                           -0.008068093438306705,
                           6378145.0,
                           0.1,
                           1.0 / 3.0,
                           -0.0,
                           2958067.3741482324,
                           1e21,
                           123456789012345678.0,
                           std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::min(),  // the smallest normal double
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::epsilon()};
  MissionSettings m = load_mission_text(minimal_mission(), "m.yaml");
  m.expect = ExpectSettings{};
  for (std::size_t i = 0; i < m.targets.size(); ++i) m.expect->targets.push_back({{{0.0, 1.0, std::nullopt}}});
  m.stages[0].tilt->amplitude_rad_s = -0.008068093438306705;
  m.stages[0].intervals = 1000000;
  m.targets[0].max_iterations = 7;
  m.integrator.tolerance = 1e-10;
  m.environment.earth_radius_m = 6378145.0;
  for (double x : values) {
    m.expect->final = ExpectedState{};
    m.expect->final->time = ExpectedValue{x, std::nullopt, 1e-10};
    const MissionSettings back = reloaded(m);
    ASSERT_TRUE(back.expect && back.expect->final && back.expect->final->time) << x;
    const ExpectedValue& got = *back.expect->final->time;
    EXPECT_EQ(std::memcmp(&got.value, &x, sizeof x), 0) << yaml_number(x) << " read back as " << got.value;
    EXPECT_EQ(got.rel_tolerance, 1e-10);
    EXPECT_EQ(back.stages[0].tilt->amplitude_rad_s, -0.008068093438306705);
    EXPECT_EQ(back.stages[0].intervals, 1000000);
    EXPECT_EQ(back.targets[0].max_iterations, 7);
    EXPECT_EQ(back.integrator.tolerance, 1e-10);
    EXPECT_EQ(back.environment.earth_radius_m, 6378145.0);
  }
  // Integers are written as integers: a YAML float there would be refused.
  const std::string yaml = resolved_mission_yaml(m);
  EXPECT_NE(yaml.find("\n    intervals: 1000000\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("\n    max_iterations: 7\n"), std::string::npos) << yaml;
}

TEST(MissionYaml, KeysComeInTheTablesOrder) {
  // The vehicle form with a capability and an expect block, and the fixture with most keys.
  for (const char* file : {"missions/vehicle/table6-payload-capability.yaml", "tests/fixtures/good/full.yaml"}) {
    const MissionSettings m = load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/" + file);
    const std::string yaml = resolved_mission_yaml(m);
    const std::vector<std::string> top = keys_at(yaml, 0);
    EXPECT_EQ(top, table_order(loader::mission_block(), top)) << file;
    if (m.capability) {
      EXPECT_EQ(top, (std::vector<std::string>{"name", "description", "environment", "integrator", "launch", "vehicle",
                                               "stages", "targets", "capability", "expect"}));
    }
    const loader::BlockSpec& stage = *loader::mission_block().field("stages")->block;
    // The first stage of motion: from its "- " to the next one's.
    const std::size_t item = yaml.find("\n  - ", yaml.find("\nstages:\n")) + 1;
    const std::vector<std::string> first_stage = keys_at(yaml.substr(item, yaml.find("\n  - ", item) - item), 4);
    EXPECT_EQ(first_stage, table_order(stage, first_stage)) << file;
    EXPECT_EQ(first_stage.front(), "id") << file;
  }
}

TEST(MissionYaml, ReadsBackToTheSameSettingsForEveryShippedMission) {
  std::size_t count = 0;
  for (const char* folder : {"missions", "tests/fixtures/good", "tests/fixtures/newton"}) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(std::string(ASCENT_SOURCE_DIR) + "/" + folder)) {
      if (entry.path().extension() != ".yaml") continue;
      const MissionSettings m = load_mission_file(entry.path().string());
      const std::string yaml = resolved_mission_yaml(m);
      const MissionSettings back = load_mission_text(yaml, "r.yaml");
      // summary.json's mission_resolved writes every setting: equal text, equal settings.
      EXPECT_EQ(json_of(back), json_of(m)) << entry.path();
      EXPECT_EQ(resolved_mission_yaml(back), yaml) << entry.path();  // a fixed point
      ++count;
    }
  }
  EXPECT_GE(count, 20u);
}

TEST(MissionYaml, OneCommentLineThenBlockStyle) {
  const MissionSettings m = load_mission_text(minimal_mission(), "m.yaml");
  const std::string yaml = resolved_mission_yaml(m);
  EXPECT_EQ(yaml.rfind("# mission-resolved.yaml, written by ascent solve: ", 0), 0u) << yaml;
  EXPECT_EQ(std::count(yaml.begin(), yaml.end(), '#'), 1) << yaml;
  EXPECT_EQ(yaml, resolved_mission_yaml(m));  // deterministic
  EXPECT_EQ(yaml.find('{', yaml.find("\nstages:")), std::string::npos) << yaml;  // no flow mappings
  EXPECT_NE(yaml.find("\nstages:\n  - id: "), std::string::npos) << yaml;
}

TEST(MissionYaml, EmptyListsOfTargetsAreLeftOut) {
  MissionSettings m = load_mission_text(minimal_mission(), "m.yaml");
  m.targets.clear();
  m.expect = ExpectSettings{};
  m.expect->final = ExpectedState{};
  m.expect->final->time = ExpectedValue{1.0, 1.0, std::nullopt};
  const std::string yaml = resolved_mission_yaml(m);
  EXPECT_EQ(yaml.find("targets"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.find("\n  stages:"), std::string::npos) << yaml;  // expect.stages, none
  EXPECT_NE(yaml.find("\nlaunch: {}\n"), std::string::npos) << yaml;  // a block present, empty
  const MissionSettings back = load_mission_text(yaml, "r.yaml");
  EXPECT_TRUE(back.targets.empty());
  EXPECT_EQ(json_of(back), json_of(m));
}

}  // namespace
}  // namespace ascent
