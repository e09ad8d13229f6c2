// `ascent sweep MISSION.yaml --vary PATH=SPEC [--vary PATH=SPEC]... [--samples N --seed S]
//  [--jobs N] [--shard K/N] [--out FILE.csv] [--set PATH=VALUE]...`
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace ascent {

struct SweepOptions {
  std::string mission;              // "-" reads standard input
  std::vector<std::string> varies;  // PATH=SPEC
  std::vector<std::string> sets;    // PATH=VALUE, applied to the mission before the sweep
  std::optional<std::uint64_t> samples;
  std::uint64_t seed = 0;
  unsigned jobs = 0;                // 0: the CPUs this process may use
  std::string shard;                // "K/N"; empty: every case
  std::string out;                  // empty: standard output
};

CLI::App* add_sweep_command(CLI::App& app, SweepOptions& options);

// Runs the sweep; returns 0 when every case is ok, 1 when any failed, 130 when interrupted (the
// rows completed in order kept). Throws InputError or OutputError (exit 2) before any case runs.
int run_sweep(const SweepOptions& options);

// The CPUs this process may run on (its affinity mask), at least 1.
unsigned available_cpus();

}  // namespace ascent
