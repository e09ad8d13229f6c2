// Inputs the fuzzer found (tests/fuzz/corpus/, one file per finding, same name), as loader tests.
//
// StrayCommaHangsYamlCppLoadAll: a ',' where a YAML document begins makes yaml-cpp 0.7's LoadAll
// loop forever, each round pushing an empty document without consuming the comma (yaml-cpp issue
// #1040; fixed upstream by PR #1319, after 0.8). The loader must answer with an error at the
// comma instead. Positions by hand: in "," the comma is line 1, column 1; in the fuzzer's file it
// is the first character of line 6 after the sequence of line 3 ended (column 2: " ,"). A hang
// shows as ctest's timeout, not as an assertion on time.
#include <string>

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "loader_test_support.h"

namespace ascent {
namespace {

using testing::error_of;
using testing::kind_of;
using testing::minimal_mission;
using testing::read_source_file;

const std::string kExpected = "found invalid YAML (a ',' outside a flow list or mapping), expected a YAML 1.2 document";

TEST(FuzzFindings, StrayCommaHangsYamlCppLoadAll) {
  EXPECT_EQ(error_of(","), "m.yaml:1:1: " + kExpected);
  EXPECT_EQ(error_of("  ,"), "m.yaml:1:3: " + kExpected);
  EXPECT_EQ(kind_of(","), InputError::Kind::syntax);
  EXPECT_EQ(error_of(read_source_file("tests/fuzz/corpus/stray-comma-hangs-yaml-cpp-loadall")), "m.yaml:6:2: " + kExpected);
  // After a whole mission: the comma, not "a second document", is what is wrong.
  EXPECT_EQ(error_of(minimal_mission() + ",\n"), "m.yaml:29:1: " + kExpected);
  // In a --set value.
  EXPECT_EQ(error_of(minimal_mission(), {{"burn1.duration", ","}}),
            "--set: burn1.duration: found invalid YAML (a ',' outside a flow list or mapping), expected a YAML value, "
            "such as 130 s or {amplitude: -0.001, start: 10 s, duration: 25 s}");
  // Commas where YAML allows them are untouched: in a flow collection, in a plain scalar.
  EXPECT_EQ(error_of(minimal_mission() + "description: a, b\n"), "loaded");
}

}  // namespace
}  // namespace ascent
