#include "cli/check_command.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "base/input_error.h"
#include "check/expectations.h"
#include "check/junit_report.h"
#include "cli/atomic_file.h"
#include "cli/exit_status.h"
#include "cli/interrupt.h"
#include "cli/mission_warnings.h"
#include "cli/sweep_command.h"
#include "loader/load_mission.h"
#include "solve/solve_mission.h"
#include "sweep/ordered_pool.h"

namespace ascent {
namespace fs = std::filesystem;
namespace {

// A path to check: a mission file, or one that could not be listed (then `error` says why).
struct CheckItem {
  std::string file;
  std::string error;
};

// The *.yaml files under `path`, sorted so that runs and their logs are comparable. A file named
// on the command line is taken whatever its extension: the user chose it.
void collect(const std::string& path, std::vector<CheckItem>& items) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found) {
    items.push_back({path, "no such file or folder"});
    return;
  }
  if (!fs::is_directory(status)) {
    items.push_back({path, {}});
    return;
  }
  std::vector<std::string> found;
  for (fs::recursive_directory_iterator it(path, fs::directory_options::follow_directory_symlink, ec), end;
       !ec && it != end; it.increment(ec)) {
    if (it->path().extension() == ".yaml" && it->is_regular_file()) found.push_back(it->path().generic_string());
  }
  if (ec) {
    items.push_back({path, fmt::format("cannot list: {}", ec.message())});
    return;
  }
  std::sort(found.begin(), found.end());
  if (found.empty()) fmt::print(stderr, "ascent: check: no *.yaml files under {}\n", path);
  for (std::string& file : found) items.push_back({std::move(file), {}});
}

enum class Verdict { pass, fail, invalid, skip };

struct FileVerdict {
  Verdict verdict = Verdict::invalid;
  std::string detail;                // the check line's text after "FILE: "
  std::vector<std::string> misses;   // a FAIL's every missed value, for the JUnit report
};

FileVerdict check_file(const std::string& file) {
  MissionSettings mission;
  try {
    mission = load_mission_file(file);
    print_mission_warnings(mission);
  } catch (const InputError& error) {
    return {Verdict::invalid, error.what(), {}};
  }
  if (!mission.expect) return {Verdict::skip, "no expect block", {}};
  SolveObservers observers;
  // No iteration log for a batch of missions; the observer only makes Ctrl-C responsive.
  observers.on_trial = [](const TrialEvent&) { throw_if_interrupted(); };
  Summary summary;
  try {
    summary = solve_mission(mission, observers);
  } catch (const InputError& error) {
    return {Verdict::invalid, error.what(), {}};
  } catch (const Interrupted&) {
    throw;
  } catch (const std::exception& error) {
    // A bug in one mission's solve must not hide the verdicts on the others.
    const std::string message = fmt::format("internal error: {}", error.what());
    return {Verdict::fail, message, {message}};
  }
  throw_if_interrupted();
  const ExpectationResult result = check_expectations(*mission.expect, summary, mission);
  return {result.passed ? Verdict::pass : Verdict::fail, describe(result), describe_misses(result)};
}

const char* verdict_word(Verdict verdict) {
  switch (verdict) {
    case Verdict::pass: return "PASS";
    case Verdict::fail: return "FAIL";
    case Verdict::invalid: return "INVALID";
    case Verdict::skip: return "SKIP";
  }
  return "";
}

JunitCase::Kind junit_kind(Verdict verdict) {
  switch (verdict) {
    case Verdict::pass: return JunitCase::Kind::pass;
    case Verdict::fail: return JunitCase::Kind::failure;
    case Verdict::invalid: return JunitCase::Kind::error;
    case Verdict::skip: return JunitCase::Kind::skipped;
  }
  return JunitCase::Kind::error;
}

}  // namespace

CLI::App* add_check_command(CLI::App& app, CheckOptions& options) {
  CLI::App* command = app.add_subcommand("check", "Solve every mission under the paths and compare with its expect block");
  command->add_option("PATH", options.paths, "Mission files or folders, searched recursively for *.yaml")
      ->capture_default_str();
  command->add_option("--junit", options.junit, "Also write the verdicts as JUnit XML, one testcase per mission")
      ->type_name("FILE.xml")
      ->check(CLI::Validator([](std::string& file) { return file.empty() ? std::string("empty path") : std::string(); },
                             "", "non-empty"));
  command->add_option("--jobs", options.jobs, "Missions solved at once (default: the CPUs this process may use)")
      ->type_name("N")
      ->check(CLI::Range(1u, 4096u));
  command->footer(
      "Examples:\n"
      "  ascent check missions\n"
      "  ascent check missions/rally6 --junit check.xml --jobs 2\n"
      "\n"
      "Exit status: 0 every file passed, 1 a file failed, 2 a file is invalid (or --junit cannot be written).");
  return command;
}

int run_check(const CheckOptions& options) {
  install_interrupt_handlers();
  if (!options.junit.empty()) check_file_writable(options.junit);
  std::vector<CheckItem> items;
  for (const std::string& path : options.paths) collect(path, items);
  const unsigned jobs = options.jobs > 0 ? options.jobs : available_cpus();

  // Each mission is solved on a worker, its verdict kept in its own slot; the lines are printed
  // in the items' order as they complete (sweep/ordered_pool.h), so the output is the same for
  // any --jobs.
  std::vector<FileVerdict> verdicts(items.size());
  int passed = 0, failed = 0, invalid = 0, skipped = 0;
  std::atomic<bool> stop{false};
  sweep::PoolCallbacks callbacks;
  callbacks.compute = [&](unsigned, std::uint64_t item, std::string& line) {
    const CheckItem& checked = items[item - 1];
    FileVerdict& verdict = verdicts[item - 1];
    verdict = checked.error.empty() ? check_file(checked.file) : FileVerdict{Verdict::invalid, checked.error, {}};
    line = fmt::format("{} {}: {}\n", verdict_word(verdict.verdict), checked.file, verdict.detail);
  };
  callbacks.emit = [&](std::string_view lines, std::uint64_t) {
    fmt::print("{}", lines);
    std::fflush(stdout);  // a long check shows its progress even through a pipe
  };
  callbacks.should_stop = [] { return interrupted(); };
  const sweep::PoolOutcome outcome = sweep::run_in_order({1, items.size()}, jobs, stop, callbacks);
  if (outcome.stopped) throw Interrupted();

  std::vector<JunitCase> cases;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const FileVerdict& verdict = verdicts[i];
    switch (verdict.verdict) {
      case Verdict::pass: ++passed; break;
      case Verdict::fail: ++failed; break;
      case Verdict::invalid: ++invalid; break;
      case Verdict::skip: ++skipped; break;
    }
    cases.push_back({items[i].file, junit_kind(verdict.verdict), verdict.detail, verdict.misses});
  }
  // The report before the closing line: a check whose report cannot be written is exit 2.
  if (!options.junit.empty()) write_file_atomically(options.junit, junit_xml(cases));
  // The contract's "N passed, N failed" counts PASS and FAIL lines only; an INVALID file was never
  // compared, so it is not a failure of its expectations, and is counted on its own, as SKIP is.
  std::string closing = fmt::format("{} passed, {} failed", passed, failed);
  if (invalid > 0) closing += fmt::format(", {} invalid", invalid);
  if (skipped > 0) closing += fmt::format(", {} skipped", skipped);
  fmt::print("{}\n", closing);
  if (invalid > 0) return exit_invalid_input;
  return failed > 0 ? exit_failed : exit_ok;
}

}  // namespace ascent
