#include "cli/sweep_command.h"

#include <sched.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "base/input_error.h"
#include "cli/exit_status.h"
#include "cli/interrupt.h"
#include "cli/progress_line.h"
#include "cli/mission_warnings.h"
#include "loader/load_mission.h"
#include "loader/yaml_scalar.h"
#include "output/output_folder.h"
#include "sweep/case_runner.h"
#include "sweep/ordered_pool.h"
#include "sweep/sweep_csv.h"
#include "sweep/sweep_plan.h"

namespace ascent {
namespace {

struct Shard {
  std::uint64_t index = 1;  // K
  std::uint64_t count = 1;  // N
};

Shard parse_shard(const std::string& text) {
  Shard shard;
  const auto slash = text.find('/');
  auto number = [&](std::size_t begin, std::size_t end, std::uint64_t& value) {
    const char* first = text.data() + begin;
    const char* last = text.data() + end;
    const auto result = std::from_chars(first, last, value);
    return begin < end && result.ec == std::errc() && result.ptr == last;
  };
  if (slash == std::string::npos || !number(0, slash, shard.index) || !number(slash + 1, text.size(), shard.count) ||
      shard.count == 0 || shard.index == 0 || shard.index > shard.count || shard.count > sweep::kMaxShards) {
    throw InputError(InputError::Kind::shape, "--shard", 0, 0, "", loader::quote_for_message(text),
                     fmt::format("K/N with 1 <= K <= N <= {}, such as 2/8 for the second of eight shards",
                                 sweep::kMaxShards));
  }
  return shard;
}

// Where the rows go: standard output, or FILE.partial renamed to FILE when the sweep has ended.
class RowSink {
 public:
  explicit RowSink(const std::string& out) : target_(out) {
    if (out.empty()) {
      file_ = stdout;
      return;
    }
    partial_ = out + ".partial";
    file_ = std::fopen(partial_.c_str(), "wb");
    if (file_ == nullptr) {
      throw OutputError(fmt::format("cannot write {}: {}", partial_, std::strerror(errno)));
    }
  }
  ~RowSink() {
    if (file_ != nullptr && file_ != stdout) std::fclose(file_);
  }
  RowSink(const RowSink&) = delete;
  RowSink& operator=(const RowSink&) = delete;

  // Complete rows, flushed at once so a reader of the file never waits for a buffer.
  void write(std::string_view rows) {
    std::fwrite(rows.data(), 1, rows.size(), file_);
    std::fflush(file_);
  }

  // The sweep ended: FILE.partial becomes FILE.
  void commit() {
    if (file_ == stdout) {
      std::fflush(stdout);
      return;
    }
    const bool failed = std::ferror(file_) != 0;
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    if (failed || !closed) throw OutputError(fmt::format("cannot write {}", partial_));
    std::error_code ec;
    std::filesystem::rename(partial_, target_, ec);
    if (ec) throw OutputError(fmt::format("cannot rename {} to {}: {}", partial_, target_, ec.message()));
  }

  // Interrupted: the rows written so far stay where they are.
  void keep_partial() {
    std::fflush(file_);
    if (file_ != stdout) {
      std::fclose(file_);
      file_ = nullptr;
    }
  }

  bool is_file() const { return !partial_.empty(); }
  const std::string& partial() const { return partial_; }

 private:
  std::string target_;
  std::string partial_;
  std::FILE* file_ = nullptr;
};

}  // namespace

unsigned available_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) return 1;
  const int count = CPU_COUNT(&set);
  return count > 0 ? static_cast<unsigned>(count) : 1;
}

