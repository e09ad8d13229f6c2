#include "solve/payload_capability.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "analysis/orbit_elements.h"
#include "solve/set_values.h"

namespace ascent {
namespace {

// How a message shows a value of the condition's kind: km or km/s, like the summary.
std::string condition_amount(CapabilityCondition condition, double si) {
  return condition == CapabilityCondition::perigee_altitude ? fmt::format("{:.6g} km", si / 1000.0)
                                                            : fmt::format("{:.6g} km/s", si / 1000.0);
}

class CapabilitySearch {
 public:
  CapabilitySearch(const MissionSettings& mission, const SolveObservers& observers)
      : mission_(mission), settings_(*mission.capability), observers_(observers) {
    mission_.capability.reset();
    inner_.on_trial = observers.on_trial;  // the targeting's own log, trial by trial
  }

  Summary run() {
    Flown lower = fly(settings_.lower_payload_kg);
    if (!lower.trial.reached) {
      // The reason is read before `lower` is moved into failed(): argument order is unspecified.
      std::string reason = fmt::format("the bracket's lower payload {:.6g} kg does not reach the goal: {}",
                                       settings_.lower_payload_kg, lower.trial.reason);
      return failed(std::move(lower), std::move(reason));
    }
    Flown upper = fly(settings_.upper_payload_kg);
    if (upper.trial.reached) {
      std::string reason =
          fmt::format("the bracket's upper payload {:.6g} kg still reaches the goal ({} {} above the "
                      "minimum): the capability lies above the bracket; raise its upper payload",
                      settings_.upper_payload_kg, capability_condition_words(settings_.condition),
                      condition_amount(settings_.condition, *upper.trial.margin));
      return failed(std::move(upper), std::move(reason));
    }
    double reaches = settings_.lower_payload_kg;
    double misses = settings_.upper_payload_kg;
    double margin = *lower.trial.margin;
    while (misses - reaches > settings_.tolerance_kg) {
      const double middle = reaches + (misses - reaches) / 2.0;
      if (middle <= reaches || middle >= misses) break;  // the bracket is as narrow as doubles go
      const Flown flown = fly(middle);
      if (flown.trial.reached) {
        reaches = middle;
        margin = *flown.trial.margin;
      } else {
        misses = middle;
      }
    }
    // The capability payload flown once more, with the caller's observers (trajectory rows).
    Summary summary = solve_mission(at_payload(reaches), observers_);
    summary.capability = CapabilityResult{reaches, misses, margin, std::move(trials_)};
    return summary;
  }

 private:
  struct Flown {
    Summary summary;
    CapabilityTrial trial;
  };

  MissionSettings at_payload(double payload_kg) const { return with_payload(mission_, payload_kg); }

  Flown fly(double payload_kg) {
    const MissionSettings m = at_payload(payload_kg);
    Flown flown{solve_mission(m, inner_), {}};
    CapabilityTrial& t = flown.trial;
    t.payload_kg = payload_kg;
    if (!flown.summary.ok()) {
      t.reason = flown.summary.reason;
    } else {
      const double value = capability_condition_value(settings_.condition, m, flown.summary);
      t.margin = value - settings_.minimum;
      t.reached = *t.margin >= 0.0;
      if (!t.reached) {
        t.reason = fmt::format("{} {}, below the minimum {}", capability_condition_words(settings_.condition),
                               condition_amount(settings_.condition, value),
                               condition_amount(settings_.condition, settings_.minimum));
      }
    }
    trials_.push_back(t);
    if (observers_.on_capability_trial) observers_.on_capability_trial(t);
    return flown;
  }

  // The end of the bracket that broke it, as flown, marked as the capability's failure.
  Summary failed(Flown flown, std::string reason) {
    Summary summary = std::move(flown.summary);
    summary.termination = Termination::capability_not_bracketed;
    summary.reason = std::move(reason);
    summary.capability = CapabilityResult{settings_.lower_payload_kg, settings_.upper_payload_kg,
                                          flown.trial.margin.value_or(std::nan("")), std::move(trials_)};
    return summary;
  }

  MissionSettings mission_;  // without its capability block
  CapabilitySettings settings_;
  SolveObservers observers_;
  SolveObservers inner_;
  std::vector<CapabilityTrial> trials_;
};

}  // namespace

const char* capability_condition_words(CapabilityCondition condition) {
  return condition == CapabilityCondition::perigee_altitude ? "perigee altitude" : "inertial speed";
}

double capability_condition_value(CapabilityCondition condition, const MissionSettings& mission,
                                  const Summary& summary) {
  if (!summary.injections.empty()) {
    const Injection& injection = summary.injections.front();
    return condition == CapabilityCondition::perigee_altitude ? injection.perigee_altitude_m
                                                              : injection.inertial_speed_m_s;
  }
  if (!summary.final) return std::numeric_limits<double>::quiet_NaN();
  const StateRecord& f = *summary.final;
  if (condition == CapabilityCondition::inertial_speed) return f.speed_m_s;
  const double radius_m = mission.environment.earth_radius_m;
  const OrbitElements orbit = orbit_from_state(mission.environment.gravitational_parameter_m3_s2,
                                               radius_m + f.altitude_m, f.speed_m_s, f.flight_path_angle_rad, radius_m);
  return orbit.perigee_radius_m - radius_m;
}

Summary solve_payload_capability(const MissionSettings& mission, const SolveObservers& observers) {
  return CapabilitySearch(mission, observers).run();
}

}  // namespace ascent
