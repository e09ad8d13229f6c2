// The contract's semantic checks ("which a schema cannot express"), on bound settings. Each
// message points at the value to change and says which bound it broke, with the numbers.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "loader/bind.h"
#include "loader/block_reader.h"
#include "loader/guidance_checks.h"
#include "loader/range_check.h"
#include "loader/value_checks.h"
#include "settings/staging_mass.h"
#include "vehicle/derive_stages.h"

namespace ascent::loader {

namespace {

using units::Kind;

class Checker {
 public:
  Checker(const MissionSettings& m, const Checked& mission) : m_(m), root_(mission, mission_block()) {}

  void run() {
    const BlockReader env = root_.block("environment");
    require_bounds(env, *mission_block().field("environment")->block, &m_.environment);
    if (const Checked* wind = env.member("wind")) this->wind(*wind);
    double stage_start_s = 0.0;
    for (std::size_t i = 0; i < m_.stages.size(); ++i) {
      stage(i, stage_start_s);
      stage_start_s += m_.stages[i].duration_s;
    }
    lift_off();
    pitch_over_before_tilt();
    for (std::size_t j = 0; j < m_.targets.size(); ++j) target(j);
    if (m_.optimize) optimize();
    if (m_.launch_site) launch_site();
    if (!planar()) rotating_earth_site();
    check_guidance(m_, root_);
    if (m_.expect) expect();
  }

 private:
  bool planar() const { return m_.flight.model == FlightModel::planar; }

  // The 3-D model launches from one point on the Earth along one azimuth, and flies the rotation
  // that a planar flight's rotation_stage corrects for after the fact.
  void rotating_earth_site() const {
    if (!m_.launch_site) {
      const BlockReader flight = root_.block("flight");
      fail_key(flight, "model", flight.member("model")->written + " without a launch_site block",
               "a launch_site block {latitude, longitude, azimuth} beside it: the 3-D model launches from that point "
               "of the Earth");
    }
    const BlockReader site = root_.block("launch_site");
    if (const Checked* stage = site.member("rotation_stage")) {
      fail_semantic(*stage, stage->written + " with flight: rotating_earth",
                    "no rotation_stage: the 3-D model flies the Earth's rotation (rotation_stage places the "
                    "after-the-fact correction of Eq. (25)-(26) of a planar flight)");
    }
    if (!model_bound_broken(m_, "launch_site.latitude", m_.launch_site->latitude_rad).empty()) {
      fail_key(site, "latitude", site.member("latitude")->written + " with flight: rotating_earth",
               model_bound_words(m_, "launch_site.latitude") + ": east and north are undefined at a pole");
    }
    if (m_.launch_site->azimuth_form != AzimuthForm::value) {
      const char* form = m_.launch_site->azimuth_form == AzimuthForm::list ? "a list" : "a range";
      fail_key(site, "azimuth",
               fmt::format("{} of {} azimuths with flight: rotating_earth", form, m_.launch_site->azimuths_rad.size()),
               "one launch azimuth: the 3-D model flies one; sweep it with --vary launch_site.azimuth=FROM:TO:STEP");
    }
  }

