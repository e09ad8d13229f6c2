// `ascent check --junit FILE.xml`: the verdicts as JUnit XML, the report CI servers read (GitLab,
// Jenkins, GitHub's test reporters): one <testsuite> "ascent check", one <testcase> per mission
// file, in the order checked. A FAIL is a <failure> whose message is the check line's worst miss
// and whose text lists every value that missed, one a line; an INVALID file is an <error>, a
// file without `expect` is <skipped>. No times, no host, no timestamp: the same verdicts give the
// same bytes, whatever --jobs was.
#pragma once

#include <string>
#include <vector>

namespace ascent {

struct JunitCase {
  enum class Kind { pass, failure, error, skipped };
  std::string file;     // the mission file as checked: the testcase's name
  Kind kind = Kind::pass;
  std::string message;  // the check line's text after "FILE: "
  std::vector<std::string> details;  // a failure's every miss; empty otherwise
};

std::string junit_xml(const std::vector<JunitCase>& cases);

}  // namespace ascent
