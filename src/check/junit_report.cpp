#include "check/junit_report.h"

#include <fmt/format.h>

#include "base/xml_text.h"

namespace ascent {

namespace {

// The folder of `file` as classname (CI servers group test cases by it), "." for none.
std::string class_name(const std::string& file) {
  const std::size_t slash = file.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : file.substr(0, slash);
}

}  // namespace

std::string junit_xml(const std::vector<JunitCase>& cases) {
  int failures = 0, errors = 0, skipped = 0;
  for (const JunitCase& c : cases) {
    failures += c.kind == JunitCase::Kind::failure;
    errors += c.kind == JunitCase::Kind::error;
    skipped += c.kind == JunitCase::Kind::skipped;
  }
  const std::string counts =
      fmt::format("tests=\"{}\" failures=\"{}\" errors=\"{}\" skipped=\"{}\"", cases.size(), failures, errors, skipped);
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format("<testsuites name=\"ascent check\" {}>\n", counts);
  out += fmt::format("  <testsuite name=\"ascent check\" {}>\n", counts);
  for (const JunitCase& c : cases) {
    out += fmt::format("    <testcase classname=\"{}\" name=\"{}\"", xml_escaped(class_name(c.file), true),
                       xml_escaped(c.file, true));
    const std::string message = xml_escaped(c.message, true);
    switch (c.kind) {
      case JunitCase::Kind::pass:
        out += fmt::format(">\n      <system-out>{}</system-out>\n    </testcase>\n", xml_escaped(c.message, false));
        break;
      case JunitCase::Kind::skipped:
        out += fmt::format(">\n      <skipped message=\"{}\"/>\n    </testcase>\n", message);
        break;
      case JunitCase::Kind::error:
        out += fmt::format(">\n      <error message=\"{}\" type=\"invalid\">{}</error>\n    </testcase>\n", message,
                           xml_escaped(c.message, false));
        break;
      case JunitCase::Kind::failure: {
        std::string text;
        for (const std::string& line : c.details) text += xml_escaped(line, false) + "\n";
        out += fmt::format(">\n      <failure message=\"{}\" type=\"mismatch\">{}</failure>\n    </testcase>\n", message,
                           text);
        break;
      }
    }
  }
  out += "  </testsuite>\n</testsuites>\n";
  return out;
}

}  // namespace ascent