  // A tilt window that opens before a timed pitch-over ends the vertical rise, so the pitch-over
  // would never happen (flight/pitch_over.h): say so rather than fly something else. A pitch-over
  // by altitude beside any steering is refused for the same reason. In the 3-D
  // model an attitude stage ends the rise where it starts, likewise; on the first stage it leaves
  // no rise at all, whatever triggers the pitch-over.
  void pitch_over_before_tilt() const {
    const auto& p = m_.launch.pitch_over;
    if (!p) return;
    const BlockReader pitch = root_.block("launch").block("pitch_over");
    if (!m_.stages.empty() && m_.stages.front().attitude) {
      fail_semantic(*root_.block("launch").member("pitch_over"),
                    fmt::format("a pitch-over with an attitude table on {}, the first stage, which steers from "
                                "launch: there is no vertical rise to end",
                                m_.stages.front().id),
                    "launch.pitch_over only where the flight starts with a vertical rise");
    }
    if (!p->time_s) {
      // Issue 23: an altitude reached after a window has opened was silently dropped. Whether the
      // altitude comes first is known only in flight (and moves with every trial of a target), so
      // the combination is refused: the time form, checked below, says the same thing exactly.
      for (const StageSettings& s : m_.stages) {
        if (!s.tilt && !s.attitude) continue;
        fail_semantic(pitch.place_of("altitude"), pitch.path_of("altitude"),
                      fmt::format("{} beside the {} of {} (which ends the vertical rise when it starts steering, "
                                  "and a pitch-over not yet reached then never happens)",
                                  pitch.member("altitude")->written, s.tilt ? "tilt window" : "attitude table", s.id),
                      "a pitch-over by time (launch.pitch_over.time, before every tilt window opens) in a flight "
                      "that steers, or no tilt or attitude beside a pitch-over by altitude: whether an altitude "
                      "comes before a window opens is known only in flight");
      }
      return;
    }
    double stage_start_s = 0.0;
    for (const StageSettings& s : m_.stages) {
      if (s.attitude && stage_start_s < *p->time_s) {
        fail_semantic(pitch.place_of("time"), pitch.path_of("time"),
                      fmt::format("{} (the attitude table of {} steers from {} s from launch, ending the vertical "
                                  "rise first)",
                                  pitch.member("time")->written, s.id, stage_start_s),
                      "a pitch-over time before the first attitude stage starts");
      }
      if (s.tilt && stage_start_s + s.tilt->start_s < *p->time_s) {
        fail_semantic(pitch.place_of("time"), pitch.path_of("time"),
                      fmt::format("{} (the tilt window of {} opens at {} s from launch, ending the vertical rise "
                                  "first)",
                                  pitch.member("time")->written, s.id, stage_start_s + s.tilt->start_s),
                      "a pitch-over time before every tilt window opens");
      }
      stage_start_s += s.duration_s;
    }
  }

  // In the vehicle form, where a burn's thrust is written.
  BlockReader vehicle_stage_reader(std::size_t k) const {
    const BlockSpec& vehicle = *mission_block().field("vehicle")->block;
    return BlockReader(root_.member("vehicle")->member("stages")->items[k], *vehicle.field("stages")->block);
  }

  BlockReader stage_reader(std::size_t i) const {
    return BlockReader(root_.member("stages")->items[i], *mission_block().field("stages")->block);
  }

  void stage(std::size_t i, double stage_start_s) const {
    const StageSettings& s = m_.stages[i];
    const BlockReader r = stage_reader(i);
    require_bounds(r, *mission_block().field("stages")->block, &s);
    const double burnt_kg = s.mass_flow_kg_s * (s.thrust_scale * s.vehicle_thrust_scale) * s.duration_s;  // flown
    if (!(s.initial_mass_kg - burnt_kg > 0.0)) {
      fail_key(r, "mass_flow",
               shown(r, "mass_flow", s.mass_flow_kg_s, Kind::mass_flow) +
                   fmt::format(" (burning {} in {}, from {})", amount(burnt_kg, Kind::mass), amount(s.duration_s, Kind::time),
                               amount(s.initial_mass_kg, Kind::mass)),
               fmt::format("a mass flow below {} (initial_mass / duration), so that mass stays positive through the stage",
                           amount(s.initial_mass_kg / s.duration_s, Kind::mass_flow)));
    }
    if (s.vacuum_thrust_n > 0.0 && !(s.mass_flow_kg_s > 0.0)) {
      // Thrust from no propellant: an infinite exhaust speed, which the rocket equation and the
      // flight would each read their own way.
      fail_key(r, "vacuum_thrust",
               shown(r, "vacuum_thrust", s.vacuum_thrust_n, Kind::force) +
                   fmt::format(" with a mass flow of {}", shown(r, "mass_flow", s.mass_flow_kg_s, Kind::mass_flow)),
               "a burn with a mass flow greater than 0 (thrust comes from propellant), or a coast: vacuum_thrust 0");
    }
    if (i > 0) staging_mass(i, r);
    if (s.tilt) tilt(r.block("tilt"), s, stage_start_s);
    if (s.attitude) attitude(r, s);
  }

