// `ascent study [MISSION...] [--repeats N]` (not listed in --help: a developer's command): the
// integrator study of each mission (study/study_tables.h) as markdown on stdout, the README's
// accuracy tables. Default missions: the report's Run 1 and Run 2, missions/rally6/problem-1.yaml
// and problem-2.yaml, found as cli/default_missions.h says. Progress goes to stderr.
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace ascent {

struct StudyOptions {
  std::vector<std::string> missions;  // none: the defaults (cli/default_missions.h)
  int repeats = 5;  // each fixed-value flight timed this many times (the best counts); 0: no times
};

CLI::App* add_study_command(CLI::App& app, StudyOptions& options);

int run_study(StudyOptions options);

}  // namespace ascent
