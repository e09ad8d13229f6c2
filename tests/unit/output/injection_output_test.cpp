// The injection at the output boundary (output/injection_output.h) and Fig. 3's table
// (output/apogee_table.h). Reference values: hand-built Injection records with exactly
// representable SI values, so their km and km/s have a known shortest form; the contract's keys
// (interface.md, "Launch site, injection and orbit"); degrees rounded to 12 significant digits
// (90 deg in, converted to radians and back, prints 90). The apogee rows: vis-viva as
// tests/unit/analysis/orbit_elements_test.cpp computes it by hand (1062.71 nmi at 8.2458407605
// km/s and 185.2 km), empty below circular (7793.04 m/s) and at escape (sqrt(2) times circular).
#include "output/injection_output.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "output/apogee_table.h"

namespace ascent {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;  // the loader's factor for deg

Injection closed_injection() {
  Injection i;
  i.launch_azimuth_rad = 90 * kDeg;
  i.rotation_speed_m_s = 412.5;
  i.inertial_speed_m_s = 8245.5;
  i.inertial_flight_path_angle_rad = 0.0;
  i.inertial_azimuth_rad = 90 * kDeg;
  i.inclination_rad = 28.5 * kDeg;
  i.orbit = OrbitKind::closed;
  i.semi_major_axis_m = 7454500.0;
  i.eccentricity = 0.125;
  i.perigee_altitude_m = 185200.0;
  i.apogee_altitude_m = 1968500.0;
  i.period_s = 6400.5;
  return i;
}

TEST(InjectionOutput, DegreesComeBackAsWritten) {
  for (double deg : {0.0, 7.5, 28.5, 59.0, 90.0, 187.06, 352.95, 359.99}) {
    EXPECT_EQ(degrees_for_output(deg * kDeg), deg) << deg;
  }
  EXPECT_TRUE(std::isnan(degrees_for_output(std::nan(""))));
}

TEST(InjectionOutput, TableHasOneRowPerAzimuthAndEmptyFieldsWhereUndefined) {
  Summary s;
  s.injections.push_back(closed_injection());
  Injection escape = closed_injection();
  escape.launch_azimuth_rad = 0.0;
  escape.orbit = OrbitKind::escape;
  escape.apogee_altitude_m = std::numeric_limits<double>::quiet_NaN();
  escape.period_s = std::numeric_limits<double>::quiet_NaN();
  s.injections.push_back(escape);
  EXPECT_EQ(injection_table_csv(s),
            "launch_azimuth_deg,inertial_speed_km_s,inertial_flight_path_angle_rad,inertial_azimuth_deg,inclination_deg,"
            "semi_major_axis_km,eccentricity,perigee_altitude_km,apogee_altitude_km,period_s,orbit,rotation_speed_km_s\n"
            "90,8.2455,0,90,28.5,7454.5,0.125,185.2,1968.5,6400.5,closed,0.4125\n"
            "0,8.2455,0,90,28.5,7454.5,0.125,185.2,,,escape,0.4125\n");
}

TEST(InjectionOutput, SummaryObjectHasTheContractsKeysAndTheNote) {
  MissionSettings m;
  m.stages.resize(2);
  m.stages[0].id = "burn1";
  m.stages[1].id = "coast1";
  LaunchSiteSettings site;
  site.latitude_rad = 28.5 * kDeg;
  site.azimuths_rad = {90 * kDeg};
  site.rotation_stage_index = 1;
  Summary s;
  s.stages = {{"burn1", {}}, {"coast1", {}}};
  s.stages[1].end.altitude_m = 64000.0;
  JsonWriter out;
  write_injection_json(out, closed_injection(), site, m, s);
  const std::string json = out.str();
  for (const char* key : {"\"launch_azimuth_deg\": 90", "\"latitude_deg\": 28.5", "\"rotation_stage\": \"coast1\"",
                          "\"rotation_altitude_km\": 64", "\"rotation_speed_km_s\": 0.4125",
                          "\"inertial_speed_km_s\": 8.2455", "\"inertial_flight_path_angle_rad\": 0",
                          "\"inertial_azimuth_deg\": 90", "\"inclination_deg\": 28.5", "\"semi_major_axis_km\": 7454.5",
                          "\"eccentricity\": 0.125", "\"perigee_altitude_km\": 185.2", "\"apogee_altitude_km\": 1968.5",
                          "\"period_s\": 6400.5", "\"orbit\": \"closed\"", "(ascent rotation-study)"}) {
    EXPECT_NE(json.find(key), std::string::npos) << key << " is not in\n" << json;
  }
}

TEST(ApogeeTable, Fig3RowsByVisViva) {
  const std::string csv = apogee_table_csv(3.986012e14, 6378145.0, 185200.0, {7790.0, 8245.8407605, 11100.0});
  const auto first = csv.find('\n'), second = csv.find('\n', first + 1), third = csv.find('\n', second + 1);
  EXPECT_EQ(csv.substr(0, first), "perigee_speed_km_s,apogee_altitude_km,apogee_altitude_nmi");
  EXPECT_EQ(csv.substr(first + 1, second - first - 1), "7.79,,");  // below circular
  const std::string row = csv.substr(second + 1, third - second - 1);
  const double nmi = std::stod(row.substr(row.rfind(',') + 1));
  EXPECT_NEAR(nmi, 1062.71, 0.01);
  EXPECT_EQ(csv.substr(third + 1), "11.1,,\n");  // beyond escape (11.02 km/s at 185.2 km)
}

}  // namespace
}  // namespace ascent