  // environment.wind is the 3-D model's (the planar model has no east and north to blow in); its
  // rows are what physics/wind.h interpolates: altitudes strictly increasing, speeds of 0 or
  // more, azimuths within a turn either way (written as they are to be interpolated).
  void wind(const Checked& wind) const {
    if (planar()) {
      fail_semantic(wind, "a wind in the planar model",
                    "no wind, or flight: {model: rotating_earth}: a wind blows in the local east/north frame of the 3-D "
                    "model");
    }
    const Checked& table = *wind.member("table");
    for (std::size_t k = 0; k < table.items.size(); ++k) {
      const Checked& row = table.items[k];
      const Checked& speed = row.items.at(1);
      if (!(speed.number >= 0.0)) {
        fail_semantic(speed.place, row.path, row.written + " (a negative speed)",
                      "a wind speed of 0 m/s or more (the azimuth it blows from gives its direction)");
      }
      const Checked& from = row.items.at(2);
      if (!(std::fabs(from.number) <= 2.0 * M_PI)) {
        fail_semantic(from.place, row.path, row.written + " (an azimuth beyond a full turn)",
                      "an azimuth it blows from between -360 deg and 360 deg");
      }
      if (k == 0) continue;
      const Checked& before = table.items[k - 1];
      if (!(row.items.at(0).number > before.items.at(0).number)) {
        fail_semantic(row.items[0].place, row.path,
                      fmt::format("{} (not above row {}'s {})", row.written, k, before.items[0].written),
                      fmt::format("row altitudes strictly increasing: an altitude above {}", before.items[0].written));
      }
    }
  }

  // Attitude tables steer the 3-D model's body axis, in place of tilt; their nodes' times are
  // the stage's, in order, so that each angle is linear between two of them.
  void attitude(const BlockReader& r, const StageSettings& s) const {
    const Checked& block = *r.member("attitude");
    if (planar()) {
      fail_semantic(block, "an attitude block in the planar model",
                    "tilt (Eq. 18) to steer a planar flight, or flight: {model: rotating_earth} to fly attitude tables");
    }
    if (s.tilt) {
      fail_semantic(block, "an attitude block beside the tilt block of " + s.id,
                    "one of tilt or attitude: each steers the whole stage");
    }
    for (const char* table : {"pitch", "heading"}) {
      if (const Checked* nodes = block.member(table)) node_times(*nodes, s.id);
    }
    if (s.attitude && s.attitude->stretch) {
      for (const char* table : {"pitch", "heading"}) {
        const Checked* nodes = block.member(table);
        if (nodes == nullptr) continue;
        for (const Checked& node : nodes->items) {
          if (node.items.at(0).number > 1.0) {
            fail_semantic(node.items[0].place, node.path, node.written + " (past the stage's end, with stretch: true)",
                          "with stretch: true, a node time as a fraction of " + s.id + "'s duration, from 0 to 1");
          }
        }
      }
    }
  }

  static constexpr double kMinNodeGap_s = 1e-6;

  static void node_times(const Checked& table, const std::string& stage_id) {
    for (std::size_t k = 0; k < table.items.size(); ++k) {
      const Checked& node = table.items[k];
      const double time_s = node.items.at(0).number;
      if (time_s < 0.0) {
        fail_semantic(node.items[0].place, node.path, node.written + " (a time before the stage starts)",
                      "a node time of 0 s or more, counted from the start of " + stage_id);
      }
      if (k == 0) continue;
      const Checked& before = table.items[k - 1];
      if (!(time_s > before.items.at(0).number)) {
        fail_semantic(node.items[0].place, node.path,
                      fmt::format("{} (not after node {}'s {})", node.written, k, before.items[0].written),
                      fmt::format("node times strictly increasing: a time after {}", before.items[0].written));
      }
      // Nodes a sliver apart (1e-14 s) passed and then failed in dopri5, whose step cannot be
      // shorter than 16 eps |t| (integrate/dopri5.h): refused, not merged, as merging would fly
      // another table than the one written. A steering table's nodes are seconds apart; 1 us
      // (and 1e-9 of the time, for a stage of more than 1000 s) is far below any of them and far
      // above the shortest step (3.6e-13 s at 1000 s).
      const double gap_s = time_s - before.items.at(0).number;
      const double min_gap_s = std::max(kMinNodeGap_s, 1e-9 * time_s);
      if (gap_s < min_gap_s) {
        fail_semantic(node.items[0].place, node.path,
                      fmt::format("{} ({:.3g} s after node {}'s {})", node.written, gap_s, k, before.items[0].written),
                      fmt::format("node times at least {:.3g} s apart (1 us, or 1e-9 of the time): one node for one "
                                  "instant",
                                  min_gap_s));
      }
    }
  }

