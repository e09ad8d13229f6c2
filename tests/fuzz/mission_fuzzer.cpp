// libFuzzer target over ascent's whole front end, as `ascent solve` and `ascent sweep` drive it:
// mission text, `--set` and `--vary PATH=SPEC` arguments -> load (YAML, shape, semantic checks)
// -> a short solve -> every writer; and the sweep plan -> a case or two -> their CSV rows.
//
// Input format: the mission text, then any number of arguments, each after a NUL byte
// ("MISSION\0PATH=VALUE\0--vary PATH=SPEC\0--samples 3"). An argument is a `--set` value unless
// it starts with "--vary ", "--samples " or "--seed ". NUL is the one byte a mission cannot hold
// (YAML forbids it and the loader rejects it), so the split loses nothing, and the seed corpus
// (missions/ and the bad fixtures, which contain no NUL) feeds the mission part as it is.
//
// What counts as a finding, besides the sanitizers' reports and a crash or a hang:
//  * the loader throwing anything but InputError, or an InputError whose message does not start
//    with the name of what was read ("m.yaml" or "--set") or says nothing;
//  * a loaded mission whose resolved form (summary.json's mission_resolved) does not load again:
//    resolved_mission.cpp promises that it gives the same settings back; nor its YAML form
//    (mission-resolved.yaml's writer), or not to the same settings;
//  * an ok solve whose mission-resolved.yaml does not load, or flies to another final state;
//  * a solve that fails without a reason, or a summary.json that is not one well-formed JSON
//    document (checked with yaml-cpp: JSON is YAML 1.2);
//  * anything but an Interrupted-like budget stop escaping the solve;
//  * a sweep plan that throws anything but InputError, shards that do not tile the cases, or a
//    CSV row whose field count differs from the header's.
// Each is an abort() with a line on stderr, so libFuzzer keeps the input.
//
// The solve is kept short so that an execution costs milliseconds, not minutes: after the loader
// has accepted the mission, every stage flies at most kMaxIntervals RK4 steps (the contract
// allows 10^6), dopri5 at most kMaxDopri5StepsPerStage trial steps a stage (plus a few per known
// time; a valid stage takes a few hundred) and the solve stops after kMaxTrials trial flights (the CLI's interrupt path: an
// observer throws); sweep cases, which the fuzzer cannot interrupt per trial, get at most
// kMaxSweepIterations secant updates; an optimisation flies at most kMaxOptimizationFlights
// (its max_evaluations, which ends it as not_optimal or infeasible: it reports no trials to stop).
// All this changes only how long a flight is computed, never what is checked.
#include <algorithm>
#include <atomic>
#include <charconv>
#include <optional>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "base/input_error.h"
#include "base/json_writer.h"
#include "check/expectations.h"
#include "loader/load_mission.h"
#include "loader/mission_yaml.h"
#include "output/summary_json.h"
#include "output/text_report.h"
#include "output/trajectory_csv.h"
#include "solve/resolved_settings.h"
#include "solve/solve_mission.h"
#include "sweep/case_runner.h"
#include "sweep/sweep_csv.h"
#include "sweep/sweep_plan.h"

