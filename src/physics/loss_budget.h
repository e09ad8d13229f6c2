// The velocity budget of a flight: where the ideal (rocket-equation) speed goes. Integrated beside
// the state by the same RK4 steps, so it closes to the integration error:
//   dv/dt = T_vac/M - (T_vac - T)/M - T (1 - cos a)/M - D/M - g sin(psi)    (Eq. 16 regrouped)
//   ideal  - back-pressure - steering - drag - gravity = speed gained.
#pragma once

#include "physics/equations_of_motion.h"
#include "physics/forces.h"
#include "physics/rotating_earth.h"
#include "physics/state.h"

namespace ascent {

struct LossIntegrals {
  double ideal_m_s = 0.0;          // integral of T_vac / M: v_e ln(m0/m1) per burn, integrated
  double gravity_m_s = 0.0;        // integral of g sin(psi)
  double drag_m_s = 0.0;           // integral of D / M
  double steering_m_s = 0.0;       // integral of (T/M)(1 - cos alpha)
  double back_pressure_m_s = 0.0;  // integral of (T_vac - T) / M
  double rotation_m_s = 0.0;       // 3-D only: integral of v_rel/|v_rel| . (omega x (omega x r))
  double wind_m_s = 0.0;           // 3-D with a wind: integral of v_rel/|v_rel| . (omega x w + dw/dt)
};

// The flight state with the budget integrals carried along; arithmetic is component-wise, so the
// State part is bit for bit what a flight of the bare State computes.
struct BudgetedState {
  State state;
  LossIntegrals losses;
};

inline LossIntegrals operator+(const LossIntegrals& a, const LossIntegrals& b) {
  return {a.ideal_m_s + b.ideal_m_s,         a.gravity_m_s + b.gravity_m_s,
          a.drag_m_s + b.drag_m_s,           a.steering_m_s + b.steering_m_s,
          a.back_pressure_m_s + b.back_pressure_m_s, a.rotation_m_s + b.rotation_m_s,
          a.wind_m_s + b.wind_m_s};
}
inline LossIntegrals operator*(double k, const LossIntegrals& a) {
  return {k * a.ideal_m_s,   k * a.gravity_m_s,       k * a.drag_m_s,
          k * a.steering_m_s, k * a.back_pressure_m_s, k * a.rotation_m_s,
          k * a.wind_m_s};
}
inline LossIntegrals operator/(const LossIntegrals& a, double k) {
  return {a.ideal_m_s / k,   a.gravity_m_s / k,       a.drag_m_s / k,
          a.steering_m_s / k, a.back_pressure_m_s / k, a.rotation_m_s / k,
          a.wind_m_s / k};
}
inline BudgetedState operator+(const BudgetedState& a, const BudgetedState& b) {
  return {a.state + b.state, a.losses + b.losses};
}
inline BudgetedState operator*(double k, const BudgetedState& a) { return {k * a.state, k * a.losses}; }
inline BudgetedState operator/(const BudgetedState& a, double k) { return {a.state / k, a.losses / k}; }

// The 3-D state with the same integrals, and the rotation term: d|v_rel|/dt = v_rel/|v_rel| . v'
// - v_rel/|v_rel| . (omega x (omega x r)) (the Coriolis force is normal to v_rel), so
//   ideal - back-pressure - steering - drag - gravity - rotation = air-relative speed gained,
// with gravity the integral of -v_rel/|v_rel| . g. With a wind w (v_rel = v - omega x r - w),
// d(omega x r)/dt = omega x v brings omega x w along, and w changes along the flight, so
//   d|v_rel|/dt = v_hat . (g + F/M) - v_hat . (omega x (omega x r)) - v_hat . (omega x w + dw/dt),
// and the last term, integrated, is the budget's `wind` term: 0 without a wind.
struct BudgetedEciState {
  EciState state;
  LossIntegrals losses;
};
inline BudgetedEciState operator+(const BudgetedEciState& a, const BudgetedEciState& b) {
  return {a.state + b.state, a.losses + b.losses};
}
inline BudgetedEciState operator*(double k, const BudgetedEciState& a) { return {k * a.state, k * a.losses}; }
inline BudgetedEciState operator/(const BudgetedEciState& a, double k) { return {a.state / k, a.losses / k}; }

BudgetedEciState eci_budget_derivative(const StageModel& stage, const EnvironmentSettings& environment,
                                       const LaunchFrame& frame, double t, const BudgetedEciState& x);

inline State flight_derivative(const StageModel& stage, const EnvironmentSettings& environment, double t,
                               const State& x) {
  return equations_of_motion(stage, environment, t, x);
}

BudgetedState flight_derivative(const StageModel& stage, const EnvironmentSettings& environment, double t,
                                const BudgetedState& x);

}  // namespace ascent