  // A stage of motion begins with at most the mass the one before it ended with: staging drops
  // mass, it never adds any.
  void staging_mass(std::size_t i, const BlockReader& r) const {
    const double growth_kg = staging_mass_growth_kg(m_.stages, i);
    if (growth_kg == 0.0) return;
    const StageSettings& before = m_.stages[i - 1];
    const double end_kg = stage_end_mass_kg(before);
    fail_key(r, "initial_mass",
             shown(r, "initial_mass", m_.stages[i].initial_mass_kg, Kind::mass) +
                 fmt::format(" ({} more than {} ends with)", amount(growth_kg, Kind::mass), before.id),
             fmt::format("an initial mass of at most {}, the mass at the end of {}: mass does not grow at staging",
                         amount(end_kg, Kind::mass), before.id));
  }

  static void tilt(const BlockReader& r, const StageSettings& s, double stage_start_s) {
    const TiltSettings& t = *s.tilt;
    require_positive(r, "duration", t.duration_s, Kind::time);
    if (t.start_s < 0.0) {
      fail_key(r, "start", shown(r, "start", t.start_s, Kind::time),
               "a start of 0 s or more, counted from the start of " + s.id);
    }
    if (stage_start_s == 0.0 && t.start_s == 0.0) {
      // Issue 23: a window open at launch has no vertical rise before it. Eq. (18) then turns the
      // thrust off a velocity that grows from zero (psi is pi/2 only by the launch branch, and in
      // 3-D v_rel's direction at the first instant is rounding), so the integrator's first step
      // picks the trajectory. Both models need the rise the report's missions fly.
      fail_key(r, "start", shown(r, "start", t.start_s, Kind::time) + " (the tilt window opens at launch)",
               "a start after 0 s: the rocket rises vertically until the window opens, which gives the tilt a "
               "velocity to turn (with none, the first integration step would choose the trajectory)");
    }
    const double end_s = t.start_s + t.duration_s;
    if (!tilt_window_fits(t, s.duration_s)) {
      std::string hint;
      const double from_stage_start = t.start_s - stage_start_s;
      if (stage_start_s > 0.0 && from_stage_start >= 0.0 && from_stage_start + t.duration_s <= s.duration_s) {
        hint = fmt::format(" ({} begins {} after launch: start {}?)", s.id, amount(stage_start_s, Kind::time),
                           amount(from_stage_start, Kind::time));
      }
      fail_key(r, "start",
               shown(r, "start", t.start_s, Kind::time) + fmt::format(" (the window ends {} into a stage of {})",
                                                                      amount(end_s, Kind::time),
                                                                      amount(s.duration_s, Kind::time)),
               fmt::format("a window inside its stage, start + duration <= {}; start counts from the start of {}, not "
                           "from launch{}",
                           amount(s.duration_s, Kind::time), s.id, hint));
    }
  }

  // Thrust must exceed weight at lift-off, or the vehicle sits on the pad: sea-level thrust
  // T_vac / x (Eq. 5 at p = p(0)) against M0 K / R^2.
  void lift_off() const {
    const StageSettings& s = m_.stages.front();
    const double weight_n =
        s.initial_mass_kg * m_.environment.gravitational_parameter_m3_s2 / (m_.environment.earth_radius_m * m_.environment.earth_radius_m);
    const double thrust_n = s.vacuum_thrust_n / s.thrust_ratio;
    if (thrust_n > weight_n) return;
    const auto burns = m_.vehicle ? m_.vehicle->motion.front().burns : std::nullopt;
    const BlockReader r = burns ? vehicle_stage_reader(*burns) : stage_reader(0);
    fail_key(r, "vacuum_thrust",
             shown(r, "vacuum_thrust", s.vacuum_thrust_n, Kind::force) +
                 fmt::format(" (a sea-level thrust of {} with thrust_ratio {:.6g})", amount(thrust_n, Kind::force), s.thrust_ratio),
             fmt::format("a sea-level thrust above the lift-off weight {} (initial_mass * gravitational_parameter / "
                         "earth_radius^2)",
                         amount(weight_n, Kind::force)));
  }