namespace {

constexpr int kMaxIntervals = 24;
constexpr std::size_t kMaxTrials = 24;
constexpr int kMaxSweepIterations = 4;
constexpr int kMaxOptimizationFlights = 30;
// dopri5's cap on one stage's work (IntegratorSettings::max_steps_per_stage, 10^6 steps and 100
// per known time in a mission), lowered like the RK4 mesh: a wild steering angle then fails
// integration_failed after milliseconds, not seconds.
constexpr std::size_t kMaxDopri5StepsPerStage = 2000;
constexpr std::size_t kMaxDopri5StepsPerBreakpoint = 10;

// Every stage at most kMaxIntervals RK4 steps, an optimisation at most kMaxOptimizationFlights.
void shorten(ascent::MissionSettings& mission) {
  for (ascent::StageSettings& stage : mission.stages) stage.intervals = std::min(stage.intervals, kMaxIntervals);
  mission.integrator.max_steps_per_stage = std::min(mission.integrator.max_steps_per_stage, kMaxDopri5StepsPerStage);
  mission.integrator.max_steps_per_breakpoint =
      std::min(mission.integrator.max_steps_per_breakpoint, kMaxDopri5StepsPerBreakpoint);
  if (mission.optimize) mission.optimize->max_evaluations = std::min(mission.optimize->max_evaluations, kMaxOptimizationFlights);
}
const std::string kMissionName = "m.yaml";

[[noreturn]] void finding(const std::string& what, const std::string& detail) {
  std::fprintf(stderr, "FINDING: %s\n%s\n", what.c_str(), detail.c_str());
  std::abort();
}

struct BudgetSpent {};

struct FuzzInput {
  std::string_view mission;
  std::vector<std::string_view> sets;
  std::vector<std::string> varies;
  std::optional<std::uint64_t> samples;
  std::uint64_t seed = 0;
};

bool take_prefix(std::string_view& text, std::string_view prefix) {
  if (text.substr(0, prefix.size()) != prefix) return false;
  text.remove_prefix(prefix.size());
  return true;
}

// As CLI11 reads --samples and --seed: an unsigned decimal number, or nothing.
std::optional<std::uint64_t> number(std::string_view text) {
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

FuzzInput split(std::string_view data) {
  FuzzInput input;
  std::size_t nul = data.find('\0');
  input.mission = data.substr(0, nul);
  while (nul != std::string_view::npos) {
    data.remove_prefix(nul + 1);
    nul = data.find('\0');
    std::string_view argument = data.substr(0, nul);
    if (take_prefix(argument, "--vary ")) {
      input.varies.emplace_back(argument);
    } else if (take_prefix(argument, "--samples ")) {
      input.samples = number(argument);
    } else if (take_prefix(argument, "--seed ")) {
      input.seed = number(argument).value_or(0);
    } else {
      input.sets.push_back(argument);
    }
  }
  return input;
}

void check_input_error(const ascent::InputError& error) {
  const std::string message = error.what();
  if (message.size() < 8) finding("an InputError with no message", message);
  if (message.rfind(kMissionName, 0) != 0 && message.rfind("--set", 0) != 0) {
    finding("an InputError that does not name what was read", message);
  }
}

// The loader's whole contract on bad input: an InputError, nothing else.
template <class Load>
bool load_or_reject(Load&& load, ascent::MissionSettings& mission) {
  try {
    mission = load();
    return true;
  } catch (const ascent::InputError& error) {
    check_input_error(error);
    return false;
  } catch (const std::exception& error) {
    finding("the loader threw something other than InputError", error.what());
  }
}

void check_resolved_round_trip(const ascent::MissionSettings& mission) {
  ascent::JsonWriter out;
  ascent::write_resolved_mission(out, mission);
  try {
    ascent::load_mission_text(out.str(), kMissionName);
  } catch (const ascent::InputError& error) {
    finding("a loaded mission whose resolved form does not load", std::string(error.what()) + "\n" + out.str());
  }
  const std::string yaml = ascent::resolved_mission_yaml(mission);
  ascent::MissionSettings again;
  try {
    again = ascent::load_mission_text(yaml, kMissionName);
  } catch (const ascent::InputError& error) {
    finding("a loaded mission whose YAML form does not load", std::string(error.what()) + "\n" + yaml);
  }
  ascent::JsonWriter out_again;
  ascent::write_resolved_mission(out_again, again);
  if (out_again.str() != out.str()) finding("a loaded mission whose YAML form loads to other settings", yaml);
}

// mission-resolved.yaml of an ok solve, written for the working directory (where kMissionName
// is), loads and flies to the same final state without a target.
void check_resolved_flight(const ascent::MissionSettings& mission, const ascent::Summary& summary) {
  const std::string yaml = ascent::resolved_mission_yaml(ascent::resolved_settings(mission, summary, "."));
  ascent::MissionSettings resolved;
  try {
    resolved = ascent::load_mission_text(yaml, kMissionName);
  } catch (const ascent::InputError& error) {
    finding("an ok solve whose mission-resolved.yaml does not load", std::string(error.what()) + "\n" + yaml);
  }
  const ascent::Summary again = ascent::solve_mission(resolved);
  const auto same = [](const ascent::StateRecord& a, const ascent::StateRecord& b) {
    return a.time_s == b.time_s && a.speed_m_s == b.speed_m_s && a.flight_path_angle_rad == b.flight_path_angle_rad &&
           a.altitude_m == b.altitude_m && a.range_m == b.range_m && a.mass_kg == b.mass_kg;
  };
  if (!again.ok() || !again.targets.empty() || !again.final || !same(*again.final, *summary.final)) {
    finding("an ok solve whose mission-resolved.yaml flies another flight", yaml);
  }
}

void check_json(const std::string& json) {
  try {
    const YAML::Node document = YAML::Load(json);
    if (!document.IsMap()) finding("summary.json is not an object", json);
  } catch (const YAML::Exception& error) {
    finding("summary.json is not well-formed JSON", error.what() + std::string("\n") + json);
  }
}

void solve_briefly(ascent::MissionSettings mission) {
  shorten(mission);
  std::size_t trials = 0;
  std::string csv;
  ascent::SolveObservers observers;
  observers.on_trial = [&](const ascent::TrialEvent&) {
    if (++trials > kMaxTrials) throw BudgetSpent{};
  };
  observers.on_trajectory = [&](const ascent::TrajectoryRow& row) {
    csv += ascent::format_trajectory_row(row, mission.stages.at(row.stage_index).id, mission.flight.model);
  };
  ascent::Summary summary;
  try {
    summary = ascent::solve_mission(mission, observers);
  } catch (const BudgetSpent&) {
    return;
  }
  if (!summary.ok() && summary.reason.empty()) finding("a failed solve without a reason", summary_json(summary, mission));
  const std::string json = ascent::summary_json(summary, mission);
  check_json(json);
  ascent::text_report(summary, mission);
  if (mission.expect) ascent::describe(ascent::check_expectations(*mission.expect, summary, mission));
  if (summary.ok()) check_resolved_flight(mission, summary);
}

// Fields of one CSV line (RFC 4180: quoted fields may hold commas and doubled quotes).
std::size_t csv_field_count(std::string_view line) {
  std::size_t fields = 1;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) ++fields;
  }
  return fields;
}

