// The right-hand side a flight loop calls, chosen once per flight instead of at every call.
//  * PlanDerivative: flight_derivative (flight/flight_model.h), any model, any state: the
//    environment's atmosphere and aerodynamics dispatched per call (physics/forces.cpp).
//  * Rally6PlanarDerivative: the planar State in the report's models (rally6 atmosphere and
//    aerodynamics), with the models named at compile time, so the whole right-hand side inlines
//    into the RK4 stages: Run 1's trials evaluate it 280 times a flight. The arithmetic is the
//    same function's (physics/forces.h, forces_with_models), so the flight is the same bit for bit
//    (the density scaled as physics/atmosphere.h's atmosphere() scales it).
#pragma once

#include "flight/flight_model.h"
#include "flight/flight_plan.h"
#include "physics/aerodynamics.h"
#include "physics/atmosphere.h"
#include "physics/equations_of_motion.h"
#include "physics/forces.h"
#include "physics/rally6_atmosphere.h"
#include "physics/state.h"
#include "settings/mission_settings.h"

namespace ascent {

struct PlanDerivative {
  template <class X>
  X operator()(const FlightPlan& plan, const StageModel& stage, double t, const X& x) const {
    return flight_derivative(plan, stage, t, x);
  }
};

struct Rally6PlanarDerivative {
  State operator()(const FlightPlan& plan, const StageModel& stage, double t, const State& x) const {
    const ForceSample f = forces_with_models(
        stage, plan.environment, t, x,
        [&plan](double altitude_m) { return scaled_density(rally6_atmosphere(altitude_m), plan.environment.density_scale); },
        [](double mach) { return rally6_coefficients(mach); });
    return state_derivative(plan.environment, x, f);
  }
};

// Whether Rally6PlanarDerivative is the plan's right-hand side for the planar State.
inline bool flies_report_models(const FlightPlan& plan) {
  return plan.model == FlightModel::planar && plan.environment.atmosphere == AtmosphereModel::rally6 &&
         plan.environment.aerodynamics == AerodynamicsModel::rally6;
}

}  // namespace ascent