  void target(std::size_t j) const {
    const TargetSettings& t = m_.targets[j];
    const BlockReader r(root_.member("targets")->items[j], *mission_block().field("targets")->block);
    // The first stage any varied value affects: where the target's trials start.
    std::size_t varied = t.vary.front().parameter.stage_index;
    for (const TargetVariable& v : t.vary) varied = std::min(varied, v.parameter.stage_index);
    for (const TargetVariable& v : t.vary) {
      if (m_.vehicle && derived_from_vehicle(v.parameter.field)) {
        fail_key(r, "vary", r.member("vary")->written,
                 fmt::format("a value the vehicle form leaves to the mission ({} is derived from the vehicle): a "
                             "stage's duration or tilt",
                             v.path));
      }
    }
    if (t.at_stage_index < varied) {
      fail_key(r, "at", r.member("at")->written,
               fmt::format("a stage at or after {}, the stage targets.{}.vary changes", m_.stages[varied].id, j + 1));
    }
    for (std::size_t i = 0; i < j; ++i) {
      const std::size_t earlier_at = m_.targets[i].at_stage_index;
      if (varied <= earlier_at) {
        fail_key(r, "vary", r.member("vary")->written,
                 fmt::format("a value of a stage after {}, where targets.{} is met: a later target must not change what "
                             "an earlier one converged",
                             m_.stages[earlier_at].id, i + 1));
      }
    }
    if (t.method == TargetMethod::secant && t.vary.front().start == t.second_guess) {
      fail_semantic(r.member("guesses")->items[1], r.member("guesses")->items[1].written + " (the same as the first)",
                    "two different guesses: the secant method needs two points");
    }
    for (std::size_t k = 0; k < t.vary.size(); ++k) {
      require_positive_item(r, "tolerance", k, t.vary[k].tolerance, varied_kind(t.vary[k].parameter.field));
    }
    for (const TargetGoal& g : t.goals) {
      goal_measurable(*r.member(goal_spec(g.kind).key), g.kind, t.at_stage_index, fmt::format("targets.{}", j + 1));
    }
    const Checked* goal_tolerance = r.member("goal_tolerance");
    for (const TargetGoal& g : t.goals) {
      const GoalSpec& spec = goal_spec(g.kind);
      if (goal_tolerance && goal_tolerance->type == Checked::Type::block) {
        const Checked* own = goal_tolerance->member(spec.key);
        if (own && !(g.tolerance > 0.0)) {
          fail_semantic(*own, own->written, std::string(units::info(spec.unit).noun) + " greater than 0");
        }
      } else {
        require_positive(r, "goal_tolerance", g.tolerance, spec.unit);
      }
    }
  }

  // An optimisation's goals, as the objective and in constraints, are measured as a target's are.
  void optimize() const {
    const OptimizeSettings& o = *m_.optimize;
    const BlockReader r = root_.block("optimize");
    if (o.objective.kind == ObjectiveKind::goal) {
      goal_measurable(*r.member(o.objective.maximize ? "maximize" : "minimize"), o.objective.goal,
                      o.objective.at_stage_index, "optimize");
    }
    const Checked* constraints = r.member("constraints");
    for (std::size_t k = 0; k < o.constraints.size(); ++k) {
      const OptimizeConstraint& c = o.constraints[k];
      if (c.form == OptimizeConstraint::Form::limit) continue;
      const Checked& item = constraints->items.at(k);
      goal_measurable(*item.member(goal_spec(c.goal).key), c.goal, c.at_stage_index,
                      fmt::format("optimize.constraints.{}", k + 1));
    }
  }

  // A goal the flight model can measure: the 3-D model's own only there; in the planar model an
  // inertial or orbit goal from the post-hoc injection, whose y1 comes from a stage flown by `at`.
  // `value` is where the goal is written, `where` what measures it ("targets.1").
  void goal_measurable(const Checked& value, GoalKind goal, std::size_t at_stage_index, const std::string& where) const {
    const GoalSpec& spec = goal_spec(goal);
    if (!planar() || spec.scope == GoalScope::both) return;
    const std::string written = value.type == Checked::Type::block ? "a bounded goal" : value.written;
    if (spec.scope == GoalScope::three_d_only) {
      fail_semantic(value, written + " (" + std::string(spec.key) + ", a goal of flight: rotating_earth only)",
                    "a goal of the planar model: " + planar_goal_keys() + "; or flight: {model: rotating_earth}");
    }
    if (!m_.launch_site) {
      fail_semantic(value, written + " (" + std::string(spec.key) + ", measured on the injection) without a launch_site",
                    "a launch_site block, whose after-the-fact injection (Eq. 25-26) gives " + std::string(spec.key) +
                        " in the planar model");
    }
    if (m_.launch_site->rotation_stage_index > at_stage_index) {
      const BlockReader site = root_.block("launch_site");
      fail_key(site, "rotation_stage",
               fmt::format("{} (after {}, where {} measures {})", site.member("rotation_stage")->written,
                           m_.stages[at_stage_index].id, where, spec.key),
               fmt::format("a rotation_stage at or before {}: the injection needs y1 from a stage already flown",
                           m_.stages[at_stage_index].id));
    }
  }

