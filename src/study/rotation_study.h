// How far off is Eq. (25)-(26)? The planar flight corrected for the Earth's rotation after the
// fact (analysis/injection.h) against the same tilt programs flown in 3-D over the rotating Earth
// (physics/rotating_earth.h), one launch azimuth at a time. `ascent rotation-study` prints it
// (cli/rotation_study_command.cpp); tests/regression/test_rotation_study.cpp asserts on it.
//
// The tilt programs are the mission's converged ones: the planar mission is solved once (its
// targets converge the tilt), the converged values are written into its stages and the targets
// dropped (solve/resolved_settings.h). Then, per azimuth a, with the launch site's latitude:
//  (a) planar: that fixed mission flown with launch_site azimuth a, its Eq. (25)-(26) injection;
//  (b) 3-D: the same fixed mission flown with flight.model = rotating_earth and azimuth a, the
//      orbit of its flown inertial state (the launch site's rotation_stage has no meaning there).
// Both are flown exactly, whatever the mission's integrator: the tilt is solved, and both flights
// flown, with dopri5 at kRotationStudyTolerance (on Problem 1's RK4 mesh the 3-D flight's own
// mesh error was larger than the difference measured: issue 23).
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/injection_record.h"
#include "settings/mission_settings.h"
#include "solve/summary.h"

namespace ascent {

// dopri5's tolerance for the study's flights: at 1e-10 and 1e-12 the table's rounded cells agree.
inline constexpr double kRotationStudyTolerance = 1e-10;

struct RotationStudyRow {
  double azimuth_rad = 0.0;
  Injection planar;               // Eq. (25)-(26) after the planar flight
  std::optional<Injection> flown; // the 3-D flight's orbit; absent when that flight failed
  std::string flown_status;       // "ok", or the failed 3-D flight's reason
};

struct RotationStudy {
  MissionSettings fixed;  // the planar mission with its converged values and no targets
  Summary planar;         // the planar flight of `fixed` (every azimuth's injection)
  std::vector<RotationStudyRow> rows;
};

// Thrown when the planar mission cannot be solved or flown: there is no tilt program to compare.
class RotationStudyFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `mission` must be planar and have a launch_site (its latitude is the study's; its azimuths are
// replaced by `azimuths_rad`); std::invalid_argument otherwise. RotationStudyFailed when the
// planar solve does not end ok. `tolerance` is dopri5's (the tests compare two).
RotationStudy run_rotation_study(const MissionSettings& mission, const std::vector<double>& azimuths_rad,
                                 double tolerance = kRotationStudyTolerance);

// The same fixed mission flown in 3-D at one azimuth (exposed for the tests).
MissionSettings rotating_earth_mission(const MissionSettings& fixed, double azimuth_rad);

// The study as CSV (header line and one line per row, C locale, shortest round-trip numbers,
// output/csv_number.h) and as a markdown table (the same columns, rounded for reading).
std::string rotation_study_csv(const std::vector<RotationStudyRow>& rows);
std::string rotation_study_markdown(const std::vector<RotationStudyRow>& rows);

// The CSV's header, without the line end.
const std::string& rotation_study_header();

}  // namespace ascent
