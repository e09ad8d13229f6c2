// The checks of a mission's `guidance` block that span several keys (contract, "Closed-loop
// guidance"): 3-D only, not from the first stage, guided burns steered by guidance alone and
// without a coast between them, a target orbit with perigee at least 100 km and not above
// apogee, an inclination the launch latitude allows. Each fails at the value to change.
#pragma once

#include "loader/block_reader.h"
#include "settings/mission_settings.h"

namespace ascent::loader {

void check_guidance(const MissionSettings& mission, const BlockReader& root);

// The stages of motion a mission's guidance steers: from its `from` to the last burn (index
// one past it), or an empty range without guidance.
struct GuidedRange {
  std::size_t first = 0, end = 0;
};
GuidedRange guided_stages(const MissionSettings& mission);

}  // namespace ascent::loader