  static std::string planar_goal_keys() {
    std::string out;
    for (const GoalSpec& g : goals()) {
      if (g.scope != GoalScope::three_d_only) out += (out.empty() ? "" : ", ") + std::string(g.key);
    }
    return out;
  }

  // A key holding one value, or a list of one per item: the k-th must be positive.
  static void require_positive_item(const BlockReader& r, std::string_view key, std::size_t k, double value, Kind kind) {
    const Checked* m = r.member(key);
    if (m == nullptr || m->type != Checked::Type::list) return require_positive(r, key, value, kind);
    if (value > 0.0) return;
    fail_semantic(m->items.at(k), m->items.at(k).written, std::string(units::info(kind).noun) + " greater than 0");
  }

  // L0 is a latitude (the table's bound); a launch azimuth is a direction from -360 deg to 360 deg
  // (range_check.h's model_bound_words): each of a list or a range is refused at the azimuth.
  void launch_site() const {
    const BlockReader site = root_.block("launch_site");
    require_bounds(site, *mission_block().field("launch_site")->block, &*m_.launch_site);
    const std::vector<double>& azimuths_rad = m_.launch_site->azimuths_rad;
    for (std::size_t k = 0; k < azimuths_rad.size(); ++k) {
      if (model_bound_broken(m_, "launch_site.azimuth", azimuths_rad[k]).empty()) continue;
      const Checked& azimuth = *site.member("azimuth");
      const bool listed = azimuth.type == Checked::Type::list && k < azimuth.items.size();
      const Checked& where = listed ? azimuth.items[k] : azimuth;
      const std::string found = azimuths_rad.size() == 1 || listed ? where.written : fmt::format("a range reaching {} rad", azimuths_rad[k]);
      fail_semantic(where, found, model_bound_words(m_, "launch_site.azimuth") + ": a direction, |azimuth| <= 360 deg");
    }
  }

  static void expected_value(const BlockReader& r, const ExpectedValue& v, Kind kind) {
    if (v.tolerance) require_positive(r, "tolerance", *v.tolerance, kind);
    if (v.rel_tolerance) require_positive(r, "rel_tolerance", *v.rel_tolerance, Kind::dimensionless);
  }

  static void expected_state(const BlockReader& r, const ExpectedState& state) {
    for (const auto& k : state_keys()) {
      if (const auto& v = state.*k.member) expected_value(r.block(k.key), *v, k.unit);
    }
  }

  void expect() const {
    const BlockReader r = root_.block("expect");
    const ExpectSettings& e = *m_.expect;
    const BlockSpec& target_spec = *mission_block().field("expect")->block->field("targets")->block;
    for (std::size_t i = 0; i < e.targets.size(); ++i) {
      const BlockReader target(r.member("targets")->items[i], target_spec);
      for (std::size_t k = 0; k < e.targets[i].values.size(); ++k) {
        const ExpectedValue& v = e.targets[i].values[k];
        const Kind kind = varied_kind(m_.targets[i].vary[k].parameter.field);
        if (v.tolerance) require_positive_item(target, "tolerance", k, *v.tolerance, kind);
        if (v.rel_tolerance) require_positive(target, "rel_tolerance", *v.rel_tolerance, Kind::dimensionless);
      }
    }
    if (e.injection) {
      const BlockReader injection = r.block("injection");
      for (const auto& k : injection_keys()) {
        if (const auto& v = (*e.injection).*k.member) expected_value(injection.block(k.key), *v, k.unit);
      }
    }
    if (e.final) expected_state(r.block("final"), *e.final);
    const BlockSpec& state_spec = *mission_block().field("expect")->block->field("stages")->block;
    for (std::size_t i = 0; i < e.stages.size(); ++i) {
      expected_state(BlockReader(r.member("stages")->members[i].second, state_spec), e.stages[i].state);
    }
    if (e.capability) expected_value(r.block("capability"), *e.capability, Kind::mass);
  }

  const MissionSettings& m_;
  BlockReader root_;
};

}  // namespace

void check_mission(const MissionSettings& settings, const Checked& mission) { Checker(settings, mission).run(); }

}  // namespace ascent::loader
