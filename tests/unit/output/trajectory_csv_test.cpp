// trajectory.csv formatting. Reference values: the header is the contract's
// (/work/shared/spec/interface.md, "Outputs of solve": "the listed columns first, then any
// extras"); the extras are the loss budget so far and the sensed acceleration. The rows are
// hand-built, with SI inputs chosen exactly representable so that their km conversions have a
// known shortest form.
#include "output/trajectory_csv.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

namespace ascent {
namespace {

TrajectoryRow sample_row() {
  TrajectoryRow row;
  row.stage_index = 1;
  row.state = {120.5, 2181.5, 0.75, 12345.0, 250.0, 110000.25};
  row.alpha_rad = -0.0625;
  row.thrust_n = 2958000.0;
  row.drag_n = 1234.5;
  row.lift_n = -12.25;
  row.mach = 3.5;
  row.dynamic_pressure_pa = 45000.0;
  row.ideal_delta_v_m_s = 2500.0;
  row.gravity_loss_m_s = 250.0;
  row.drag_loss_m_s = 62.5;
  row.steering_loss_m_s = 0.5;
  row.back_pressure_loss_m_s = 5.25;
  row.acceleration_g = 2.75;
  return row;
}

TEST(TrajectoryCsv, HeaderIsTheContractsColumnsThenTheExtras) {
  const std::string_view contract =
      "stage,time_s,speed_km_s,flight_path_angle_rad,altitude_km,range_km,mass_kg,alpha_rad,thrust_n,drag_n,"
      "lift_n,mach,dynamic_pressure_pa";
  EXPECT_EQ(trajectory_csv_header().substr(0, contract.size()), contract);
  EXPECT_EQ(trajectory_csv_header().substr(contract.size()),
            ",ideal_delta_v_km_s,gravity_loss_km_s,drag_loss_km_s,steering_loss_km_s,back_pressure_loss_km_s,"
            "acceleration_g");
}

TEST(TrajectoryCsv, RowHasStageIdAndKilometresAtTheBoundary) {
  EXPECT_EQ(format_trajectory_row(sample_row(), "coast1"),
            "coast1,120.5,2.1815,0.75,12.345,0.25,110000.25,-0.0625,2958000,1234.5,-12.25,3.5,45000,"
            "2.5,0.25,0.0625,0.0005,0.00525,2.75");
}

TEST(TrajectoryCsv, UndefinedValuesAreEmptyFields) {
  TrajectoryRow row = sample_row();
  row.mach = std::nan("");  // rho = 0: no speed of sound
  row.dynamic_pressure_pa = INFINITY;
  EXPECT_EQ(format_trajectory_row(row, "burn1"),
            "burn1,120.5,2.1815,0.75,12.345,0.25,110000.25,-0.0625,2958000,1234.5,-12.25,,,"
            "2.5,0.25,0.0625,0.0005,0.00525,2.75");
}

TEST(TrajectoryCsv, NumbersReadBackToTheSameDouble) {
  TrajectoryRow row = sample_row();
  row.alpha_rad = 0.1 + 0.2;  // needs 17 digits
  row.thrust_n = 1.0 / 3.0;
  const std::string line = format_trajectory_row(row, "burn1");
  EXPECT_NE(line.find(",0.30000000000000004,0.3333333333333333,"), std::string::npos) << line;
}

TEST(TrajectoryCsv, WriterStartsWithTheHeaderAndMapsStageIndexToId) {
  std::ostringstream out;
  TrajectoryCsvWriter writer(out, {"burn1", "coast1"});
  TrajectoryRow first = sample_row();
  first.stage_index = 0;
  writer.write(first);
  writer.write(sample_row());
  std::istringstream lines(out.str());
  std::string header, row1, row2, rest;
  std::getline(lines, header);
  std::getline(lines, row1);
  std::getline(lines, row2);
  EXPECT_EQ(header, trajectory_csv_header());
  EXPECT_EQ(row1.substr(0, 6), "burn1,");
  EXPECT_EQ(row2.substr(0, 7), "coast1,");
  EXPECT_FALSE(std::getline(lines, rest));
  EXPECT_EQ(out.str().back(), '\n');
}

TEST(TrajectoryCsv, EveryRowHasAsManyFieldsAsTheHeader) {
  TrajectoryRow row = sample_row();
  row.mach = std::nan("");
  auto commas = [](std::string_view text) { return std::count(text.begin(), text.end(), ','); };
  EXPECT_EQ(commas(format_trajectory_row(row, "burn1")), commas(trajectory_csv_header()));
}

// A 3-D row: each value exactly representable or a round number of degrees, so that its km and
// degree forms are known (degrees_for_output rounds 28.5 deg's radians back to 28.5).
TrajectoryRow sample_row_3d() {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  TrajectoryRow row = sample_row();
  row.state.latitude_rad = 28.5 * kDeg;
  row.state.longitude_rad = -80.5 * kDeg;
  row.state.heading_rad = 90.0 * kDeg;
  row.state.crossrange_m = -1250.0;
  row.state.inertial_speed_m_s = 2590.5;
  row.state.position_m = {5625000.0, -937500.0, 3000000.0};
  row.state.velocity_m_s = {125.5, 2500.0, -62.5};
  return row;
}

TEST(TrajectoryCsv, ThreeDHeaderAddsItsColumnsAfterThePlanarOnes) {
  const std::string_view planar = trajectory_csv_header();
  const std::string_view three_d = trajectory_csv_header(FlightModel::rotating_earth);
  EXPECT_EQ(three_d.substr(0, planar.size()), planar);
  EXPECT_EQ(three_d.substr(planar.size()),
            ",latitude_deg,longitude_deg,heading_deg,crossrange_km,inertial_speed_km_s,x_eci_km,y_eci_km,z_eci_km,"
            "vx_eci_km_s,vy_eci_km_s,vz_eci_km_s,impact_latitude_deg,impact_longitude_deg,rotation_loss_km_s");
  EXPECT_EQ(trajectory_csv_header(FlightModel::planar), planar);
}

TEST(TrajectoryCsv, ThreeDRowInDegreesAndKilometres) {
  EXPECT_EQ(format_trajectory_row(sample_row_3d(), "burn1", FlightModel::rotating_earth),
            "burn1,120.5,2.1815,0.75,12.345,0.25,110000.25,-0.0625,2958000,1234.5,-12.25,3.5,45000,"
            "2.5,0.25,0.0625,0.0005,0.00525,2.75,"
            "28.5,-80.5,90,-1.25,2.5905,5625,-937.5,3000,0.1255,2.5,-0.0625,,,0");
}

TEST(TrajectoryCsv, PlanarRowIgnoresTheThreeDValues) {
  EXPECT_EQ(format_trajectory_row(sample_row_3d(), "coast1"), format_trajectory_row(sample_row(), "coast1"));
}

TEST(TrajectoryCsv, ThreeDUndefinedHeadingIsAnEmptyField) {
  TrajectoryRow row = sample_row_3d();
  row.state.heading_rad = std::nan("");  // v_rel vertical, on the pad
  const std::string line = format_trajectory_row(row, "burn1", FlightModel::rotating_earth);
  EXPECT_NE(line.find(",28.5,-80.5,,-1.25,"), std::string::npos) << line;
  auto commas = [](std::string_view text) { return std::count(text.begin(), text.end(), ','); };
  EXPECT_EQ(commas(line), commas(trajectory_csv_header(FlightModel::rotating_earth)));
}

TEST(TrajectoryCsv, ThreeDWriterWritesTheThreeDHeaderAndRows) {
  std::ostringstream out;
  TrajectoryCsvWriter writer(out, {"burn1", "coast1"}, FlightModel::rotating_earth);
  writer.write(sample_row_3d());
  EXPECT_EQ(out.str(), std::string(trajectory_csv_header(FlightModel::rotating_earth)) + "\n" +
                           format_trajectory_row(sample_row_3d(), "coast1", FlightModel::rotating_earth) + "\n");
}

TEST(TrajectoryCsv, RowOfAnUnknownStageIsABug) {
  std::ostringstream out;
  TrajectoryCsvWriter writer(out, {"burn1"});
  EXPECT_THROW(writer.write(sample_row()), std::logic_error);  // stage_index 1 of 1
}

}  // namespace
}  // namespace ascent
