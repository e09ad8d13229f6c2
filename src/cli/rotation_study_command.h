// `ascent rotation-study [MISSION] [--azimuths SPEC] [--latitude L] [--format csv|markdown]`: the
// planar flight's Eq. (25)-(26) injection against the same tilt programs flown in 3-D over the
// rotating Earth, per launch azimuth (study/rotation_study.h), as CSV (default) or a markdown
// table on stdout. Default MISSION: missions/rally6/problem-1.yaml, found as cli/default_missions.h
// says; default azimuths 0:330:30 (degrees when bare). The latitude is the mission's launch_site's,
// else --latitude (default 28.5 deg, the report's); a mission without a launch_site gets one there
// with the contract's default rotation_stage (the first stage).
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace ascent {

struct RotationStudyOptions {
  std::string mission;                // empty: missions/rally6/problem-1.yaml
  std::string azimuths = "0:330:30";  // a list or a range; bare numbers in degrees
  std::string latitude;               // empty: the mission's launch_site, else 28.5 deg
  std::string format = "csv";
};

CLI::App* add_rotation_study_command(CLI::App& app, RotationStudyOptions& options);

// Exit 0; throws InputError (exit 2) for bad input; 1 when the planar solve fails.
int run_rotation_study_command(const RotationStudyOptions& options);

}  // namespace ascent
