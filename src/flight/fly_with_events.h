// Flying stages of motion with integrators that never step across a discontinuity of the
// right-hand side: dopri5 (adaptive Dormand-Prince 5(4), integrate/dopri5.h) and rk4 with
// split_at_events (the stage's RK4 mesh, steps ended on every discontinuity,
// integrate/rk4_events.h).
//
// Per stage of motion: the known times (flight/discontinuities.h: tilt window edges, a
// time-triggered pitch-over, the stage's end) split it into segments, each integrated from edge
// to edge, so no step straddles them; inside a segment the state events (atmosphere layer edges,
// Mach branch points) end steps exactly on their crossings, an altitude-triggered pitch-over
// stops the integration for the kick, the apex of a vertical flight for the turn of its velocity
// (flight/apex.h), and ground impact stops the flight.
//
// The work of one stage is capped (IntegratorSettings::max_steps_per_stage, plus
// max_steps_per_breakpoint per known time in it): a steering table with a wild angle (a node of
// 1e9 deg) makes dopri5 resolve millions of turns, so without the cap one flight ran for minutes
// and an optimisation for hours (issue 23, item 8). Beyond it the flight fails
// integration_failed with step_cap_reached set. The budget is per stage, not carried over, so a
// flight restarted at a stage takes the same steps as the flight from launch. Interrupts
// (base/interrupt.h) are polled at every stage's start and every 4096 evaluations of the
// right-hand side.
//
// dopri5 starts every stage with Hairer's starting-step estimate and carries the step size
// across the segments and events inside it, but not from one stage to the next: a flight
// re-started from the state stored at a stage's start (the solver's STORE) then integrates that
// stage and every later one exactly as the flight from launch does, bit for bit. The error norm
// (and so every step size) sees only the four components of the State, so a BudgetedState flight
// takes the same steps and gives the same State as a bare one.
//
// Rows the observer sees: each stage's start, then with rk4 every mesh point, every known time
// and every event landed on; with dopri5 every accepted step's end, or, with output_step, the
// points k * output_step from launch inside the stage, from the dense output; then the stage's
// end. A pitch-over is seen twice (before and after the kick) except on an output grid; an apex
// once, turned (flight/apex.h, shown_turned).
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <vector>

#include "base/interrupt.h"
#include "flight/apex.h"
#include "flight/discontinuities.h"
#include "flight/flight_outcome.h"
#include "flight/flight_plan.h"
#include "flight/guided_stage.h"
#include "flight/pitch_over.h"
#include "integrate/dopri5.h"
#include "integrate/rk4_events.h"
#include "physics/loss_budget.h"
#include "physics/state.h"

