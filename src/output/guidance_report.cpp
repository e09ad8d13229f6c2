#include "output/guidance_report.h"

#include <cmath>
#include <cstdint>

#include <fmt/format.h>

#include "output/degrees_output.h"

namespace ascent {

void write_guidance_json(JsonWriter& out, const GuidanceSummary& g) {
  out.begin_object();
  out.key("law").value(g.law);
  out.key("from").value(g.from);
  out.key("target").begin_object();
  out.key("perigee_altitude_km").value(g.target_perigee_altitude_m / 1000.0);
  out.key("apogee_altitude_km").value(g.target_apogee_altitude_m / 1000.0);
  out.key("inclination_deg").value(degrees_for_output(g.target_inclination_rad));
  out.end_object();
  out.key("cutoff_stage").value(g.cutoff_stage);
  out.key("cutoff_time_s").value(g.cutoff_time_s);
  out.key("cycles").value(static_cast<std::int64_t>(g.cycles));
  out.key("propellant_remaining_kg").value(g.propellant_remaining_kg);
  out.key("insertion_error").begin_object();
  out.key("perigee_altitude_km").value(g.perigee_error_m / 1000.0);
  out.key("apogee_altitude_km").value(g.apogee_error_m / 1000.0);
  out.key("inclination_deg").value(g.inclination_error_rad * 180.0 / M_PI);
  out.end_object();
  out.end_object();
}

std::string guidance_text(const GuidanceSummary& g) {
  return fmt::format(
      "guidance ({} from {})\n"
      "  target: perigee {:.3f} km, apogee {:.3f} km, inclination {:.4f} deg\n"
      "  cutoff: {} at {:.3f} s after {} cycles, {:.2f} kg of propellant left\n"
      "  insertion error (flown - target): perigee {:+.4f} km, apogee {:+.4f} km, inclination {:+.6f} deg\n",
      g.law, g.from, g.target_perigee_altitude_m / 1000.0, g.target_apogee_altitude_m / 1000.0,
      g.target_inclination_rad * 180.0 / M_PI, g.cutoff_stage, g.cutoff_time_s, g.cycles, g.propellant_remaining_kg,
      g.perigee_error_m / 1000.0, g.apogee_error_m / 1000.0, g.inclination_error_rad * 180.0 / M_PI);
}

}  // namespace ascent
