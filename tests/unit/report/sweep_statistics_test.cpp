// `ascent stats` on a sweep's CSV (report/sweep_statistics.h): which rows and columns count, and
// the contract's JSON (interface.md, "Dispersions and Monte Carlo statistics"). The CSV is written
// here in the form sweep/sweep_csv.cpp writes (a failed row's value columns empty, a reason with
// a comma quoted); the expected numbers are worked by hand in the comments, exact (sums of a few
// small decimals, halves and one h = (n − 1)·q within 4 ulps).
#include <gtest/gtest.h>

#include "base/input_error.h"
#include "report/sweep_statistics.h"

namespace ascent::report {
namespace {

const char* const kSweep =
    "case,burn1.duration,status,reason,target1_value,final_altitude_km\n"
    "1,116,ok,,-0.5,89.5\n"
    "2,117,failed,\"ground impact, t = 3 s\",,\n"
    "3,118,ok,,-1.5,\n"
    "4,119,ok,,-1,90.5\n"
    "5,120,failed,\"ground impact, t = 3 s\",,\n"
    "6,121,failed,no convergence,,\n";

TEST(SweepStatistics, OkRowsOnlyAndEmptyFieldsAreNoValues) {
  const SweepStatistics s = sweep_statistics(parse_csv(kSweep, "sweep.csv"), {});
  EXPECT_EQ(s.rows, 6u);
  EXPECT_EQ(s.ok, 3u);
  EXPECT_EQ(s.failed, 3u);
  EXPECT_EQ(s.reasons, (std::map<std::string, std::size_t>{{"ground impact, t = 3 s", 2}, {"no convergence", 1}}));
  // Every numeric column but `case`, in the file's order; status and reason are words.
  ASSERT_EQ(s.columns.size(), 3u);
  EXPECT_EQ(s.columns[0].first, "burn1.duration");
  EXPECT_EQ(s.columns[1].first, "target1_value");
  EXPECT_EQ(s.columns[2].first, "final_altitude_km");
  // burn1.duration over the ok rows 116, 118, 119: mean 117.667, median 118; the failed rows'
  // 117, 120, 121 are left out.
  const SampleStatistics& duration = s.columns[0].second;
  EXPECT_EQ(duration.n, 3u);
  EXPECT_DOUBLE_EQ(*duration.mean, 353.0 / 3.0);
  EXPECT_EQ(*duration.p50, 118.0);
  EXPECT_EQ(*duration.max, 119.0);
  // target1_value −0.5, −1.5, −1: sorted −1.5, −1, −0.5, sd = sqrt((0.25 + 0.25 + 0) / 2) = 0.5.
  const SampleStatistics& target = s.columns[1].second;
  EXPECT_DOUBLE_EQ(*target.sd, 0.5);
  EXPECT_EQ(*target.min, -1.5);
  // p99.865: h = 2·0.99865 = 1.9973, −0.5 − 0.5·(1 − 0.9973) = −0.50135.
  EXPECT_DOUBLE_EQ(*target.p99865, -0.50135);
  // final_altitude_km: case 3's field is empty, so n = 2 of the 3 ok rows.
  const SampleStatistics& altitude = s.columns[2].second;
  EXPECT_EQ(altitude.n, 2u);
  EXPECT_EQ(*altitude.mean, 90.0);
  EXPECT_FALSE(altitude.p99865_at_90);
}

TEST(SweepStatistics, TheContractsJson) {
  const SweepStatistics s = sweep_statistics(parse_csv(kSweep, "sweep.csv"), {"final_altitude_km"});
  // sd of 89.5 and 90.5: sqrt((0.25 + 0.25) / 1) = 0.7071067811865476; p0.135 at h = 0.00135:
  // 89.5 + 0.00135 = 89.50135; p99.865 at h = 0.99865: 90.5 − 0.00135 = 90.49865.
  EXPECT_EQ(statistics_json(s),
            "{\n"
            "  \"rows\": 6,\n"
            "  \"ok\": 3,\n"
            "  \"failed\": 3,\n"
            "  \"reasons\": {\n"
            "    \"ground impact, t = 3 s\": 2,\n"
            "    \"no convergence\": 1\n"
            "  },\n"
            "  \"columns\": {\n"
            "    \"final_altitude_km\": {\n"
            "      \"n\": 2,\n"
            "      \"mean\": 90,\n"
            "      \"sd\": 0.7071067811865476,\n"
            "      \"min\": 89.5,\n"
            "      \"p0.135\": 89.50135,\n"
            "      \"p50\": 90,\n"
            "      \"p99.865\": 90.49865,\n"
            "      \"max\": 90.5,\n"
            "      \"p99.865_at_90\": null\n"
            "    }\n"
            "  }\n"
            "}\n");
}

TEST(SweepStatistics, TheTextTable) {
  const std::string text = statistics_text(sweep_statistics(parse_csv(kSweep, "sweep.csv"), {"target1_value"}));
  EXPECT_EQ(text,
            "rows 6, ok 3, failed 3\n"
            "  2 failed: ground impact, t = 3 s\n"
            "  1 failed: no convergence\n"
            "\n"
            "column         n  mean   sd   min    p0.135  p50   p99.865   max  p99.865_at_90\n"
            "target1_value  3    -1  0.5  -1.5  -1.49865   -1  -0.50135  -0.5              -\n");
}

void expect_refused(const std::vector<std::string>& columns, const std::string& text, int line, const std::string& found) {
  try {
    sweep_statistics(parse_csv(text, "sweep.csv"), columns);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.line(), line) << error.what();
    EXPECT_NE(error.found().find(found), std::string::npos) << error.what();
  }
}

TEST(SweepStatistics, RefusesWhatIsNotASweepColumn) {
  expect_refused({"final_speed_km_s"}, kSweep, 1, "no column 'final_speed_km_s'");
  expect_refused({"reason"}, kSweep, 3, "'ground impact, t = 3 s' in column 'reason'");
  expect_refused({}, "case,value\n1,2\n", 1, "no 'status' column");
  expect_refused({}, "case,status\n1,ok\n2,maybe\n", 3, "status 'maybe'");
}

}  // namespace
}  // namespace ascent::report
