// The stdout result of `solve` (default --format text), read like the report: the status, each
// target with its iterates (or the optimisation: its objective, variables and constraints), then a
// burnout table with one row per stage of motion. SI values for the targets and the optimisation's
// variables (units named), km and km/s in the table.
#pragma once

#include <string>

#include "settings/mission_settings.h"
#include "solve/summary.h"

namespace ascent {

std::string text_report(const Summary& summary, const MissionSettings& mission);

}  // namespace ascent
