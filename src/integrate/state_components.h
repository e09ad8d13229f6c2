// The component view of a state type that dopri5's error norm and finiteness check need
// (integrate/dopri5.h). integrate/ sits below the physics and knows no state of its own: each
// state type specialises StateComponents next to its definition (State in physics/state.h,
// BudgetedState in flight/fly_with_events.h); the scalar one is here.
#pragma once

#include <cstddef>

namespace ascent {

// Specialise for a state type: `static constexpr std::size_t size` and
// `static double get(const X&, std::size_t i)` for i < size.
template <class X>
struct StateComponents;

template <>
struct StateComponents<double> {
  static constexpr std::size_t size = 1;
  static double get(double x, std::size_t) { return x; }
};

}  // namespace ascent
