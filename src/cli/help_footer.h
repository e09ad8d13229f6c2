// The end of `ascent --help`: a few commands to start from and what the exit status means
// (interface.md, "Commands"), so a newcomer and a CI script need nothing else to begin. Every
// example runs, in order, from a folder holding missions/ (tests/cli/usage.sh runs them).
#pragma once

#include <string>

namespace ascent {

std::string top_level_help_footer();

}  // namespace ascent
