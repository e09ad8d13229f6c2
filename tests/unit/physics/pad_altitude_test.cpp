// The 3-D pad's altitude is 0, exactly: launch_frame puts the pad at |r0| == R as norm() rounds
// it. R u alone (u the unit vector of the latitude and longitude) left one ulp of R, 9e-13 km, in
// the first trajectory row of a 3-D flight (issue 23, item 11). Reference: the definition
// altitude = |r| - R (eci_planar_view), on a grid of pads every 0.7 deg of latitude and 1.3 deg
// of longitude (steps that hit no special angle), for the report's R, the mean Earth radius and
// the Moon's. The pad may move by nanometres: its latitude stays within 1e-13 rad.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/rotating_earth.h"

namespace ascent {
namespace {

TEST(Regression, PadAltitudeWas9e13Km) {
  for (const double radius_m : {6378145.0, 6371000.0, 1737400.0}) {
    EnvironmentSettings environment;
    environment.earth_radius_m = radius_m;
    int pads = 0;
    for (double latitude_deg = -89.6; latitude_deg < 90.0; latitude_deg += 0.7) {
      for (double longitude_deg = -180.0; longitude_deg < 180.0; longitude_deg += 1.3) {
        const LaunchFrame frame = launch_frame(latitude_deg * M_PI / 180.0, longitude_deg * M_PI / 180.0, 0.5, radius_m);
        const State pad = eci_planar_view(environment, eci_launch_state(environment, frame));
        ASSERT_EQ(pad.altitude_m, 0.0) << latitude_deg << " deg, " << longitude_deg << " deg, R " << radius_m;
        EXPECT_NEAR(std::asin(frame.position_m.z / radius_m), latitude_deg * M_PI / 180.0, 1e-13);
        ++pads;
      }
    }
    EXPECT_GT(pads, 70000);
  }
}

}  // namespace
}  // namespace ascent
