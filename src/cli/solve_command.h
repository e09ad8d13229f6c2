// `ascent solve MISSION.yaml [--out DIR] [--set PATH=VALUE]... [--format text|json]`
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace ascent {

struct SolveOptions {
  std::string mission;            // "-" reads standard input
  std::string out;                // empty: out/<name>
  std::vector<std::string> sets;  // PATH=VALUE, applied in order before validation
  std::string format = "text";    // of stdout: text | json
  unsigned jobs = 0;              // an optimisation's gradient flights in parallel; 0: the CPUs usable
};

CLI::App* add_solve_command(CLI::App& app, SolveOptions& options);

// Load, solve, write the output folder, print the result. Returns the exit status; throws
// InputError or OutputError (exit 2) and Interrupted (exit 130), having written nothing.
int run_solve(const SolveOptions& options);

}  // namespace ascent