namespace ascent {

// The error norm and the finiteness check of dopri5 see the flight state only (see above).
template <>
struct StateComponents<BudgetedState> {
  static constexpr std::size_t size = StateComponents<State>::size;
  static double get(const BudgetedState& x, std::size_t i) { return StateComponents<State>::get(x.state, i); }
};

template <>
struct StateComponents<BudgetedEciState> {
  static constexpr std::size_t size = StateComponents<EciState>::size;
  static double get(const BudgetedEciState& x, std::size_t i) { return StateComponents<EciState>::get(x.state, i); }
};

inline Dopri5Settings dopri5_settings(const IntegratorSettings& integrator) {
  Dopri5Settings s;
  s.relative_tolerance = integrator.tolerance;
  s.absolute_tolerance = integrator.tolerance;  // m, m/s, rad alike
  return s;
}

// See fly_stages (flight/fly.h).
template <class X, class Observer>
FlightOutcome fly_with_events(const FlightPlan& plan, std::size_t first, std::size_t last, const X& start,
                              Observer&& observe, X* end) {
  const bool adaptive = plan.integrator.method == IntegratorMethod::dopri5;
  const bool on_grid = adaptive && plan.integrator.output_step_s.has_value();
  Dopri5 dopri5(dopri5_settings(plan.integrator));
  Rk4EventStepper rk4;
  FlightOutcome outcome;
  X x = start;
  std::size_t evaluations = 0;
  const auto count = [&] {
    outcome.counts.rhs_evaluations = evaluations;
    outcome.counts.steps = dopri5.stats().accepted_steps + rk4.stats().accepted_steps;
    outcome.counts.rejected_steps = dopri5.stats().rejected_steps;
    outcome.counts.events = dopri5.stats().events_located + rk4.stats().events_located;
  };
  GuidedStages guided(plan);
  double shift_s = 0.0;   // a guided flight's later stages start where the cutoff left them
  bool cut_off = false;
  // Rows: an observer that takes the stage's model and the time to go (a guided flight's rows,
  // solve/final_flight.cpp) gets them; any other sees (stage, stage time, time, state).
  double last_row_time_s = -1.0;  // the cutoff's row is written once, by the step or by the cutoff
  const auto emit = [&](std::size_t i, double st, double time_s, const X& at, const StageModel& m, double tgo) {
    last_row_time_s = time_s;
    if constexpr (std::is_invocable_v<Observer&, std::size_t, double, double, const X&, const StageModel*, double>) {
      observe(i, st, time_s, at, &m, tgo);
    } else {
      (void)m;
      (void)tgo;
      observe(i, st, time_s, at);
    }
  };
  const auto fail = [&](Termination termination, double time_s, const X& at) {
    count();
    outcome.guidance = guided.outcome();
    outcome.termination = termination;
    outcome.time_s = time_s;
    outcome.state = flight_view(plan, at);
    outcome.eci = eci_or_none(at);
    return outcome;
  };

  for (std::size_t i = first; i <= last; ++i) {
    throw_if_interrupted();
    const PlannedStage& stage = plan.stages[i];
    const bool guides = plan.guidance && plan.guidance->guides(i);
    if (guides && cut_off) continue;  // a guided burn after the cutoff is not flown
    const double t0 = stage.start_time_s + shift_s;
    const double h = stage.duration_s / stage.intervals;
    StageModel guided_model;
    const StageModel* model = &stage.model;
    if (guides) {
      guided_model = stage.model;
      model = &guided_model;
      guided.set_stage_start(i, t0);
      if (guided.active()) guided.steer(i, guided_model);
    }
    const auto time_to_go = [&](double time_s) { return guides ? guided.time_to_go_s(time_s) : std::nan(""); };
    outcome.stage_index = i;
    outcome.time_s = t0;
    emit(i, 0.0, t0, x, *model, time_to_go(t0));
    if (pitch_over_if_due(plan, t0, x)) emit(i, 0.0, t0, x, *model, time_to_go(t0));
    end_vertical_rise_if_due(stage.model, 0.0, x);

    // Mass runs out within the stage: fly to the last mesh point before it, as the RK4 mesh does.
    const double end_mass_kg = stage.model.initial_mass_kg - stage.model.mass_flow_kg_s * stage.duration_s;
    const bool exhausted = !(end_mass_kg > 0.0);
    const double burnout_s = exhausted ? stage.model.initial_mass_kg / stage.model.mass_flow_kg_s : stage.duration_s;
    double stop_s = stage.duration_s;
    if (exhausted) {
      int j = 0;
      while (j + 1 < stage.intervals && (j + 1) * h < burnout_s) ++j;
      stop_s = j * h;
    }

    const bool pending = pitch_over_pending(plan, x);
    const FlightEventList<X> list = flight_events<X>(plan, pending);
    const double rise_cut = stage.model.vertical_until_s;
    const std::vector<double> cuts = stage_breakpoints(plan, i, stop_s, pending);
    const double pitch_cut = pending && plan.pitch_over->time_s ? *plan.pitch_over->time_s - t0 : -1.0;
    auto rhs = [&](double t, const X& s) {
      if ((++evaluations & 4095u) == 0) throw_if_interrupted();
      return flight_derivative(plan, *model, t, s);
    };
    auto report = [&](double t, const X& s) {
      if (t < stage.duration_s) emit(i, t, t0 + t, shown_turned(plan, s), *model, time_to_go(t0 + t));
    };
    auto on_step = [&](const Dopri5Step<X>& s) {
      if (!on_grid) return report(s.t_end, s.x_end);
      const double spacing = *plan.integrator.output_step_s;
      for (double k = std::floor((t0 + s.t_begin) / spacing);; k += 1.0) {
        const double t = k * spacing - t0;
        if (t <= s.t_begin) continue;
        if (t > s.t_end || t >= stage.duration_s) break;
        emit(i, t, k * spacing, shown_turned(plan, t == s.t_end ? s.x_end : s.dense(t)), *model, time_to_go(t0 + t));
      }
    };
    const auto finite = [](const X& s) { return flight_finite(s); };

    double t = 0.0;
    dopri5.settings().initial_step = 0.0;  // a fresh estimate at every stage's start (see above)
    const std::size_t stage_first_trial = dopri5.stats().trials;
    const std::size_t stage_step_budget =
        plan.integrator.max_steps_per_stage + plan.integrator.max_steps_per_breakpoint * cuts.size();
    // Integrates to stage time `cut`, landing on the state events; a failure's outcome, or none.
    const auto advance = [&](double cut) -> std::optional<FlightOutcome> {
      while (t < cut) {
        std::vector<EventHit> hits;
        bool stopped = false;
        if (adaptive) {
          const std::size_t used = dopri5.stats().trials - stage_first_trial;
          dopri5.settings().max_steps = stage_step_budget > used ? stage_step_budget - used : 0;
          const Dopri5Result<X> r = dopri5.integrate(rhs, t, x, cut, on_step, list.events);
          dopri5.settings().initial_step = r.next_step;
          if (r.status == Dopri5Status::non_finite_state) return fail(Termination::non_finite_state, t0 + r.t, r.x);
          if (r.status == Dopri5Status::too_many_steps) {
            outcome.step_cap_reached = stage_step_budget;
            return fail(Termination::integration_failed, t0 + r.t, r.x);
          }
          if (r.status == Dopri5Status::step_size_underflow) return fail(Termination::integration_failed, t0 + r.t, r.x);
          t = r.t;
          x = r.x;
          stopped = r.status == Dopri5Status::stopped_at_event;
          hits = r.events;
        } else {
          // The next point of the stage's mesh j * h after t (one within 1e-9 h of t or of the
          // cut counts as that point: no sliver steps), or the cut.
          double j = std::floor(t / h) + 1.0;
          if (j * h <= t + 1e-9 * h) j += 1.0;
          double target = j < stage.intervals ? j * h : stage.duration_s;
          if (target >= cut - 1e-9 * h) target = cut;
          const Rk4EventResult<X> r = rk4.step(rhs, t, x, target, report, list.events, finite);
          if (r.status == Rk4EventStatus::non_finite_state) return fail(Termination::non_finite_state, t0 + r.t, r.x);
          if (r.status == Rk4EventStatus::too_many_pieces) return fail(Termination::integration_failed, t0 + r.t, r.x);
          t = r.t;
          x = r.x;
          stopped = r.status == Rk4EventStatus::stopped_at_event;
          hits = r.events;
        }
        if (!stopped) continue;
        for (const EventHit& hit : hits)
          if (hit.time == t && hit.index == list.ground_impact) return fail(Termination::ground_impact, t0 + t, x);
        for (const EventHit& hit : hits)
          if (hit.time == t && hit.index == list.apex) turn_at_apex(x);
        for (const EventHit& hit : hits)
          if (hit.time == t && hit.index == list.pitch_over && pitch_over_if_due(plan, t0 + t, x) && !on_grid)
            emit(i, t, t0 + t, x, *model, time_to_go(t0 + t));
      }
      return std::nullopt;
    };
    if (guides) {
      // Cycle by cycle: the steering recomputed at each boundary (and at the stage's start), the
      // cutoff landed exactly where the time to go, linear in time between cycles, reaches 0.
      const PlannedGuidance& g = *plan.guidance;
      double next_cycle = 0.0;
      while (true) {
        if (t >= next_cycle) {
          if (!guided.cycle(i, t, t0 + t, *eci(x), guided_model)) return fail(Termination::guidance_failed, t0 + t, x);
          next_cycle = t + g.cycle_s;
        }
        const double cutoff = guided.cutoff_time_s() - t0;
        double cut = std::min(next_cycle, stop_s);
        const bool cutting = cutoff <= cut;
        if (cutting) cut = std::max(cutoff, t);
        if (auto failed = advance(cut)) return *failed;
        if (cutting) {
          cut_off = true;
          GuidanceOutcome& o = guided.outcome();
          o.cut_off = true;
          o.cutoff_stage = i;
          o.cutoff_time_s = t0 + t;
          o.cutoff_stage_time_s = t;
          if (const EciState* at = eci(x)) o.cutoff_state = *at;
          // The propellant the stage had left to burn: the flown flow over the rest of its time.
          o.propellant_remaining_kg = stage.model.mass_flow_kg_s * ((exhausted ? burnout_s : stage.duration_s) - t);
          if (last_row_time_s != t0 + t) emit(i, t, t0 + t, x, *model, 0.0);
          outcome.time_s = t0 + t;
          shift_s += t - stage.duration_s;
          break;
        }
        if (t >= stop_s) break;
      }
      if (cut_off) continue;
      if (i + 1 == g.end) {
        // The last guided burn ended (its duration, or its propellant) with time still to go.
        guided.cycle(i, t, t0 + t, *eci(x), guided_model, true);
        return fail(Termination::guidance_propellant, t0 + (exhausted ? burnout_s : t), x);
      }
    }
    for (const double cut : guides ? std::vector<double>{} : cuts) {
      if (auto failed = advance(cut)) return *failed;
      // A pitch-over due where the rise would end by the clock is still a pitch-over (the
      // planar model's psi is pi/2 up to that instant): kick first, then end the rise.
      if (cut == pitch_cut && pitch_over_pending(plan, x)) {
        pitch_over(plan, x);
        if (!on_grid) emit(i, t, t0 + t, x, *model, time_to_go(t0 + t));
      }
      if (cut == rise_cut) end_vertical_rise_if_due(stage.model, t, x);
      // Impact the event could not see: an altitude that went below 0 before it ever was above.
      if (flight_view(plan, x).altitude_m < 0.0) return fail(Termination::ground_impact, t0 + t, x);
    }
    if (exhausted) return fail(Termination::mass_exhausted, t0 + burnout_s, x);
    emit(i, stage.duration_s, t0 + stage.duration_s, x, *model, time_to_go(t0 + stage.duration_s));
    outcome.time_s = t0 + stage.duration_s;
  }
  count();
  outcome.guidance = guided.outcome();
  outcome.state = flight_view(plan, x);
  outcome.eci = eci_or_none(x);
  if (end != nullptr) *end = x;
  return outcome;
}

}  // namespace ascent
