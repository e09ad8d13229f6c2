// Regression against the report's printed results: Appendix D, runs 1-3, as the reference page
// (shared/reference/rally6-appendix-d.md) corrects the scan.
//
// Two sets of unit factors. With the listing's own (2.20462 lb/kg, 4.4482 N/lbf) we fly what the
// DEC-10 flew, so the comparison is tight: every printed state value (4 significant digits) must
// round to what was printed, i.e. agree to half a unit of its last digit (printed_value.h); the
// secant iterates (printed to 8 digits from single precision, ~7 significant, each one the
// quotient of burnout angles integrated over 60 steps) to 5e-5 relative, measured 3e-5 at worst;
// the converged amplitudes to 2e-5, measured 1.7e-5. With exact factors (what the missions use)
// the converged amplitudes move by up to 2e-4, so they are held to the contract's 3e-4 and the
// final states to half a printed unit.
//
// Two readings differ from the reference page, both OCR 5/6 swaps that the secant formula settles:
// run 1's second iterate is printed "-.77358819E-02" but the CNVG step from the printed trials
// gives -7.7374e-3 (4-digit residuals), and we fly -7.73685e-3: the digits are -7.7368819e-3.
// Run 2's second trial residual is printed "-.30635-01" (the page says -0.03053); the printed
// next iterate -7.03695e-3 needs -0.030625, and we fly -0.030629: the reading is -0.03063.
#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "printed_value.h"
#include "report_vehicle.h"
#include "solve/solve_mission.h"

