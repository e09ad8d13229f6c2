#include "cli/stats_command.h"

#include <iostream>
#include <iterator>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/exit_status.h"
#include "report/csv_records.h"
#include "report/sweep_statistics.h"

namespace ascent {

CLI::App* add_stats_command(CLI::App& app, StatsOptions& options) {
  CLI::App* command = app.add_subcommand(
      "stats", "Statistics of a sweep's CSV over its ok rows: n, mean, sd, min, p0.135, p50, p99.865, max and the "
               "99.865 % point bounded with 90 % confidence");
  command->add_option("FILE", options.file, "A CSV written by ascent sweep; - reads standard input")->required();
  command->add_option("--column", options.columns, "A column to report (repeatable; default: every numeric column)")
      ->type_name("NAME")
      ->allow_extra_args(false);
  command->add_option("--format", options.format, "text (default) or json")->check(CLI::IsMember({"text", "json"}));
  command->footer(
      "Examples:\n"
      "  ascent stats sweep.csv\n"
      "  ascent stats sweep.csv --column final_perigee_altitude_km --column final_apogee_altitude_km --format json\n"
      "\n"
      "Exit status: 0, or 2 for a file that cannot be read, a column it does not have or one that holds text.");
  return command;
}

int run_stats(const StatsOptions& options) {
  const report::CsvTable table =
      options.file == "-"
          ? report::parse_csv(std::string(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()),
                              "<stdin>")
          : report::read_csv_file(options.file);
  const report::SweepStatistics statistics = report::sweep_statistics(table, options.columns);
  fmt::print("{}", options.format == "json" ? report::statistics_json(statistics) : report::statistics_text(statistics));
  return exit_ok;
}

}  // namespace ascent
