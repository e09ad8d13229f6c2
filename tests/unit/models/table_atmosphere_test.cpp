// Tabulated atmosphere (parse_atmosphere_table, make_atmosphere_table, table_atmosphere_profile).
//
// Where the reference values come from: tables written here by hand. The interpolation rule is
// the documented one (log p and log rho linear in altitude), so:
//  * a table sampled from an exponential atmosphere (rho0 = 1.225, p0 = 101325, H = 7 km, rows
//    every 10 km) must give back that exponential everywhere between its rows: exact up to
//    rounding, 1e-13 relative (a log, an exp and a product);
//  * between two rows (0 km: 1000 Pa, 1 kg/m^3; 2 km: 250 Pa, 0.5 kg/m^3) at 1 km the value is the
//    geometric mean: p = 500 Pa, rho = sqrt(0.5) = 0.70710678118654752 kg/m^3, 1e-15 relative;
//  * at a row the row itself comes back bit for bit (s = 0);
//  * out of range: the first row below the table, vacuum (p = rho = 0, c = T = NaN) above.
// Parser errors are asserted by line number and a phrase of the message.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "physics/atmosphere.h"
#include "physics/table_atmosphere.h"

namespace {

using ascent::AtmosphereTableSettings;
using ascent::make_atmosphere_table;
using ascent::parse_atmosphere_table;
using ascent::table_atmosphere_profile;
using ascent::TableParseError;

std::string exponential_csv() {
  std::string csv = "altitude_km,pressure_pa,density_kg_m3\n";
  char line[128];
  for (int km = 0; km <= 100; km += 10) {
    std::snprintf(line, sizeof line, "%d,%.17g,%.17g\n", km, 101325.0 * std::exp(-km / 7.0), 1.225 * std::exp(-km / 7.0));
    csv += line;
  }
  return csv;
}

TEST(TableAtmosphereTest, ExactForAnExponentialLayer) {
  const AtmosphereTableSettings table = parse_atmosphere_table(exponential_csv());
  EXPECT_EQ(table.rows.size(), 11u);
  EXPECT_EQ(table.rows.front().altitude_m, 0.0);
  EXPECT_EQ(table.rows.back().altitude_m, 100000.0);
  for (double h : {0.0, 1.0, 3333.3, 9999.0, 10000.0, 15000.0, 47123.0, 99999.0, 100000.0}) {
    const auto p = table_atmosphere_profile(table, h);
    SCOPED_TRACE(h);
    EXPECT_NEAR(p.pressure_pa / (101325.0 * std::exp(-h / 7000.0)), 1.0, 1e-13);
    EXPECT_NEAR(p.density_kg_m3 / (1.225 * std::exp(-h / 7000.0)), 1.0, 1e-13);
    EXPECT_NEAR(p.speed_of_sound_m_s, std::sqrt(1.4 * 101325.0 / 1.225), 1e-10);
  }
}

TEST(TableAtmosphereTest, GeometricMeanHalfwayAndRowsExactly) {
  const AtmosphereTableSettings table = parse_atmosphere_table(
      "altitude_km,pressure_pa,density_kg_m3\n"
      "0,1000,1\n"
      "2,250,0.5\n"
      "3,100,0.2\n");
  const auto mid = table_atmosphere_profile(table, 1000.0);
  EXPECT_NEAR(mid.pressure_pa, 500.0, 1e-15 * 500.0);
  EXPECT_NEAR(mid.density_kg_m3, 0.70710678118654752, 1e-15);
  EXPECT_NEAR(mid.speed_of_sound_m_s, std::sqrt(1.4 * 500.0 / 0.70710678118654752), 1e-12);
  EXPECT_NEAR(mid.temperature_k, 500.0 / (0.70710678118654752 * ascent::kAirGasConstant), 1e-12);
  // Rows come back bit for bit, including the last one.
  EXPECT_EQ(table_atmosphere_profile(table, 2000.0).pressure_pa, 250.0);
  EXPECT_EQ(table_atmosphere_profile(table, 2000.0).density_kg_m3, 0.5);
  EXPECT_EQ(table_atmosphere_profile(table, 3000.0).pressure_pa, 100.0);
  EXPECT_EQ(table_atmosphere_profile(table, 3000.0).density_kg_m3, 0.2);
  // A quarter of the way: p = 1000 * 0.25^0.25.
  EXPECT_NEAR(table_atmosphere_profile(table, 500.0).pressure_pa, 1000.0 * std::pow(0.25, 0.25), 1e-12);
}

TEST(TableAtmosphereTest, ClampedBelowVacuumAbove) {
  const AtmosphereTableSettings table = parse_atmosphere_table(
      "altitude_km,pressure_pa,density_kg_m3\n"
      "1,900,1.1\n"
      "5,500,0.7\n");
  for (double h : {-5000.0, 0.0, 999.999}) {
    const auto p = table_atmosphere_profile(table, h);
    EXPECT_EQ(p.pressure_pa, 900.0) << h;
    EXPECT_EQ(p.density_kg_m3, 1.1) << h;
    EXPECT_NEAR(p.speed_of_sound_m_s, std::sqrt(1.4 * 900.0 / 1.1), 1e-12) << h;
  }
  const auto top = table_atmosphere_profile(table, 5000.0);
  EXPECT_EQ(top.pressure_pa, 500.0);
  const auto above = table_atmosphere_profile(table, std::nextafter(5000.0, 1e9));
  EXPECT_EQ(above.pressure_pa, 0.0);
  EXPECT_EQ(above.density_kg_m3, 0.0);
  EXPECT_TRUE(std::isnan(above.speed_of_sound_m_s));
  EXPECT_TRUE(std::isnan(above.temperature_k));
  const ascent::AtmosphereSample s = ascent::table_atmosphere(table, 1e6);
  EXPECT_EQ(s.density_kg_m3, 0.0);
  EXPECT_TRUE(std::isnan(s.speed_of_sound_m_s));
}

TEST(TableAtmosphereTest, FormatLeniencies) {
  // BOM, CRLF, comments, blank lines, spaces, quoted header names, columns in another order.
  const AtmosphereTableSettings table = parse_atmosphere_table(
      "\xEF\xBB\xBF# a comment\r\n"
      "\r\n"
      " \"density_kg_m3\" , altitude_km ,pressure_pa\r\n"
      "1.0, 0, 1000\r\n"
      "  # another\r\n"
      "5e-1 , +2.0 , 2.5e2\r\n");
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[1].altitude_m, 2000.0);
  EXPECT_EQ(table.rows[1].pressure_pa, 250.0);
  EXPECT_EQ(table.rows[1].density_kg_m3, 0.5);
}

