#include "loader/target_binding.h"

#include <fmt/format.h>

#include "loader/field_table.h"
#include "loader/number_paths.h"

namespace ascent::loader {

namespace {

using units::Kind;

// The items of a list, or the value itself: one path or several read alike.
std::vector<const Checked*> items_of(const Checked& value) {
  std::vector<const Checked*> items;
  if (value.type != Checked::Type::list) return {&value};
  for (const Checked& item : value.items) items.push_back(&item);
  return items;
}

bool is_list(const Checked* value) { return value != nullptr && value->type == Checked::Type::list; }

// A varied value the stage lacks: a tilt window it has not, or a node past its table's end.
[[noreturn]] void missing_stage_value(const Checked& path, const StageParameter& p, const StageSettings& stage) {
  const std::string& id = stage.id;
  if (p.field != StageField::attitude_pitch && p.field != StageField::attitude_heading) {
    fail_semantic(path, path.written + " (" + id + " has no tilt window)",
                  "a value the stage has: give " + id + " a tilt block to vary its tilt");
  }
  const bool pitch = p.field == StageField::attitude_pitch;
  const std::string table = pitch ? "pitch" : "heading";
  if (!stage.attitude || (!pitch && stage.attitude->heading.empty())) {
    fail_semantic(path, path.written + " (" + id + " has no " + table + " table)",
                  "a value the stage has: give " + id + " an attitude block with a " + table + " table to vary its nodes");
  }
  const std::size_t n = pitch ? stage.attitude->pitch.size() : stage.attitude->heading.size();
  fail_semantic(path, fmt::format("{} ({}'s {} table has {} nodes)", path.written, id, table, n),
                fmt::format("a node of the table: {}.attitude.{}.N with N from 1 to {}", id, table, n));
}

// STAGE_ID.SUFFIX (the shape guarantees a known suffix) resolved to a stage value, by the resolver
// --vary and --set share (number_paths.h); what it cannot find is a stage id unknown or a tilt the
// stage lacks, each said in its own words.
StageParameter varied_parameter(const Checked& path, const MissionSettings& m, const StageNamed& stage_named) {
  const auto dot = path.text.find('.');
  const std::string id = path.text.substr(0, dot);
  StageParameter p = *varied_parameter_of(std::string_view(path.text).substr(dot + 1));
  p.stage_index = stage_named(path, path.written, id, "a path starting with a stage id");
  if (!find_number_path(m, path.text)) missing_stage_value(path, p, m.stages[p.stage_index]);
  return p;
}

// "flight_path_angle, altitude, speed, range": every goal key, in the table's order.
std::string all_goal_keys() {
  std::string out;
  for (const GoalSpec& g : goals()) out += (out.empty() ? "" : ", ") + std::string(g.key);
  return out;
}

std::string goal_keys_text(const std::vector<TargetGoal>& goals) {
  std::string out;
  for (const TargetGoal& g : goals) out += (out.empty() ? "" : ", ") + std::string(goal_spec(g.kind).key);
  return out.empty() ? "none" : out;
}

// A list beside `vary` must have one item per path.
void require_one_per_path(const Checked& list, std::size_t paths, const std::string& what) {
  if (list.items.size() == paths) return;
  fail_semantic(list, fmt::format("a list of {} {}", list.items.size(), list.items.size() == 1 ? "value" : "values"),
                fmt::format("{} {}, one per path in vary", paths, what));
}

// Per-path values from a list of one per path, or from one value of every path's kind.
std::vector<double> per_path(const Checked& value, const std::vector<TargetVariable>& vary, const std::string& what) {
  std::vector<double> out;
  if (is_list(&value)) {
    require_one_per_path(value, vary.size(), what);
    for (std::size_t j = 0; j < vary.size(); ++j) {
      out.push_back(of_kind(value.items[j], varied_kind(vary[j].parameter.field), vary[j].path));
    }
    return out;
  }
  for (const TargetVariable& v : vary) out.push_back(of_kind(value, varied_kind(v.parameter.field), v.path));
  return out;
}

void bind_secant_form(const BlockReader& r, TargetSettings& t, const std::vector<const Checked*>& goal_values) {
  TargetVariable& v = t.vary.front();
  if (t.goals.size() > 1) {
    fail_semantic(*goal_values[1],
                  fmt::format("both {} and {}", goal_spec(t.goals[0].kind).key, goal_spec(t.goals[1].kind).key),
                  "exactly one goal for the one value vary names (to meet n goals, vary a list of n paths, with "
                  "start: Newton's method)");
  }
  if (const Checked* start = r.member("start")) {
    fail_semantic(*start, "start beside one path in vary",
                  "guesses: [x1, x2], the secant method's two trial values (start goes with a list of paths)");
  }
  const Checked* guesses = r.member("guesses");
  if (guesses == nullptr) {
    fail_semantic(r.place_of("vary"), r.path_of("guesses"), "nothing (the key is missing)",
                  "guesses: the two trial values that start the secant method, of the kind of " + v.path);
  }
  const Kind kind = varied_kind(v.parameter.field);
  v.start = of_kind(guesses->items.at(0), kind, v.path);
  t.second_guess = of_kind(guesses->items.at(1), kind, v.path);
  const Checked& tolerance = *r.member("tolerance");
  if (is_list(&tolerance)) {
    fail_semantic(tolerance, "a list beside one path in vary", "one tolerance of the kind of " + v.path);
  }
  v.tolerance = of_kind(tolerance, kind, v.path);
}

void bind_newton_form(const BlockReader& r, TargetSettings& t) {
  const Checked& vary = *r.member("vary");
  if (t.goals.size() != t.vary.size()) {
    fail_semantic(vary,
                  fmt::format("{} paths for {} goal{} ({})", t.vary.size(), t.goals.size(), t.goals.size() == 1 ? "" : "s",
                              goal_keys_text(t.goals)),
                  "as many goals (of " + all_goal_keys() + ") as paths in vary");
  }
  if (const Checked* guesses = r.member("guesses")) {
    fail_semantic(*guesses, "guesses beside a list in vary",
                  "start: one starting value per path (guesses go with one path: the secant method)");
  }
  const Checked* start = r.member("start");
  if (start == nullptr) {
    fail_semantic(r.place_of("vary"), r.path_of("start"), "nothing (the key is missing)",
                  "start: one starting value per path in vary, each of its path's kind");
  }
  require_one_per_path(*start, t.vary.size(), "starting values");
  const std::vector<double> starts = per_path(*start, t.vary, "starting values");
  const std::vector<double> tolerances = per_path(*r.member("tolerance"), t.vary, "tolerances");
  for (std::size_t j = 0; j < t.vary.size(); ++j) {
    t.vary[j].start = starts[j];
    t.vary[j].tolerance = tolerances[j];
  }
}

// goal_tolerance: one quantity for a single goal, or a mapping by goal key.
void bind_goal_tolerances(const BlockReader& r, TargetSettings& t) {
  const Checked* tolerance = r.member("goal_tolerance");
  if (tolerance == nullptr) return;
  if (tolerance->type != Checked::Type::block) {
    if (t.goals.size() != 1) {
      fail_semantic(*tolerance, fmt::format("one goal_tolerance for {} goals", t.goals.size()),
                    "a mapping by goal key, e.g. goal_tolerance: {" + std::string(goal_spec(t.goals[0].kind).key) +
                        ": ..., " + std::string(goal_spec(t.goals[1].kind).key) + ": ...}");
    }
    const GoalSpec& goal = goal_spec(t.goals[0].kind);
    t.goals[0].tolerance = of_kind(*tolerance, goal.unit, r.path_of(goal.key));
    return;
  }
  for (const auto& [key, value] : tolerance->members) {
    bool found = false;
    for (TargetGoal& g : t.goals) {
      if (goal_spec(g.kind).key != key) continue;
      g.tolerance = value.number;  // of the goal's kind, by the table
      found = true;
    }
    if (!found) {
      fail_semantic(value, "a tolerance for " + key + ", which is not a goal of this target",
                    "tolerances only for its goals: " + goal_keys_text(t.goals));
    }
  }
}

}  // namespace

TargetSettings bind_target(const BlockReader& r, const MissionSettings& m, const StageNamed& stage_named) {
  TargetSettings t;
  const Checked& vary = *r.member("vary");
  t.method = is_list(&vary) ? TargetMethod::newton : TargetMethod::secant;
  const std::vector<const Checked*> paths = items_of(vary);
  for (std::size_t j = 0; j < paths.size(); ++j) {
    TargetVariable v;
    v.path = paths[j]->text;
    v.parameter = varied_parameter(*paths[j], m, stage_named);
    for (std::size_t i = 0; i < j; ++i) {
      if (t.vary[i].parameter.stage_index == v.parameter.stage_index && t.vary[i].parameter.field == v.parameter.field &&
          t.vary[i].parameter.node == v.parameter.node) {
        fail_semantic(*paths[j], fmt::format("{} again (item {} names it)", paths[j]->written, i + 1),
                      "a different stage value: each path once in vary");
      }
    }
    t.vary.push_back(v);
  }
  t.at_stage_index = m.stages.size() - 1;
  if (const Checked* at = r.member("at")) t.at_stage_index = stage_named(*at, at->written, at->text, "a stage id");
  std::vector<const Checked*> goal_values;  // in the table's goal order
  for (const auto& g : goals()) {
    if (const Checked* goal = r.member(g.key)) {
      t.goals.push_back({g.goal, goal->number, g.default_tolerance, goal->written_unit});
      goal_values.push_back(goal);
    }
  }
  if (t.method == TargetMethod::secant) {
    bind_secant_form(r, t, goal_values);
  } else {
    bind_newton_form(r, t);
  }
  bind_goal_tolerances(r, t);
  t.max_iterations = static_cast<int>(r.integer("max_iterations"));  // at most 1000 by the table
  return t;
}

ExpectedTarget bind_expected_target(const BlockReader& r, const TargetSettings& target) {
  const Checked& value = *r.member("value");
  const Checked* tolerance = r.member("tolerance");
  const Checked* rel = r.member("rel_tolerance");
  const bool several = target.method == TargetMethod::newton;
  if (is_list(&value) != several) {
    fail_semantic(value, several ? "one value" : "a list",
                  several ? fmt::format("a list of {} values, one per path of the target's vary", target.vary.size())
                          : "one value, of the kind of " + target.vary.front().path);
  }
  if (!several && is_list(tolerance)) {
    fail_semantic(*tolerance, "a list", "one tolerance, of the kind of " + target.vary.front().path);
  }
  const std::vector<double> values = per_path(value, target.vary, "values");
  const std::vector<double> tolerances = tolerance ? per_path(*tolerance, target.vary, "tolerances") : std::vector<double>{};
  ExpectedTarget expected;
  for (std::size_t j = 0; j < values.size(); ++j) {
    ExpectedValue v;
    v.value = values[j];
    if (tolerance) v.tolerance = tolerances[j];
    if (rel) v.rel_tolerance = rel->number;
    expected.values.push_back(v);
  }
  return expected;
}

}  // namespace ascent::loader
