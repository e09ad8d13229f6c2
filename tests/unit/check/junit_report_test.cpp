// The JUnit XML of `ascent check --junit` (check/junit_report.h), written by hand for four
// verdicts: the shape CI servers read (the testsuites/testsuite/testcase elements and their
// counts, as Jenkins' and GitLab's JUnit readers take them), every miss a line of the failure's
// text, and escaping: a message with quotes, a less-than sign and an ampersand (an INVALID file's
// error quotes what it found) stays well-formed XML.
#include <gtest/gtest.h>

#include "base/xml_text.h"
#include "check/junit_report.h"

namespace ascent {
namespace {

TEST(JunitReport, OneTestcasePerMissionEveryMissInTheText) {
  const std::vector<JunitCase> cases{
      {"missions/a.yaml", JunitCase::Kind::pass, "3 values within tolerance", {}},
      {"missions/sub/b.yaml", JunitCase::Kind::failure, "final.speed: got 8 km/s", {"final.time: got 1 s", "final.speed: got 8 km/s"}},
      {"c.yaml", JunitCase::Kind::error, "c.yaml:2:3: found \"<x> & y\"", {}},
      {"missions/d.yaml", JunitCase::Kind::skipped, "no expect block", {}},
  };
  EXPECT_EQ(junit_xml(cases),
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<testsuites name=\"ascent check\" tests=\"4\" failures=\"1\" errors=\"1\" skipped=\"1\">\n"
            "  <testsuite name=\"ascent check\" tests=\"4\" failures=\"1\" errors=\"1\" skipped=\"1\">\n"
            "    <testcase classname=\"missions\" name=\"missions/a.yaml\">\n"
            "      <system-out>3 values within tolerance</system-out>\n"
            "    </testcase>\n"
            "    <testcase classname=\"missions/sub\" name=\"missions/sub/b.yaml\">\n"
            "      <failure message=\"final.speed: got 8 km/s\" type=\"mismatch\">final.time: got 1 s\n"
            "final.speed: got 8 km/s\n"
            "</failure>\n"
            "    </testcase>\n"
            "    <testcase classname=\".\" name=\"c.yaml\">\n"
            "      <error message=\"c.yaml:2:3: found &quot;&lt;x&gt; &amp; y&quot;\" type=\"invalid\">"
            "c.yaml:2:3: found \"&lt;x&gt; &amp; y\"</error>\n"
            "    </testcase>\n"
            "    <testcase classname=\"missions\" name=\"missions/d.yaml\">\n"
            "      <skipped message=\"no expect block\"/>\n"
            "    </testcase>\n"
            "  </testsuite>\n"
            "</testsuites>\n");
}

TEST(JunitReport, LineBreaksInAnAttributeAndCharactersXmlCannotHold) {
  EXPECT_EQ(xml_escaped("a\nb\tc", true), "a&#10;b&#9;c");
  EXPECT_EQ(xml_escaped("a\nb", false), "a\nb");
  EXPECT_EQ(xml_escaped(std::string("x\x01y"), false), "x\xEF\xBF\xBDy");
  EXPECT_EQ(xml_escaped("km/s ± 0.1", true), "km/s ± 0.1");  // UTF-8 passes through
}

}  // namespace
}  // namespace ascent
