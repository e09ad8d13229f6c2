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

// What every output of the injection says about it: what the rotation study (ascent rotation-study,
// dopri5, README "How far off is Eq. (25)-(26)?") measures the correction to miss.
inline constexpr std::string_view kInjectionNote =
    "Earth rotation added after the flight (Eq. 25-26), as the report does: the flight itself is computed on a "
    "stationary Earth, so this is an approximation; flown over the rotating Earth, the same tilt program gives "
    "Problem 1 an inertial speed 1.5 % lower due east and up to 19 % lower at other azimuths (ascent rotation-study)";

// The 3-D model's (flight: rotating_earth): the rotation is flown, so nothing is approximated after.
inline constexpr std::string_view kFlownInjectionNote =
    "the flown inertial state of the 3-D model over a rotating Earth (flight: rotating_earth), not the post-hoc "
    "Eq. 25-26 approximation";

// The note that goes with `injection`: which of the two it is.
std::string_view injection_note(const Injection& injection);

// The orbit's keys, into an object the caller has opened: the inertial state, the inclination,
// from a flown state raan_deg, argument_of_perigee_deg and true_anomaly_deg (null where
// undefined), then the size and shape and `orbit`. The summary's `injection` and each 3-D
// `stages[].end.orbit` share them.
void write_orbit_keys(JsonWriter& out, const Injection& injection);

// The summary's `injection` object: the first launch azimuth's injection. A flown one has no
// rotation stage, altitude or speed (the rotation is in the flight), and the pad's longitude.
void write_injection_json(JsonWriter& out, const Injection& injection, const LaunchSiteSettings& site,
                          const MissionSettings& mission, const Summary& summary);

// injection-table.csv, header first, one row per launch azimuth.
std::string injection_table_csv(const Summary& summary);

// The text report's section: the note, then a table of every launch azimuth.
std::string injection_text(const Summary& summary, const MissionSettings& mission);

}  // namespace ascent
