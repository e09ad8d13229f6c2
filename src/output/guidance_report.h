// The summary's `guidance` block (contract, "Closed-loop guidance") as JSON and as the text
// report's section.
#pragma once

#include <string>

#include "base/json_writer.h"
#include "solve/summary.h"

namespace ascent {

void write_guidance_json(JsonWriter& out, const GuidanceSummary& g);

// "guidance (upfg from burn2)\n  target ... cutoff ... insertion error ...\n"
std::string guidance_text(const GuidanceSummary& g);

}  // namespace ascent
