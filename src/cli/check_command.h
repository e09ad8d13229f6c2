// `ascent check [PATH]... [--junit FILE.xml] [--jobs N]`: solve every *.yaml under the paths and
// compare with its `expect`. One line per file on stdout, in the sorted order whatever --jobs is,
// then "N passed, N failed". Writes no files but the --junit report (check/junit_report.h),
// whole or not at all.
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace ascent {

struct CheckOptions {
  std::vector<std::string> paths{"missions"};  // files or folders (searched recursively)
  std::string junit;  // empty: no JUnit XML
  unsigned jobs = 0;  // missions solved at once; 0: the CPUs this process may use
};

CLI::App* add_check_command(CLI::App& app, CheckOptions& options);

// Exit 2 if any file is invalid, else 1 if any failed, else 0; throws Interrupted.
int run_check(const CheckOptions& options);

}  // namespace ascent
