// Where the right-hand side of a flight is not smooth, for the integrators that end their steps
// there (dopri5, rk4 with split_at_events):
//  * known times within a stage of motion: the tilt window's edges (Eq. 18 has a kink at both),
//    a time-triggered pitch-over, and the stage's end (or where its mass runs out);
//  * state events: the atmosphere's layer edges (altitude, physics/atmosphere.h
//    atmosphere_edges_m), the wind table's rows (physics/wind.h) and the aerodynamic branch points (Mach, physics/aerodynamics.h
//    aerodynamic_branch_mach), crossed in either direction; an altitude-triggered pitch-over
//    (rising, stops the integration so the flight loop can set psi); the apex of a vertical
//    flight (speed falling through 0, stops it so the flight loop can turn the velocity,
//    flight/apex.h); ground impact (altitude falling through 0, stops it).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "flight/apex.h"
#include "flight/flight_plan.h"
#include "flight/pitch_over.h"
#include "integrate/event_location.h"
#include "physics/aerodynamics.h"
#include "physics/atmosphere.h"
#include "physics/loss_budget.h"
#include "physics/wind.h"

namespace ascent {

template <class X>
struct FlightEventList {
  static constexpr std::size_t none = static_cast<std::size_t>(-1);
  std::vector<Event<X>> events;
  std::size_t ground_impact = none;  // indices into `events`
  std::size_t pitch_over = none;
  std::size_t apex = none;
};

// The two events that stop any flight, the report's fixed mesh included: the apex and impact.
// The plan must outlive the list (the 3-D model's view reads its environment).
template <class X>
void add_stopping_events(const FlightPlan& plan, FlightEventList<X>& list) {
  const FlightPlan* p = &plan;
  list.apex = list.events.size();
  list.events.push_back({[p](double, const X& x) { return apex_event_value(flight_view(*p, x)); },
                         EventDirection::falling, EventAction::stop, "apex"});
  list.ground_impact = list.events.size();
  list.events.push_back({[p](double, const X& x) { return flight_view(*p, x).altitude_m; }, EventDirection::falling,
                         EventAction::stop, "ground impact"});
}

// The state events of a flight under `plan` (the plan must outlive the list: the Mach events
// read its environment). The pitch-over event is included while `pitch_over_pending`.
template <class X>
FlightEventList<X> flight_events(const FlightPlan& plan, bool pitch_over_pending) {
  FlightEventList<X> list;
  const FlightPlan* p = &plan;
  for (double edge : atmosphere_edges_m(plan.environment))
    list.events.push_back({[p, edge](double, const X& x) { return flight_view(*p, x).altitude_m - edge; },
                           EventDirection::either, EventAction::restart, "atmosphere layer edge"});
  // The wind table's rows (3-D only): the wind, so the aerodynamic force, kinks there and stops
  // above the last row. None without a wind, so such a flight's steps are as before.
  for (double edge : wind_edges_m(plan.environment))
    list.events.push_back({[p, edge](double, const X& x) { return flight_view(*p, x).altitude_m - edge; },
                           EventDirection::either, EventAction::restart, "wind table row"});
  for (double mach : aerodynamic_branch_mach(plan.environment))
    list.events.push_back({[p, mach](double, const X& x) {
                             const State& s = flight_view(*p, x);
                             const AtmosphereSample air = atmosphere(p->environment, s.altitude_m);
                             // No air, no Mach number: NaN is "no side" (never a crossing).
                             if (!(air.density_kg_m3 > 0.0)) return std::numeric_limits<double>::quiet_NaN();
                             return s.speed_m_s / air.speed_of_sound_m_s - mach;
                           },
                           EventDirection::either, EventAction::restart, "aerodynamic branch point"});
  if (pitch_over_pending && plan.pitch_over && plan.pitch_over->altitude_m) {
    const double altitude = *plan.pitch_over->altitude_m;
    list.pitch_over = list.events.size();
    list.events.push_back({[p, altitude](double, const X& x) { return flight_view(*p, x).altitude_m - altitude; },
                           EventDirection::rising, EventAction::stop, "pitch-over altitude"});
  }
  add_stopping_events(plan, list);
  return list;
}

// The known times inside a stage of motion at which its right-hand side has a kink or a jump,
// in stage time, ascending, strictly between 0 and `stop_s`, followed by `stop_s` itself.
inline std::vector<double> stage_breakpoints(const FlightPlan& plan, std::size_t stage_index, double stop_s,
                                             bool pitch_over_pending) {
  const PlannedStage& stage = plan.stages[stage_index];
  std::vector<double> times;
  if (stage.model.has_tilt) {
    times.push_back(stage.model.tilt.start_s);
    times.push_back(stage.model.tilt.start_s + stage.model.tilt.duration_s);
  }
  // An attitude table's nodes (the 3-D model), and where the vertical rise ends.
  if (stage.model.has_attitude) {
    for (const AttitudeNode& node : stage.model.attitude.pitch) times.push_back(node.time_s);
    for (const AttitudeNode& node : stage.model.attitude.heading) times.push_back(node.time_s);
  }
  if (plan.model == FlightModel::rotating_earth) times.push_back(stage.model.vertical_until_s);
  if (pitch_over_pending && plan.pitch_over && plan.pitch_over->time_s)
    times.push_back(*plan.pitch_over->time_s - stage.start_time_s);
  std::vector<double> out;
  std::sort(times.begin(), times.end());
  for (double t : times)
    if (t > 0.0 && t < stop_s && (out.empty() || t > out.back())) out.push_back(t);
  out.push_back(stop_s);
  return out;
}

}  // namespace ascent
