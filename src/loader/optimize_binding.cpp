#include "loader/optimize_binding.h"

#include <cmath>

#include <fmt/format.h>

#include "loader/field_table.h"
#include "loader/number_paths.h"
#include "loader/range_check.h"
#include "loader/suggest.h"
#include "loader/value_checks.h"
#include "vehicle/derive_stages.h"

namespace ascent::loader {

namespace {

using units::Kind;

const BlockSpec& optimize_spec() { return *mission_block().field("optimize")->block; }

// What a number's own bound allows, in words: "a time greater than 0".
std::string bound_words(const FieldSpec& field) {
  const std::string noun(units::info(field.unit).noun);
  switch (field.bound) {
    case Bound::positive: return noun + " greater than 0";
    case Bound::non_negative: return noun + " of 0 or more";
    case Bound::finite: return "a finite number";
    case Bound::within: return std::string(field.bound_words);
    case Bound::any: break;
  }
  return noun;
}

// The number `path` names, if an optimiser may vary it; else an error at the path saying why.
NumberPath variable_path(const Checked& path, const MissionSettings& m) {
  const auto found = find_number_path(m, path.text);
  if (!found) {
    std::vector<std::string> known;
    for (const NumberPath& p : number_paths(m)) known.push_back(p.text);
    std::string expected = "a path to a number of this mission: STAGE_ID.FIELD, STAGE_ID.tilt.FIELD, "
                           "STAGE_ID.attitude.pitch.N, environment.FIELD, launch.pitch_over.FIELD, launch_site.FIELD, "
                           "vehicle.payload or vehicle.STAGE_ID.FIELD";
    if (const auto guess = nearest(path.text, known)) expected += " (did you mean " + *guess + "?)";
    fail_semantic(path, path.written + " (this mission has no number there)", expected);
  }
  if (found->field->type == FieldType::integer) {
    fail_semantic(path, path.written + " (an integer)",
                  "a number that can take any value in its bounds: an integer (a stage's intervals) is no decision "
                  "variable");
  }
  const auto parameter = found->in_stage() ? varied_parameter_of(found->suffix()) : std::nullopt;
  if (m.vehicle && parameter && derived_from_vehicle(parameter->field)) {
    fail_semantic(path, path.written + " (derived from the vehicle)",
                  "a value the vehicle form leaves to the mission: a stage's duration, tilt or attitude, "
                  "vehicle.payload or a value of a vehicle stage");
  }
  if (found->field->key == "ignition_mass") {
    fail_semantic(path, path.written + " (a check on the masses, which nothing flies with)",
                  "a number the flight depends on");
  }
  return *found;
}

// One variable's start and bounds: of the path's kind, min below max, start between them, both
// bounds within the number's own range (so every trial can be flown as far as its bound goes).
OptimizeVariable variable(const BlockReader& r, const MissionSettings& m) {
  const Checked& path = *r.member("path");
  const NumberPath number = variable_path(path, m);
  const Kind kind = number.field->unit;
  OptimizeVariable v;
  v.path = path.text;
  v.start = of_kind(*r.member("start"), kind, v.path);
  v.min = of_kind(*r.member("min"), kind, v.path);
  v.max = of_kind(*r.member("max"), kind, v.path);
  const Checked& min = *r.member("min");
  const Checked& max = *r.member("max");
  if (!(v.min < v.max)) {
    const bool reversed = v.min > v.max;
    fail_semantic(max, fmt::format("max {} {} min {}{}", max.written, reversed ? "below" : "equal to", min.written,
                                   reversed ? " (bounds reversed)" : ""),
                  "min below max: min is the smallest value " + v.path + " may take, max the largest");
  }
  for (const char* key : {"min", "max"}) {
    const double value = key == std::string_view("min") ? v.min : v.max;
    const Checked& bound = *r.member(key);
    const std::string broken = bound_broken(*number.field, value);
    if (!broken.empty()) {
      fail_semantic(bound, fmt::format("{} ({} at {} {})", bound.written, v.path, amount(value, kind), broken),
                    fmt::format("a {} that {} can take: {}", key, v.path, bound_words(*number.field)));
    }
    // The model's own rule beyond the table's bound: a 3-D latitude excludes the poles, so a max
    // of 90 deg would optimise onto the pole (issue 23, item 9).
    if (const std::string model_broken = model_bound_broken(m, v.path, value); !model_broken.empty()) {
      fail_semantic(bound, fmt::format("{} ({} at {} {})", bound.written, v.path, amount(value, kind), model_broken),
                    fmt::format("a {} that {} can take: {}", key, v.path, model_bound_words(m, v.path)));
    }
  }
  if (!(v.start >= v.min && v.start <= v.max)) {
    const Checked& start = *r.member("start");
    fail_semantic(start, fmt::format("{} (outside min {} to max {})", start.written, min.written, max.written),
                  "a start from min to max");
  }
  return v;
}

// Where an objective or a constraint on a goal is measured: `at`, by default the last stage.
std::size_t at_stage(const BlockReader& r, const MissionSettings& m, const StageNamed& stage_named) {
  if (const Checked* at = r.member("at")) return stage_named(*at, at->written, at->text, "a stage id");
  return m.stages.size() - 1;
}

OptimizeObjective objective(const BlockReader& r, const MissionSettings& m, const StageNamed& stage_named) {
  OptimizeObjective o;
  o.maximize = r.member("maximize") != nullptr;  // exactly one of the two, by the shape
  const Checked& word = *r.member(o.maximize ? "maximize" : "minimize");
  bool named = false;
  for (const auto& c : objective_choices()) {
    if (c.name == word.text) {
      o.kind = c.value;
      named = true;
    }
  }
  if (!named) {
    o.kind = ObjectiveKind::goal;
    for (const GoalSpec& g : goals()) {
      if (g.key == word.text) o.goal = g.goal;
    }
    o.at_stage_index = at_stage(r, m, stage_named);
    return o;
  }
  if (const Checked* at = r.member("at")) {
    fail_semantic(*at, fmt::format("{} beside {}: {}", at->written, o.maximize ? "maximize" : "minimize", word.text),
                  "no at: final_mass and final_time are the end of the last stage's, payload the vehicle's; at goes "
                  "with a goal as the objective");
  }
  o.at_stage_index = m.stages.size() - 1;
  if (o.kind == ObjectiveKind::payload && !o.maximize) {
    fail_semantic(word, word.written + " minimised",
                  "maximize: payload (the largest payload the vehicle carries), or minimize final_mass, final_time "
                  "or a goal");
  }
  if (o.kind == ObjectiveKind::payload && !m.vehicle) {
    fail_semantic(word, word.written + " without a vehicle block",
                  "a vehicle block (the vehicle form), with vehicle.payload among the variables; or another "
                  "objective");
  }
  return o;
}

// A constraint's tolerance: as written (of the constraint's kind, above 0), or its default.
double tolerance(const BlockReader& r, Kind kind, const std::string& like, double default_si) {
  const Checked* written = r.member("tolerance");
  if (written == nullptr) return default_si;
  const double value = of_kind(*written, kind, like);
  if (!(value > 0.0)) fail_semantic(*written, written->written, std::string(units::info(kind).noun) + " greater than 0");
  return value;
}

OptimizeConstraint constraint(const BlockReader& r, const MissionSettings& m, const StageNamed& stage_named) {
  OptimizeConstraint c;
  for (const FlightLimitSpec& l : flight_limits()) {
    const Checked* limit = r.member(l.key);
    if (limit == nullptr) continue;
    if (const Checked* at = r.member("at")) {
      fail_semantic(*at, at->written + " beside " + std::string(l.key),
                    "no at: a flight limit holds over the whole flight");
    }
    c.form = OptimizeConstraint::Form::limit;
    c.limit = l.limit;
    c.value = limit->number;
    if (!(c.value > 0.0)) fail_semantic(*limit, limit->written, std::string(units::info(l.unit).noun) + " greater than 0");
    c.tolerance = tolerance(r, l.unit, r.path_of(l.key), 1e-6 * c.value);
    return c;
  }
  for (const GoalSpec& g : goals()) {
    const Checked* goal = r.member(g.key);
    if (goal == nullptr) continue;  // exactly one goal or limit, by the shape
    c.goal = g.goal;
    c.at_stage_index = at_stage(r, m, stage_named);
    if (goal->type == Checked::Type::number) {
      c.form = OptimizeConstraint::Form::equal;
      c.value = goal->number;
    } else {
      c.form = OptimizeConstraint::Form::bounded;  // at least one of min and max, by the shape
      const Checked* min = goal->member("min");
      const Checked* max = goal->member("max");
      if (min) c.min = min->number;
      if (max) c.max = max->number;
      if (min && max && !(*c.min <= *c.max)) {
        fail_semantic(*max, fmt::format("max {} below min {} (bounds reversed)", max->written, min->written),
                      "min at most max: min is the smallest value " + std::string(g.key) + " may take, max the largest");
      }
    }
    c.tolerance = tolerance(r, g.unit, r.path_of(g.key), g.default_tolerance);
    return c;
  }
  throw std::logic_error("optimize binding: a constraint without a goal or a limit passed the shape");
}

}  // namespace

std::optional<OptimizeSettings> bind_optimize(const BlockReader& root, const MissionSettings& m,
                                              const StageNamed& stage_named) {
  if (root.member("optimize") == nullptr) return std::nullopt;
  const BlockReader r = root.block("optimize");
  OptimizeSettings o;
  o.objective = objective(r, m, stage_named);

  const BlockSpec& variable_spec = *optimize_spec().field("vary")->block;
  const Checked& vary = *r.member("vary");
  for (std::size_t j = 0; j < vary.items.size(); ++j) {
    const BlockReader item(vary.items[j], variable_spec);
    o.vary.push_back(variable(item, m));
    for (std::size_t i = 0; i < j; ++i) {
      if (o.vary[i].path != o.vary[j].path) continue;
      const Checked& path = *item.member("path");
      fail_semantic(path, fmt::format("{} again (optimize.vary.{} names it)", path.written, i + 1),
                    "each path once in vary");
    }
  }
  if (o.objective.kind == ObjectiveKind::payload) {
    bool varied = false;
    for (const OptimizeVariable& v : o.vary) varied = varied || v.path == "vehicle.payload";
    if (!varied) {
      const Checked& word = *r.member("maximize");
      fail_semantic(word, word.written + ", while vary does not name vehicle.payload",
                    "vehicle.payload among the paths of vary: the payload is maximised by varying it");
    }
  }

  if (const Checked* constraints = r.member("constraints")) {
    const BlockSpec& constraint_spec = *optimize_spec().field("constraints")->block;
    std::size_t equalities = 0;
    for (const Checked& item : constraints->items) {
      o.constraints.push_back(constraint(BlockReader(item, constraint_spec), m, stage_named));
      if (o.constraints.back().form != OptimizeConstraint::Form::equal || ++equalities <= o.vary.size()) continue;
      // NLopt refuses more equalities than variables (and drops them all, silently); IPOPT stops
      // at once: the block cannot be solved as written.
      fail_semantic(item, fmt::format("{} equality constraints with {} variable{} to vary", equalities, o.vary.size(),
                                      o.vary.size() == 1 ? "" : "s"),
                    "at most as many equality constraints as optimize.vary has variables: vary more, or bound a "
                    "goal ({min: ..., max: ...}) instead of fixing it");
    }
  }

  o.method = value_named(optimize_method_choices(), r.text("method"));
  o.tolerance = r.number("tolerance");
  if (!(o.tolerance > 0.0 && o.tolerance <= 1e-2)) {
    fail_key(r, "tolerance", r.member("tolerance")->written,
             "a relative tolerance greater than 0 and at most 1e-2 (the default is 1e-9)");
  }
  o.max_evaluations = static_cast<int>(r.integer("max_evaluations"));  // at most 10^7 by the table
  return o;
}

}  // namespace ascent::loader
