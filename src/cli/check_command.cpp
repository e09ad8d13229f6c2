#include "cli/check_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "base/input_error.h"
#include "check/expectations.h"
#include "cli/exit_status.h"
#include "cli/interrupt.h"
#include "cli/mission_warnings.h"
#include "loader/load_mission.h"
#include "solve/solve_mission.h"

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
  Verdict verdict;
  std::string detail;
};

FileVerdict check_file(const std::string& file) {
  MissionSettings mission;
  try {
    mission = load_mission_file(file);
    print_mission_warnings(mission);
  } catch (const InputError& error) {
    return {Verdict::invalid, error.what()};
  }
  if (!mission.expect) return {Verdict::skip, "no expect block"};
  SolveObservers observers;
  // No iteration log for a batch of missions; the observer only makes Ctrl-C responsive.
  observers.on_trial = [](const TrialEvent&) { throw_if_interrupted(); };
  Summary summary;
  try {
    summary = solve_mission(mission, observers);
  } catch (const InputError& error) {
    return {Verdict::invalid, error.what()};
  } catch (const Interrupted&) {
    throw;
  } catch (const std::exception& error) {
    // A bug in one mission's solve must not hide the verdicts on the others.
    return {Verdict::fail, fmt::format("internal error: {}", error.what())};
  }
  throw_if_interrupted();
  const ExpectationResult result = check_expectations(*mission.expect, summary, mission);
  return {result.passed ? Verdict::pass : Verdict::fail, describe(result)};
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

}  // namespace

CLI::App* add_check_command(CLI::App& app, CheckOptions& options) {
  CLI::App* command = app.add_subcommand("check", "Solve every mission under the paths and compare with its expect block");
  command->add_option("PATH", options.paths, "Mission files or folders, searched recursively for *.yaml")
      ->capture_default_str();
  return command;
}

int run_check(const CheckOptions& options) {
  install_interrupt_handlers();
  std::vector<CheckItem> items;
  for (const std::string& path : options.paths) collect(path, items);

  int passed = 0, failed = 0, invalid = 0, skipped = 0;
  for (const CheckItem& item : items) {
    const FileVerdict verdict = item.error.empty() ? check_file(item.file) : FileVerdict{Verdict::invalid, item.error};
    switch (verdict.verdict) {
      case Verdict::pass: ++passed; break;
      case Verdict::fail: ++failed; break;
      case Verdict::invalid: ++invalid; break;
      case Verdict::skip: ++skipped; break;
    }
    fmt::print("{} {}: {}\n", verdict_word(verdict.verdict), item.file, verdict.detail);
    std::fflush(stdout);  // a long check shows its progress even through a pipe
  }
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
