// The vehicle form and the payload capability in the outputs: the stages of motion derived from
// the vehicle (summary.json's `vehicle`, a table in the text report) and the capability found
// (`capability`, a line and a table of the payloads tried). A capability's derived stages are
// those of the capability payload, the flight the rest of the summary describes.
#pragma once

#include <string>

#include "base/json_writer.h"
#include "settings/mission_settings.h"
#include "solve/summary.h"

namespace ascent {

// The keys `vehicle` and `capability` of summary.json, each only when the mission has the block.
void write_vehicle_json(JsonWriter& out, const Summary& summary, const MissionSettings& mission);

// The text report's paragraphs for them (empty without either block), each ending in a blank line.
std::string vehicle_text(const Summary& summary, const MissionSettings& mission);

// The live log's line for one payload the capability search flew (stderr), e.g.
//   capability trial 3: payload 5443.1 kg reaches (perigee altitude margin 1.2 km)
std::string capability_trial_line(std::size_t index, const CapabilityTrial& trial, const CapabilitySettings& settings);

}  // namespace ascent