void check_shards(std::uint64_t case_count) {
  for (std::uint64_t shards : {1, 2, 3, 7}) {
    std::uint64_t next = 1;
    for (std::uint64_t k = 1; k <= shards; ++k) {
      const ascent::sweep::CaseRange range = ascent::sweep::shard_cases(case_count, k, shards);
      if (range.size() != 0 && range.first != next) {
        finding("shards that do not tile the cases", std::to_string(case_count) + " cases, shard " + std::to_string(k));
      }
      next += range.size();
    }
    if (next != case_count + 1) finding("shards that do not cover the cases", std::to_string(case_count));
  }
}

void sweep_briefly(ascent::MissionSettings mission, const FuzzInput& input) {
  using namespace ascent::sweep;
  shorten(mission);
  for (ascent::TargetSettings& target : mission.targets) {
    target.max_iterations = std::min(target.max_iterations, kMaxSweepIterations);
  }
  SweepPlan plan;
  try {
    plan = make_sweep_plan(mission, input.varies, input.samples, input.seed);
  } catch (const ascent::InputError& error) {
    if (std::string(error.what()).empty()) finding("a sweep InputError with no message", "");
    return;
  } catch (const std::exception& error) {
    finding("make_sweep_plan threw something other than InputError", error.what());
  }
  check_shards(plan.case_count);
  const std::string header = sweep_csv_header(mission, plan);
  const std::atomic<bool> stop{false};
  CaseRunner runner(mission, plan, stop);
  for (std::uint64_t case_number : {std::uint64_t{1}, plan.case_count}) {
    std::string row;
    runner.append_row(case_number, row);
    if (row.empty() || row.back() != '\n' || csv_field_count(row) != csv_field_count(header)) {
      finding("a sweep row that does not fit its header", header + row);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const FuzzInput input = split(std::string_view(reinterpret_cast<const char*>(data), size));
  std::vector<ascent::Override> overrides;
  for (std::string_view set : input.sets) {
    try {
      overrides.push_back(ascent::parse_override(set));
    } catch (const ascent::InputError& error) {
      check_input_error(error);
      return 0;
    } catch (const std::exception& error) {
      finding("parse_override threw something other than InputError", error.what());
    }
  }
  ascent::MissionSettings mission;
  if (!load_or_reject([&] { return ascent::load_mission_text(input.mission, kMissionName, overrides); }, mission)) {
    return 0;
  }
  check_resolved_round_trip(mission);
  if (input.varies.empty()) {
    solve_briefly(mission);
  } else {
    sweep_briefly(mission, input);
  }
  return 0;
}
