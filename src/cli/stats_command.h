// `ascent stats FILE.csv [--column NAME]... [--format text|json]`: a sweep's CSV summarised over
// its ok rows (report/sweep_statistics.h): counts, the failures' reasons, and per numeric column
// n, mean, sd, min, the 0.135 %, 50 % and 99.865 % points, max, and the order statistic that
// bounds the 99.865 % point with 90 % confidence. Reads the file only; writes stdout.
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace ascent {

struct StatsOptions {
  std::string file;                  // a sweep's CSV; "-" reads standard input
  std::vector<std::string> columns;  // empty: every numeric column
  std::string format = "text";
};

CLI::App* add_stats_command(CLI::App& app, StatsOptions& options);

// Exit 0; throws InputError (exit 2) for an unreadable file or an unknown column.
int run_stats(const StatsOptions& options);

}  // namespace ascent