CLI::App* add_sweep_command(CLI::App& app, SweepOptions& options) {
  CLI::App* command = app.add_subcommand("sweep", "Solve the mission for many values: one CSV row per case");
  command->add_option("MISSION", options.mission, "Mission file (YAML); - reads standard input")->required();
  command
      ->add_option("--vary", options.varies,
                   "PATH=SPEC: a list a,b,c, a range start:stop:step, or with --samples normal(mean,sd), "
                   "uniform(lo,hi), disperse(P%); several lists and ranges form a grid, the last fastest")
      ->type_name("PATH=SPEC")
      ->allow_extra_args(false)
      ->required();
  command->add_option("--samples", options.samples, "Draws per grid point, for the distributions")
      ->type_name("N")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1000000000}));
  // CLI11 reads "-1" into an unsigned as 2^64 - 1: a seed is a whole number from 0 up.
  command->add_option("--seed", options.seed, "Seed S of the draws (SplitMix64 of S, case, column)")
      ->type_name("S")
      ->check(CLI::Validator(
          [](const std::string& text) {
            return !text.empty() && text.find_first_not_of("0123456789") == std::string::npos
                       ? std::string()
                       : "found " + text + ", expected a whole number from 0 to 18446744073709551615";
          },
          "0..2^64-1"))
      ->capture_default_str();
  command->add_option("--jobs", options.jobs, "Worker threads (default: the CPUs this process may use)")
      ->type_name("N")
      ->check(CLI::Range(1u, 4096u));
  command->add_option("--shard", options.shard, "Run only shard K of N; the shards' outputs concatenate")
      ->type_name("K/N");
  command->add_option("--out", options.out, "Write FILE.csv (as FILE.csv.partial until the sweep ends)")
      ->type_name("FILE.csv")
      ->check(CLI::Validator([](std::string& file) { return file.empty() ? std::string("empty path") : std::string(); },
                             "", "non-empty"));
  command->add_option("--set", options.sets, "Override one value of the mission first; VALUE is a YAML scalar")
      ->type_name("PATH=VALUE")
      ->allow_extra_args(false);
  return command;
}

int run_sweep(const SweepOptions& options) {
  install_interrupt_handlers();
  std::vector<Override> overrides;
  for (const std::string& set : options.sets) overrides.push_back(parse_override(set));
  const MissionSettings mission = load_mission_file(options.mission, overrides);
  print_mission_warnings(mission);
  const sweep::SweepPlan plan = sweep::make_sweep_plan(mission, options.varies, options.samples, options.seed);
  const Shard shard = options.shard.empty() ? Shard{} : parse_shard(options.shard);
  const sweep::CaseRange cases = sweep::shard_cases(plan.case_count, shard.index, shard.count);
  const unsigned jobs = options.jobs > 0 ? options.jobs : available_cpus();

  // Opened before any case: an unwritable --out is exit 2 and costs no computing.
  RowSink sink(options.out);
  sink.write(sweep::sweep_csv_header(mission, plan));

  std::atomic<bool> stop{false};
  std::vector<std::unique_ptr<sweep::CaseRunner>> runners;
  std::vector<std::uint64_t> failures(jobs, 0);  // per worker, so no counter is shared
  for (unsigned w = 0; w < jobs; ++w) runners.push_back(std::make_unique<sweep::CaseRunner>(mission, plan, stop));

  ProgressLine progress(cases.size(), "cases");
  sweep::PoolCallbacks callbacks;
  callbacks.compute = [&](unsigned worker, std::uint64_t item, std::string& row) {
    runners[worker]->append_row(item, row);
    if (!runners[worker]->outcome().ok) ++failures[worker];
  };
  callbacks.emit = [&](std::string_view rows, std::uint64_t done) {
    if (!sink.is_file()) progress.clear();  // rows and the progress line may share the terminal
    sink.write(rows);
    progress.update(done);
  };
  callbacks.should_stop = [] { return interrupted(); };
  const sweep::PoolOutcome outcome = sweep::run_in_order(cases, jobs, stop, callbacks);

  if (outcome.stopped) {
    progress.clear();
    sink.keep_partial();
    print_error(fmt::format("interrupted after {} of {} cases{}", outcome.emitted, cases.size(),
                            sink.is_file() ? fmt::format("; {} keeps their rows", sink.partial()) : ""));
    return exit_interrupted;
  }
  progress.finish(outcome.emitted);
  sink.commit();
  std::uint64_t failed = 0;
  for (std::uint64_t f : failures) failed += f;
  if (failed > 0) {
    print_error(fmt::format("{} of {} cases failed (their rows say why)", failed, cases.size()));
    return exit_failed;
  }
  return exit_ok;
}

}  // namespace ascent
