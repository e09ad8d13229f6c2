// Constant and tabulated aerodynamic coefficients (constant_coefficients, table_coefficients).
//
// Where the reference values come from: the contract (/work/shared/spec/interface.md, "More
// models": `{model: constant, drag_coefficient: 0.5, lift_slope: 0}` and a table with columns mach,
// cd0, cdl, lift_slope) and tables written here, whose interpolated values are worked out by hand:
// between Mach 0.8 (cd0 0.30) and 1.2 (cd0 0.50), Mach 1.0 is halfway: 0.40; Mach 0.9 a quarter of
// the way: 0.35. Outside the table the end rows are returned unchanged (clamped).
// Tolerances: one interpolation s = (M - M_i)/(M_{i+1} - M_i) and a multiply-add of O(1) numbers:
// 1e-15 absolute; rows and clamped values come back bit for bit.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "physics/aerodynamics.h"
#include "physics/constant_aerodynamics.h"
#include "physics/table_aerodynamics.h"

namespace {

using ascent::AeroCoefficients;
using ascent::AerodynamicsTableSettings;
using ascent::make_aerodynamics_table;
using ascent::mach_breakpoints;
using ascent::parse_aerodynamics_table;
using ascent::table_coefficients;
using ascent::TableParseError;

TEST(ConstantAerodynamicsTest, CoefficientsAreTheParametersWithNoInducedDrag) {
  const ascent::ConstantAerodynamicsSettings model{0.5, 0.0};
  const AeroCoefficients c = ascent::constant_coefficients(model);
  EXPECT_EQ(c.zero_lift_drag, 0.5);
  EXPECT_EQ(c.induced_drag, 0.0);
  EXPECT_EQ(c.lift_slope_per_rad, 0.0);
  const AeroCoefficients d = ascent::constant_coefficients({0.3, 2.5});
  EXPECT_EQ(d.lift_slope_per_rad, 2.5);
  EXPECT_NO_THROW(ascent::validate(model));
  EXPECT_THROW(ascent::validate(ascent::ConstantAerodynamicsSettings{-0.1, 0.0}), std::invalid_argument);
  EXPECT_THROW(ascent::validate(ascent::ConstantAerodynamicsSettings{0.1, std::nan("")}), std::invalid_argument);
}

const char* kTable =
    "mach,cd0,cdl,lift_slope\n"
    "0.0,0.25,1.5,4.0\n"
    "0.8,0.30,1.6,4.2\n"
    "1.2,0.50,2.0,4.8\n"
    "3.0,0.35,1.0,2.8\n";

TEST(TableAerodynamicsTest, LinearBetweenRows) {
  const AerodynamicsTableSettings t = parse_aerodynamics_table(kTable);
  const AeroCoefficients half = table_coefficients(t, 1.0);
  EXPECT_NEAR(half.zero_lift_drag, 0.40, 1e-15);
  EXPECT_NEAR(half.induced_drag, 1.80, 1e-15);
  EXPECT_NEAR(half.lift_slope_per_rad, 4.50, 1e-15);
  const AeroCoefficients quarter = table_coefficients(t, 0.9);
  EXPECT_NEAR(quarter.zero_lift_drag, 0.35, 1e-15);
  EXPECT_NEAR(quarter.induced_drag, 1.70, 1e-15);
  EXPECT_NEAR(quarter.lift_slope_per_rad, 4.35, 1e-15);
  // Mach 2.1, halfway between 1.2 and 3.0.
  EXPECT_NEAR(table_coefficients(t, 2.1).zero_lift_drag, 0.425, 1e-15);
  EXPECT_NEAR(table_coefficients(t, 2.1).lift_slope_per_rad, 3.8, 1e-15);
}

TEST(TableAerodynamicsTest, RowsExactlyAndClampedOutside) {
  const AerodynamicsTableSettings t = parse_aerodynamics_table(kTable);
  EXPECT_EQ(table_coefficients(t, 0.8).zero_lift_drag, 0.30);
  EXPECT_EQ(table_coefficients(t, 1.2).induced_drag, 2.0);
  EXPECT_EQ(table_coefficients(t, 0.0).lift_slope_per_rad, 4.0);
  for (double m : {3.0, 3.0001, 10.0, 1e6}) {
    const AeroCoefficients c = table_coefficients(t, m);
    EXPECT_EQ(c.zero_lift_drag, 0.35) << m;
    EXPECT_EQ(c.induced_drag, 1.0) << m;
    EXPECT_EQ(c.lift_slope_per_rad, 2.8) << m;
  }
  // Below the first row (only possible for a table starting above Mach 0).
  const AerodynamicsTableSettings high =
      parse_aerodynamics_table("mach,cd0,cdl,lift_slope\n0.5,0.2,0.1,3\n2,0.4,0.3,2\n");
  EXPECT_EQ(table_coefficients(high, 0.0).zero_lift_drag, 0.2);
  EXPECT_EQ(table_coefficients(high, 0.49).lift_slope_per_rad, 3.0);
  EXPECT_TRUE(std::isnan(table_coefficients(t, std::nan("")).zero_lift_drag));
}

TEST(TableAerodynamicsTest, OneRowIsConstantAndBreakpointsAreInteriorRows) {
  const AerodynamicsTableSettings one = parse_aerodynamics_table("mach,cd0,cdl,lift_slope\n1,0.3,0.2,3.5\n");
  EXPECT_EQ(table_coefficients(one, 0.0).zero_lift_drag, 0.3);
  EXPECT_EQ(table_coefficients(one, 7.0).lift_slope_per_rad, 3.5);
  EXPECT_TRUE(mach_breakpoints(one).empty());
  const std::vector<double> b = mach_breakpoints(parse_aerodynamics_table(kTable));
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0], 0.8);
  EXPECT_EQ(b[1], 1.2);
}