void expect_parse_error(const std::string& csv, int line, const std::string& phrase) {
  try {
    parse_atmosphere_table(csv);
    ADD_FAILURE() << "no error for:\n" << csv;
  } catch (const TableParseError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.message().find(phrase), std::string::npos) << e.what();
    if (line > 0) {
      EXPECT_EQ(std::string(e.what()).rfind("line " + std::to_string(line) + ": ", 0), 0u) << e.what();
    }
  }
}

TEST(TableAtmosphereParseTest, ErrorsCarryTheLine) {
  const std::string header = "altitude_km,pressure_pa,density_kg_m3\n";
  expect_parse_error("", 0, "empty");
  expect_parse_error("# only a comment\n\n", 0, "empty");
  expect_parse_error("0,101325,1.225\n1,90000,1.1\n", 1, "header");
  expect_parse_error("altitude_km,pressure_kpa,density_kg_m3\n", 1, "unknown column 'pressure_kpa'");
  expect_parse_error("altitude_km,pressure_pa\n", 1, "missing column 'density_kg_m3'");
  expect_parse_error("altitude_km,pressure_pa,pressure_pa,density_kg_m3\n", 1, "appears twice");
  expect_parse_error(header + "0,101325,1.225\n", 2, "at least two rows");  // the only row's line
  expect_parse_error(header, 0, "at least two rows");
  expect_parse_error(header + "0,101325,1.225\n1,90000\n", 3, "expected 3");
  expect_parse_error(header + "0,101325,1.225\n\n1,9e4x,1.1\n", 4, "'9e4x' in column pressure_pa");
  expect_parse_error(header + "0,101325,1.225\n1,,1.1\n", 3, "not a finite number");
  expect_parse_error(header + "0,101325,1.225\n1,nan,1.1\n", 3, "not a finite number");
  expect_parse_error(header + "0,101325,1.225\n1,inf,1.1\n", 3, "not a finite number");
  expect_parse_error(header + "0,101325,1.225\n1,1e999,1.1\n", 3, "not a finite number");
  expect_parse_error(header + "0,101325,1.225\n1,0x10,1.1\n", 3, "not a finite number");
  expect_parse_error(header + "0,101325,1.225\n1,1 000,1.1\n", 3, "not a finite number");
  expect_parse_error(header + "0,101325,1.225\n1,++5,1.1\n", 3, "not a finite number");
  expect_parse_error(header + "0,101325,1.225\n1,0,1.1\n", 3, "pressure_pa must be > 0");
  expect_parse_error(header + "0,101325,1.225\n1,9e4,-1\n", 3, "density_kg_m3 must be > 0");
  expect_parse_error(header + "0,101325,1.225\n# c\n0,9e4,1\n", 4, "increase strictly");
  expect_parse_error(header + "5,101325,1.225\n4,9e4,1\n", 3, "previous row, line 2");
}

TEST(TableAtmosphereParseTest, MakeValidatesToo) {
  using Row = ascent::AtmosphereTableRow;
  EXPECT_THROW(make_atmosphere_table({Row{0, 1, 1}}), std::invalid_argument);
  EXPECT_THROW(make_atmosphere_table({Row{0, 1, 1}, Row{0, 1, 1}}), std::invalid_argument);
  EXPECT_THROW(make_atmosphere_table({Row{0, 1, 1}, Row{1, 0, 1}}), std::invalid_argument);
  EXPECT_NO_THROW(make_atmosphere_table({Row{0, 1, 1}, Row{1, 0.5, 0.5}}));
}

}  // namespace
