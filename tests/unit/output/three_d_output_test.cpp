// The outputs of a 3-D solve (flight: rotating_earth): summary.json's state, stage-end orbit,
// budget and injection keys, injection-table.csv's orientation columns, and the text report's
// burnout and injection tables. Reference: the contract (/work/shared/spec/interface.md, "3-D
// flight over a rotating Earth": the keys of `final`, `stages[].end` and `injection`, and
// `budget.rotation_km_s`). The summaries are built by hand (the 3-D flight is not needed to
// print one), SI values exactly representable or whole degrees so that their km, km/s and
// degree forms are known exactly: every comparison is of text, no tolerance.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "output/injection_output.h"
#include "output/summary_json.h"
#include "output/text_report.h"

namespace ascent {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;  // the loader's factor for deg
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

StateRecord state_3d(double time_s, double heading_rad) {
  StateRecord s{time_s, 2181.5, 0.75, 45250.0, 30500.0, 60000.0};
  s.latitude_rad = 28.5 * kDeg;
  s.longitude_rad = -80.5 * kDeg;
  s.heading_rad = heading_rad;
  s.crossrange_m = -1250.0;
  s.inertial_speed_m_s = 2590.5;
  s.position_m = {5625000.0, -937500.0, 3000000.0};
  s.velocity_m_s = {125.5, 2500.0, -62.5};
  return s;
}

// A circular inclined orbit: a node (raan) but no perigee (argument of perigee, true anomaly null).
Injection flown_orbit() {
  Injection i;
  i.flown = true;
  i.launch_azimuth_rad = 90 * kDeg;
  i.rotation_speed_m_s = kNaN;
  i.inertial_speed_m_s = 7800.5;
  i.inertial_flight_path_angle_rad = 0.0;
  i.inertial_azimuth_rad = 90 * kDeg;
  i.inclination_rad = 28.5 * kDeg;
  i.raan_rad = 120 * kDeg;
  i.orbit = OrbitKind::closed;
  i.semi_major_axis_m = 6750000.0;
  i.eccentricity = 0.0;
  i.perigee_altitude_m = 185200.0;
  i.apogee_altitude_m = 185200.0;
  i.period_s = 5500.5;
  return i;
}

MissionSettings mission_3d() {
  MissionSettings m;
  m.name = "unit-3d";
  m.flight.model = FlightModel::rotating_earth;
  m.stages.resize(2);
  m.stages[0].id = "burn1";
  m.stages[1].id = "coast1";
  LaunchSiteSettings site;
  site.latitude_rad = 28.5 * kDeg;
  site.longitude_rad = -80.5 * kDeg;
  site.azimuths_rad = {90 * kDeg};
  m.launch_site = site;
  return m;
}

Summary summary_3d() {
  Summary s;
  s.mission = "unit-3d";
  s.flight_model = FlightModel::rotating_earth;
  s.stages.push_back({"burn1", state_3d(120.0, 90 * kDeg), std::nullopt});
  Injection eccentric = flown_orbit();
  eccentric.eccentricity = 0.125;
  eccentric.argument_of_perigee_rad = 30 * kDeg;
  eccentric.true_anomaly_rad = 330 * kDeg;
  s.stages.push_back({"coast1", state_3d(130.0, kNaN), flown_orbit()});
  s.stages.front().orbit = eccentric;
  s.final = s.stages.back().end;
  LossBudget budget;
  budget.ideal_delta_v_m_s = 9750.5;
  budget.rotation_m_s = -12.5;
  s.budget = budget;
  s.injections = {flown_orbit()};
  return s;
}

std::string between(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t start = text.find(from);
  EXPECT_NE(start, std::string::npos) << from << " is not in\n" << text;
  if (start == std::string::npos) return {};
  return text.substr(start, text.find(to, start) - start);
}

TEST(ThreeDOutput, FinalHasThePositionOverTheEarthAndNullWhereUndefined) {
  const std::string json = summary_json(summary_3d(), mission_3d());
  EXPECT_EQ(between(json, "  \"final\": {", "  },"),
            "  \"final\": {\n"
            "    \"time_s\": 130,\n"
            "    \"speed_km_s\": 2.1815,\n"
            "    \"flight_path_angle_rad\": 0.75,\n"
            "    \"altitude_km\": 45.25,\n"
            "    \"range_km\": 30.5,\n"
            "    \"mass_kg\": 60000,\n"
            "    \"latitude_deg\": 28.5,\n"
            "    \"longitude_deg\": -80.5,\n"
            "    \"heading_deg\": null,\n"
            "    \"crossrange_km\": -1.25,\n"
            "    \"inertial_speed_km_s\": 2.5905\n");
}

TEST(ThreeDOutput, EachStageEndHasItsOrbit) {
  const std::string json = summary_json(summary_3d(), mission_3d());
  const std::string burn1 = between(json, "\"id\": \"burn1\"", "\"id\": \"coast1\"");
  EXPECT_NE(burn1.find("\"heading_deg\": 90,\n"), std::string::npos) << burn1;
  EXPECT_NE(burn1.find("\"inertial_speed_km_s\": 2.5905,\n        \"orbit\": {\n"
                       "          \"inertial_speed_km_s\": 7.8005,\n"
                       "          \"inertial_flight_path_angle_rad\": 0,\n"
                       "          \"inertial_azimuth_deg\": 90,\n"
                       "          \"inclination_deg\": 28.5,\n"
                       "          \"raan_deg\": 120,\n"
                       "          \"argument_of_perigee_deg\": 30,\n"
                       "          \"true_anomaly_deg\": 330,\n"
                       "          \"semi_major_axis_km\": 6750,\n"
                       "          \"eccentricity\": 0.125,\n"
                       "          \"perigee_altitude_km\": 185.2,\n"
                       "          \"apogee_altitude_km\": 185.2,\n"
                       "          \"period_s\": 5500.5,\n"
                       "          \"orbit\": \"closed\"\n"
                       "        }\n"),
            std::string::npos)
      << burn1;
  const std::string coast1 = between(json, "\"id\": \"coast1\"", "\"final\"");
  EXPECT_NE(coast1.find("\"raan_deg\": 120,\n          \"argument_of_perigee_deg\": null,\n"
                        "          \"true_anomaly_deg\": null,\n"),
            std::string::npos)
      << coast1;
  EXPECT_EQ(coast1.find("\"note\""), std::string::npos);  // the note is the injection's
}

TEST(ThreeDOutput, BudgetHasTheRotationTerm) {
  const std::string json = summary_json(summary_3d(), mission_3d());
  EXPECT_NE(json.find("\"back_pressure_loss_km_s\": 0,\n    \"rotation_km_s\": -0.0125,\n"), std::string::npos)
      << json;
}

TEST(ThreeDOutput, InjectionIsTheFlownStateWithItsOrientation) {
  const std::string json = summary_json(summary_3d(), mission_3d());
  const std::string injection = between(json, "  \"injection\": {", "  },");
  EXPECT_EQ(injection.substr(0, injection.find("\"inertial_speed_km_s\"")),
            "  \"injection\": {\n"
            "    \"launch_azimuth_deg\": 90,\n"
            "    \"latitude_deg\": 28.5,\n"
            "    \"longitude_deg\": -80.5,\n"
            "    ");  // no rotation stage, altitude or speed: the rotation is flown
  EXPECT_NE(injection.find("\"raan_deg\": 120,\n    \"argument_of_perigee_deg\": null,\n    \"true_anomaly_deg\": null,\n"),
            std::string::npos)
      << injection;
  EXPECT_NE(injection.find(std::string("\"note\": \"") + std::string(kFlownInjectionNote) + "\""), std::string::npos)
      << injection;
  EXPECT_EQ(injection.find("ascent rotation-study"), std::string::npos) << injection;
}

// The same records, planar: none of the 3-D keys, and the post-hoc note.
TEST(ThreeDOutput, PlanarSummaryHasNoneOfTheThreeDKeys) {
  Summary s = summary_3d();
  s.flight_model = FlightModel::planar;
  s.budget->rotation_m_s.reset();
  s.injections.front().flown = false;
  s.injections.front().rotation_speed_m_s = 412.5;
  MissionSettings m = mission_3d();
  m.flight.model = FlightModel::planar;
  const std::string json = summary_json(s, m);
  const std::string own = json.substr(0, json.find("\"mission_resolved\""));
  for (const char* key : {"\"latitude_deg\": 28.5,\n    \"rotation_stage\"", "heading_deg", "crossrange_km", "raan_deg",
                          "argument_of_perigee_deg", "true_anomaly_deg", "rotation_km_s", "longitude_deg",
                          "\"orbit\": {"}) {
    if (std::string(key).find('\n') != std::string::npos) {
      EXPECT_NE(own.find(key), std::string::npos) << key << " is not in\n" << own;
    } else {
      EXPECT_EQ(own.find(key), std::string::npos) << key << " is in\n" << own;
    }
  }
  EXPECT_NE(own.find(kInjectionNote), std::string::npos);
}

TEST(ThreeDOutput, InjectionTableAddsTheOrientationColumns) {
  EXPECT_EQ(injection_table_csv(summary_3d()),
            "launch_azimuth_deg,inertial_speed_km_s,inertial_flight_path_angle_rad,inertial_azimuth_deg,inclination_deg,"
            "semi_major_axis_km,eccentricity,perigee_altitude_km,apogee_altitude_km,period_s,orbit,rotation_speed_km_s,"
            "raan_deg,argument_of_perigee_deg,true_anomaly_deg\n"
            "90,7.8005,0,90,28.5,6750,0,185.2,185.2,5500.5,closed,,120,,\n");
}

TEST(ThreeDOutput, TextReportBurnoutTableHasThePositionOverTheEarth) {
  const std::string report = text_report(summary_3d(), mission_3d());
  EXPECT_NE(report.find("burnout, at the end of each stage of motion\n"
                        "stage   time (s)  speed (km/s)  flight-path angle (rad)  altitude (km)  range (km)  mass (kg)"
                        "  latitude (deg)  longitude (deg)  heading (deg)  crossrange (km)  inertial speed (km/s)\n"
                        "burn1    120.000      2.181500              0.750000000        45.2500     30.5000   60000.00"
                        "       28.500000       -80.500000      90.000000          -1.2500               2.590500\n"
                        "coast1   130.000      2.181500              0.750000000        45.2500     30.5000   60000.00"
                        "       28.500000       -80.500000              -          -1.2500               2.590500\n"),
            std::string::npos)
      << report;
}

TEST(ThreeDOutput, TextReportInjectionIsTheFlownState) {
  const std::string report = text_report(summary_3d(), mission_3d());
  EXPECT_NE(report.find(std::string("injection, latitude 28.5 deg, longitude -80.5 deg\n  ") +
                        std::string(kFlownInjectionNote) + ".\n"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("raan (deg)  arg. of perigee (deg)  true anomaly (deg)"), std::string::npos) << report;
  EXPECT_EQ(report.find("rotation speed"), std::string::npos) << report;
}

}  // namespace
}  // namespace ascent
