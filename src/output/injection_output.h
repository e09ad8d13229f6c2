// The injection (analysis/injection.h) at the output boundary: km, km/s and degrees, in the
// summary's `injection`, in injection-table.csv (one row per launch azimuth) and in the text
// report, degrees as output/degrees_output.h rounds them.
#pragma once

#include <string>
#include <string_view>

#include "base/json_writer.h"
#include "output/degrees_output.h"
#include "settings/mission_settings.h"
#include "solve/summary.h"

namespace ascent {

// What every output of the injection says about it.
inline constexpr std::string_view kInjectionNote =
    "Earth rotation added after the flight (Eq. 25-26), as the report does: the flight itself is computed on a "
    "stationary Earth, so this is an approximation of about 1e-3 on speed";

// The summary's `injection` object: the first launch azimuth's injection.
void write_injection_json(JsonWriter& out, const Injection& injection, const LaunchSiteSettings& site,
                          const MissionSettings& mission, const Summary& summary);

// injection-table.csv, header first, one row per launch azimuth.
std::string injection_table_csv(const Summary& summary);

// The text report's section: the note, then a table of every launch azimuth.
std::string injection_text(const Summary& summary, const MissionSettings& mission);

}  // namespace ascent
