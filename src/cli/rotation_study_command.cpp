#include "cli/rotation_study_command.h"

#include <cmath>
#include <cstdio>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "base/input_error.h"
#include "cli/default_missions.h"
#include "cli/exit_status.h"
#include "cli/quantity_option.h"
#include "loader/load_mission.h"
#include "study/rotation_study.h"
#include "sweep/vary_spec.h"

namespace ascent {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kReportLatitudeDeg = 28.5;

std::vector<double> points(const sweep::VarySpec& parsed) {
  std::vector<double> out;
  for (std::uint64_t i = 0; i < parsed.point_count(); ++i) out.push_back(parsed.point(i));
  return out;
}

// The azimuths in rad: bare numbers are degrees ("0,90,180", "0:330:30"); with units they are
// angles of any unit ("0deg:180deg:45deg", "1.5708rad").
std::vector<double> azimuths_rad(const std::string& spec) {
  sweep::SettingsPath bare;
  bare.text = "--azimuths";
  bare.kind = units::Kind::dimensionless;
  try {
    std::vector<double> deg = points(sweep::parse_list_or_range(bare, spec));
    for (double& a : deg) a *= kPi / 180.0;
    return deg;
  } catch (const InputError&) {
    // Not bare numbers: angles with their units, or an error named as for an angle.
  }
  sweep::SettingsPath angle = bare;
  angle.kind = units::Kind::angle;
  try {
    return points(sweep::parse_list_or_range(angle, spec));
  } catch (const InputError& error) {
    throw InputError(error.kind(), "--azimuths", 0, 0, "", error.found(),
                     "a list a,b,c or a range start:stop:step of azimuths, bare in degrees (0:330:30) or with "
                     "an angle unit (0deg,1.5708rad)");
  }
}

}  // namespace

CLI::App* add_rotation_study_command(CLI::App& app, RotationStudyOptions& options) {
  CLI::App* command = app.add_subcommand(
      "rotation-study",
      "How far off is Eq. (25)-(26)? The mission's converged tilt programs flown planar with the post-hoc rotation "
      "correction and flown in 3-D over the rotating Earth, per launch azimuth, both solved and flown with dopri5 "
      "(CSV, or --format markdown)");
  command->add_option("MISSION", options.mission,
                      "A planar mission (default: missions/rally6/problem-1.yaml, from the working directory or else "
                      "from the installed share/ascent)");
  command->add_option("--azimuths", options.azimuths,
                      "Launch azimuths: a list a,b,c or a range start:stop:step, bare in degrees (default 0:330:30)");
  command->add_option("--latitude", options.latitude,
                      "The launch latitude when the mission has no launch_site (default 28.5 deg, the report's); "
                      "bare in rad");
  command->add_option("--format", options.format, "csv (default) or markdown")
      ->check(CLI::IsMember({"csv", "markdown"}));
  return command;
}

int run_rotation_study_command(const RotationStudyOptions& options) {
  const std::string file =
      options.mission.empty()
          ? find_default_mission("missions/rally6/problem-1.yaml", "rotation-study", std::filesystem::current_path(),
                                 installed_data_folder())
          : options.mission;
  const std::vector<double> azimuths = azimuths_rad(options.azimuths);
  MissionSettings mission = load_mission_file(file);
  if (mission.flight.model != FlightModel::planar) {
    throw InputError(InputError::Kind::semantic, file, 0, 0, "flight.model", "a 3-D mission",
                     "a planar mission (the study flies it planar and in 3-D)");
  }
  if (!mission.launch_site) {
    LaunchSiteSettings site;
    site.latitude_rad = kReportLatitudeDeg * kPi / 180.0;
    mission.launch_site = site;
  }
  if (!options.latitude.empty()) {
    const double latitude = quantity_option(options.latitude, units::Kind::angle, "--latitude");
    if (!(std::abs(latitude) < kPi / 2)) {
      throw InputError(InputError::Kind::semantic, "--latitude", 0, 0, "", options.latitude,
                       "a latitude within (-90 deg, 90 deg)");
    }
    mission.launch_site->latitude_rad = latitude;
  }
  fmt::print(stderr, "rotation study of {}: {} azimuths at latitude {} deg, solved and flown with dopri5 at tolerance {}\n",
             file, azimuths.size(), mission.launch_site->latitude_rad * 180.0 / kPi, kRotationStudyTolerance);
  try {
    const RotationStudy study = run_rotation_study(mission, azimuths);
    const std::string out =
        options.format == "markdown" ? rotation_study_markdown(study.rows) : rotation_study_csv(study.rows);
    std::fwrite(out.data(), 1, out.size(), stdout);
  } catch (const RotationStudyFailed& failed) {
    print_error(failed.what());
    return exit_failed;
  }
  return exit_ok;
}

}  // namespace ascent