TEST(TableAerodynamicsTest, CdlMayBeNegative) {
  // rally6's own C_DL = -0.2818 + 3.2727/M is negative above Mach 11.6: allowed in a table.
  const AerodynamicsTableSettings t =
      parse_aerodynamics_table("mach,cd0,cdl,lift_slope\n10,0.23,0.04,1.4\n20,0.2,-0.12,1.1\n");
  EXPECT_NEAR(table_coefficients(t, 15.0).induced_drag, -0.04, 1e-15);
}

void expect_parse_error(const std::string& csv, int line, const std::string& phrase) {
  try {
    parse_aerodynamics_table(csv);
    ADD_FAILURE() << "no error for:\n" << csv;
  } catch (const TableParseError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.message().find(phrase), std::string::npos) << e.what();
  }
}

TEST(TableAeroParseTest, ErrorsCarryTheLine) {
  const std::string header = "mach,cd0,cdl,lift_slope\n";
  expect_parse_error("", 0, "empty");
  expect_parse_error(header, 0, "at least one row");
  expect_parse_error("mach,cd0,cdl\n", 1, "missing column 'lift_slope'");
  expect_parse_error("mach,cd0,cdl,lift_slope,cl0\n", 1, "unknown column 'cl0'");
  expect_parse_error(header + "0,0.2,0.1,3\n-1,0.2,0.1,3\n", 3, "mach must be >= 0");
  expect_parse_error(header + "-1,0.2,0.1,3\n", 2, "mach must be >= 0");
  expect_parse_error(header + "0,0.2,0.1,3\n0,0.2,0.1,3\n", 3, "increase strictly");
  expect_parse_error(header + "0,-0.2,0.1,3\n", 2, "cd0 must be >= 0");
  expect_parse_error(header + "0,0.2,0.1\n", 2, "expected 4");
  expect_parse_error(header + "0,0.2,0.1,three\n", 2, "'three' in column lift_slope");
}

TEST(TableAeroParseTest, MakeValidatesToo) {
  using Row = ascent::AeroTableRow;
  EXPECT_THROW(make_aerodynamics_table(std::vector<Row>{}), std::invalid_argument);
  EXPECT_THROW(make_aerodynamics_table({Row{1, 0.2, 0, 1}, Row{0.5, 0.2, 0, 1}}), std::invalid_argument);
  EXPECT_THROW(make_aerodynamics_table({Row{0, std::nan(""), 0, 1}}), std::invalid_argument);
}

}  // namespace