namespace ascent::testing {
namespace {

struct PrintedRow {
  double time_s;
  const char* speed_km_s;
  const char* flight_path_angle_rad;
  const char* altitude_km;
  const char* range_km;  // nullptr where the reference page does not give it
};

struct Flown {
  Summary summary;
  std::vector<TrajectoryRow> rows;
};

Flown fly(const MissionSettings& mission) {
  Flown flown;
  SolveObservers observers;
  observers.on_trajectory = [&](const TrajectoryRow& row) { flown.rows.push_back(row); };
  flown.summary = solve_mission(mission, observers);
  return flown;
}

// The last row at `time_s`: at a stage boundary that is the next stage's start, whose state is
// the same as the previous stage's end.
const TrajectoryRow* row_at(const Flown& flown, double time_s) {
  const TrajectoryRow* found = nullptr;
  for (const TrajectoryRow& row : flown.rows)
    if (row.state.time_s == time_s) found = &row;
  return found;
}

void expect_printed(double got, const char* text, const std::string& what) {
  if (text == nullptr) return;
  const PrintedValue p = printed(text);
  EXPECT_NEAR(got, p.value, p.half_unit) << what << " printed " << text;
}

void expect_rows(const Flown& flown, const std::vector<PrintedRow>& rows) {
  for (const PrintedRow& printed_row : rows) {
    const TrajectoryRow* row = row_at(flown, printed_row.time_s);
    ASSERT_NE(row, nullptr) << "no mesh row at t = " << printed_row.time_s;
    const std::string at = " at t = " + std::to_string(printed_row.time_s);
    expect_printed(row->state.speed_m_s / 1000.0, printed_row.speed_km_s, "speed" + at);
    expect_printed(row->state.flight_path_angle_rad, printed_row.flight_path_angle_rad, "psi" + at);
    expect_printed(row->state.altitude_m / 1000.0, printed_row.altitude_km, "altitude" + at);
    expect_printed(row->state.range_m / 1000.0, printed_row.range_km, "range" + at);
  }
}

void expect_iterates(const TargetResult& target, const std::vector<double>& printed_iterates) {
  // iterations[0], [1] are the two guesses; the secant iterates follow.
  ASSERT_EQ(target.iterations.size(), printed_iterates.size() + 2);
  for (std::size_t i = 0; i < printed_iterates.size(); ++i)
    EXPECT_NEAR(target.iterations[i + 2].values[0], printed_iterates[i], 5e-5 * std::fabs(printed_iterates[i]))
        << "secant iterate " << i + 1;
}

MissionSettings run1(UnitFactors units = kListingUnits) {
  MissionSettings m = report_mission(TiltSettings{-0.001, 10, 25}, std::nullopt, units);
  m.targets = {psi_target(0, StageField::tilt_amplitude, -0.001, -0.005)};
  return m;
}

MissionSettings run2_or_3(double burn1_amplitude, double second_guess, UnitFactors units = kListingUnits) {
  MissionSettings m = report_mission(TiltSettings{burn1_amplitude, 10, 25}, TiltSettings{-0.01, 5, 140}, units);
  m.targets = {psi_target(2, StageField::tilt_amplitude, -0.01, second_guess)};
  return m;
}

TEST(AppendixD, Run1TrialsMatchThePrintedBurnoutStates) {
  const Flown flown = fly(run1());
  const TargetResult& target = flown.summary.targets.at(0);
  // trial -0.001 -> psi 1.261; trial -0.005 -> psi 0.3612 (goal 0, so residual = psi).
  expect_printed(target.iterations.at(0).residuals[0], "1.261", "psi of trial -0.001");
  expect_printed(target.iterations.at(1).residuals[0], "0.3612", "psi of trial -0.005");
}

TEST(AppendixD, Run1SecantIteratesAndConvergedAmplitude) {
  const Flown flown = fly(run1());
  ASSERT_TRUE(flown.summary.ok()) << flown.summary.reason;
  const TargetResult& target = flown.summary.targets.at(0);
  EXPECT_TRUE(target.converged);
  expect_iterates(target, {-6.6051209e-3, -7.7368819e-3, -8.0332990e-3, -8.0669290e-3, -8.0676834e-3});
  EXPECT_NEAR(target.values[0], -8.06768e-3, 2e-5 * 8.06768e-3);
}

TEST(AppendixD, Run1PrintedMeshRowsOfTheConvergedRun) {
  const Flown flown = fly(run1());
  ASSERT_TRUE(flown.summary.ok()) << flown.summary.reason;
  expect_rows(flown, {{3, "0.01349", nullptr, "0.02006", nullptr},
                      {120, "2.181", "0.3280", "42.61", "69.63"},
                      {121, "2.177", "0.3241", "43.31", "71.68"},
                      {130, "2.150", "0.2887", "49.19", "90.11"},
                      {145, "2.394", "0.2322", "57.92", "122.7"},
                      {290, "8.424", nullptr, "89.52", "794.0"}});
  EXPECT_NEAR(flown.summary.final->flight_path_angle_rad, 0.0, 1e-6);
}

TEST(AppendixD, Run2StoredStateTrialsAndConvergedRun) {
  const Flown flown = fly(run2_or_3(-0.006, -0.008));
  ASSERT_TRUE(flown.summary.ok()) << flown.summary.reason;
  const TargetResult& target = flown.summary.targets.at(0);
  expect_printed(target.iterations.at(0).residuals[0], "-0.09422", "psi of trial -0.01");
  expect_printed(target.iterations.at(1).residuals[0], "-0.03063", "psi of trial -0.008");
  expect_iterates(target, {-7.03695245e-3, -7.03464435e-3, -7.03464427e-3});
  EXPECT_NEAR(target.values[0], -7.034643e-3, 2e-5 * 7.034643e-3);
  expect_rows(flown, {{130, "2.033", "0.5209", "64.98", "74.92"},
                      {145, "2.247", "0.4631", "80.12", nullptr},
                      {290, "8.063", nullptr, "155.6", "719.5"}});
}

TEST(AppendixD, Run3ConvergedRun) {
  const Flown flown = fly(run2_or_3(-0.005, -0.013));
  ASSERT_TRUE(flown.summary.ok()) << flown.summary.reason;
  const TargetResult& target = flown.summary.targets.at(0);
  expect_printed(target.iterations.at(0).residuals[0], "0.02714", "psi of trial -0.01");
  expect_printed(target.iterations.at(1).residuals[0], "-0.07398", "psi of trial -0.013");
  expect_iterates(target, {-1.0805297e-2, -1.0807070e-2});
  EXPECT_NEAR(target.values[0], -1.08071e-2, 2e-5 * 1.08071e-2);
  expect_rows(flown, {{130, "1.973", "0.6559", "72.27", "65.55"}, {290, "7.801", nullptr, "188.5", "670.1"}});
}

// With exact unit factors, as every mission in missions/rally6 flies.
TEST(AppendixD, ExactUnitFactorsStayWithinTheContractTolerances) {
  struct Case {
    MissionSettings mission;
    double amplitude;
    const char* speed_km_s;
    const char* altitude_km;
    const char* range_km;
  };
  const Case cases[] = {{run1(kExactUnits), -8.06768e-3, "8.424", "89.52", "794.0"},
                        {run2_or_3(-0.006, -0.008, kExactUnits), -7.034643e-3, "8.063", "155.6", "719.5"},
                        {run2_or_3(-0.005, -0.013, kExactUnits), -1.08071e-2, "7.801", "188.5", "670.1"}};
  for (const Case& c : cases) {
    const Flown flown = fly(c.mission);
    ASSERT_TRUE(flown.summary.ok()) << flown.summary.reason;
    EXPECT_NEAR(flown.summary.targets.at(0).values[0], c.amplitude, 3e-4 * std::fabs(c.amplitude));
    expect_printed(flown.summary.final->speed_m_s / 1000.0, c.speed_km_s, "final speed");
    expect_printed(flown.summary.final->altitude_m / 1000.0, c.altitude_km, "final altitude");
    expect_printed(flown.summary.final->range_m / 1000.0, c.range_km, "final range");
  }
}

}  // namespace
}  // namespace ascent::testing
