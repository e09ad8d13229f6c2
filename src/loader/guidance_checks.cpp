#include "loader/guidance_checks.h"

#include <cmath>

#include <fmt/format.h>

#include "loader/field_table.h"
#include "loader/value_checks.h"

namespace ascent::loader {

namespace {

bool burns(const StageSettings& s) { return s.vacuum_thrust_n > 0.0 && s.mass_flow_kg_s > 0.0; }

constexpr double kLowestPerigee_m = 100e3;

}  // namespace

GuidedRange guided_stages(const MissionSettings& m) {
  if (!m.guidance) return {};
  GuidedRange r{m.guidance->from_index, m.guidance->from_index};
  for (std::size_t i = r.first; i < m.stages.size(); ++i)
    if (burns(m.stages[i])) r.end = i + 1;
  return r;
}

void check_guidance(const MissionSettings& m, const BlockReader& root) {
  if (!m.guidance) return;
  const GuidanceSettings& g = *m.guidance;
  const BlockReader block = root.block("guidance");
  if (m.flight.model == FlightModel::planar) {
    fail_key(root, "guidance", "a guidance block in the planar model",
             "flight: {model: rotating_earth}: guidance steers the 3-D flight (or no guidance block)");
  }
  if (g.from_index == 0) {
    fail_key(block, "from", g.from + " (the first stage of motion)",
             "a later burn: the atmospheric phase is flown open-loop (vertical rise, pitch-over, tilt or attitude)");
  }
  const StageSettings& first = m.stages[g.from_index];
  if (!burns(first)) fail_key(block, "from", g.from + " (a coast)", "a burn: guidance steers thrust");

  const Checked& stage_list = *root.member("stages");
  const BlockSpec& stage_spec = *mission_block().field("stages")->block;
  const GuidedRange range = guided_stages(m);
  for (std::size_t i = range.first; i < range.end; ++i) {
    const StageSettings& s = m.stages[i];
    const BlockReader r(stage_list.items.at(i), stage_spec);
    if (!burns(s)) {
      fail_key(r, "id", s.id + " (a coast between guided burns)",
               "guided burns one after the other, without a coast between them (for now)");
    }
    for (const char* key : {"tilt", "attitude"}) {
      if (r.member(key)) {
        fail_key(r, key, fmt::format("{} on {}, a burn guidance steers", key, s.id),
                 fmt::format("no {}: guidance steers every burn from {} on", key, g.from));
      }
    }
  }

  const BlockReader target = block.block("target");
  const double hp = g.target.perigee_altitude_m, ha = g.target.apogee_altitude_m;
  if (hp < kLowestPerigee_m) {
    fail_key(target, "perigee_altitude", shown(target, "perigee_altitude", hp, units::Kind::length),
             "a perigee altitude of at least 100 km");
  }
  if (hp > ha) {
    fail_key(target, "perigee_altitude",
             fmt::format("{} above the apogee altitude {}", shown(target, "perigee_altitude", hp, units::Kind::length),
                         shown(target, "apogee_altitude", ha, units::Kind::length)),
             "a perigee altitude at most the apogee altitude");
  }
  if (g.target.inclination_rad && m.launch_site) {
    const double lat = std::fabs(m.launch_site->latitude_rad), i = *g.target.inclination_rad;
    // 1e-12 forgives the rounding of degrees to radians (an inclination equal to the latitude).
    if (i < lat - 1e-12 || i > M_PI - lat + 1e-12) {
      fail_key(target, "inclination",
               fmt::format("{} from launch latitude {:.6g} deg", shown(target, "inclination", i, units::Kind::angle),
                           m.launch_site->latitude_rad * 180.0 / M_PI),
               fmt::format("an inclination from {:.6g} deg to {:.6g} deg (|latitude| to 180 deg - |latitude|): no "
                           "orbit from this pad has another",
                           lat * 180.0 / M_PI, 180.0 - lat * 180.0 / M_PI));
    }
  }
}

}  // namespace ascent::loader
