// `ascent export`'s pure parts: the UTC arithmetic of CZML's epoch and intervals
// (report/utc_time.h) and the two documents of a small hand-made ground track
// (report/track_export.h). Reference values: the day counts from Python's datetime
// ((date − 1970-01-01).days, proleptic Gregorian, e.g. 2027-01-01 is day 20819, Unix time
// 1798761600), the leap-year rule (2000 is a leap year, 1900 and 2100 are not), and the
// documents' text as the contract fixes it (interface.md, "Trajectory export"). Exact throughout:
// integers, and numbers printed shortest round-trip.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "report/csv_records.h"
#include "report/ground_track.h"
#include "report/track_export.h"
#include "report/utc_time.h"

namespace ascent::report {
namespace {

TEST(UtcTime, DaysFromTheUnixEpochAsPythonsDatetimeCountsThem) {
  EXPECT_EQ(days_from_civil(1970, 1, 1), 0);
  EXPECT_EQ(days_from_civil(1969, 12, 31), -1);
  EXPECT_EQ(days_from_civil(2000, 2, 29), 11016);
  EXPECT_EQ(days_from_civil(2000, 3, 1), 11017);
  EXPECT_EQ(days_from_civil(1900, 3, 1), -25508);
  EXPECT_EQ(days_from_civil(2100, 3, 1), 47541);
  EXPECT_EQ(days_from_civil(2027, 1, 1), 20819);
  EXPECT_EQ(days_from_civil(1, 1, 1), -719162);
  // civil_from_days is its inverse on every day of four centuries around the epoch.
  for (std::int64_t d = -73000; d <= 73000; ++d) {
    const CivilDate c = civil_from_days(d);
    ASSERT_EQ(days_from_civil(c.year, c.month, c.day), d);
  }
}

TEST(UtcTime, ParsesAndFormatsTheContractsForm) {
  EXPECT_EQ(parse_utc("2027-01-01T00:00:00Z", "--epoch"), 1798761600);
  EXPECT_EQ(parse_utc("2000-02-29T23:59:59Z", "--epoch"), 11016 * 86400 + 86399);
  EXPECT_EQ(format_utc(1798761600 + 290), "2027-01-01T00:04:50Z");
  EXPECT_EQ(format_utc(1798761600 - 60), "2026-12-31T23:59:00Z");
  EXPECT_EQ(format_utc(-1), "1969-12-31T23:59:59Z");
  for (const char* bad : {"2027-01-01", "2027-01-01T00:00:00", "2027-01-01 00:00:00Z", "2027-13-01T00:00:00Z",
                          "2100-02-29T00:00:00Z", "2027-01-01T24:00:00Z", "2027-01-01T00:00:00+01:00"}) {
    EXPECT_THROW(parse_utc(bad, "--epoch"), InputError) << bad;
  }
  EXPECT_EQ(parse_utc("2000-02-29T00:00:00Z", "--epoch") % 86400, 0);  // 2000 is a leap year
}

// Two stages, the boundary row twice (as trajectory.csv writes it), a stage id needing escapes.
const char* const kTrajectory =
    "stage,time_s,altitude_km,latitude_deg,longitude_deg\n"
    "burn1,0,0,28.5,-80.6\n"
    "burn1,10,1.5,28.5,-80.59\n"
    "a&b,10,1.5,28.5,-80.59\n"
    "a&b,20.5,3.25,28.49,-80.5\n";

TEST(TrackExport, GroundTrackGroupsConsecutiveRowsByStage) {
  const std::vector<TrackStage> stages = ground_track(parse_csv(kTrajectory, "trajectory.csv"));
  ASSERT_EQ(stages.size(), 2u);
  EXPECT_EQ(stages[0].id, "burn1");
  ASSERT_EQ(stages[1].points.size(), 2u);
  EXPECT_EQ(stages[1].points[1].time_s, 20.5);
  EXPECT_EQ(stages[1].points[1].longitude_deg, -80.5);
  EXPECT_EQ(stages[1].points[1].latitude_deg, 28.49);
  EXPECT_EQ(stages[1].points[1].height_m, 3250.0);
}

TEST(TrackExport, APlanarTrajectoryHasNoGroundTrack) {
  try {
    ground_track(parse_csv("stage,time_s,altitude_km\nburn1,0,0\n", "trajectory.csv"));
    ADD_FAILURE() << "accepted a planar trajectory";
  } catch (const InputError& error) {
    EXPECT_NE(error.found().find("planar"), std::string::npos) << error.what();
  }
}

TEST(TrackExport, KmlAsTheContractWritesIt) {
  const std::string kml = track_kml(ground_track(parse_csv(kTrajectory, "trajectory.csv")), "my <run>");
  EXPECT_EQ(kml,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n"
            "  <Document>\n"
            "    <name>my &lt;run&gt;</name>\n"
            "    <Style id=\"trajectory\">\n"
            "      <LineStyle><color>ff00c8ff</color><width>2</width></LineStyle>\n"
            "    </Style>\n"
            "    <Placemark>\n"
            "      <name>burn1</name>\n"
            "      <styleUrl>#trajectory</styleUrl>\n"
            "      <LineString>\n"
            "        <altitudeMode>absolute</altitudeMode>\n"
            "        <coordinates>\n"
            "          -80.6,28.5,0\n"
            "          -80.59,28.5,1500\n"
            "        </coordinates>\n"
            "      </LineString>\n"
            "    </Placemark>\n"
            "    <Placemark>\n"
            "      <name>a&amp;b</name>\n"
            "      <styleUrl>#trajectory</styleUrl>\n"
            "      <LineString>\n"
            "        <altitudeMode>absolute</altitudeMode>\n"
            "        <coordinates>\n"
            "          -80.59,28.5,1500\n"
            "          -80.5,28.49,3250\n"
            "        </coordinates>\n"
            "      </LineString>\n"
            "    </Placemark>\n"
            "    <Placemark>\n"
            "      <name>burn1 end, t = 10 s</name>\n"
            "      <Point>\n"
            "        <altitudeMode>absolute</altitudeMode>\n"
            "        <coordinates>-80.59,28.5,1500</coordinates>\n"
            "      </Point>\n"
            "    </Placemark>\n"
            "    <Placemark>\n"
            "      <name>a&amp;b end, t = 20.5 s</name>\n"
            "      <Point>\n"
            "        <altitudeMode>absolute</altitudeMode>\n"
            "        <coordinates>-80.5,28.49,3250</coordinates>\n"
            "      </Point>\n"
            "    </Placemark>\n"
            "  </Document>\n"
            "</kml>\n");
}

TEST(TrackExport, CzmlSamplesEveryRowFromTheEpoch) {
  const std::string czml = track_czml(ground_track(parse_csv(kTrajectory, "trajectory.csv")), "run", 1798761600);
  // The document packet first, its clock over the flight rounded out to whole seconds (20.5 s: 21).
  EXPECT_EQ(czml.find("[\n  {\n    \"id\": \"document\",\n    \"name\": \"run\",\n    \"version\": \"1.0\""), 0u);
  EXPECT_NE(czml.find("\"interval\": \"2027-01-01T00:00:00Z/2027-01-01T00:00:21Z\""), std::string::npos);
  EXPECT_NE(czml.find("\"epoch\": \"2027-01-01T00:00:00Z\",\n      \"referenceFrame\": \"FIXED\""), std::string::npos);
  // [t, lon, lat, h] per row, the boundary row twice.
  std::string samples;
  for (const char* v : {"0", "-80.6", "28.5", "0", "10", "-80.59", "28.5", "1500", "10", "-80.59", "28.5", "1500",
                        "20.5", "-80.5", "28.49", "3250"}) {
    samples += std::string(samples.empty() ? "" : ",\n") + "        " + v;
  }
  EXPECT_NE(czml.find("\"cartographicDegrees\": [\n" + samples + "\n      ]"), std::string::npos) << czml;
  EXPECT_NE(czml.find("\"path\": {"), std::string::npos);
}

}  // namespace
}  // namespace ascent::report
