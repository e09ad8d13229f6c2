// Quantities: the contract's unit table with exact factors, and the "<number> <unit>" grammar.
//
// References: the factors are definitions, not measurements: 1 lb = 0.45359237 kg and 1 ft =
// 0.3048 m (international yard and pound, 1959), 1 nmi = 1852 m (1929), 1 lbf = 1 lb x 9.80665
// m/s^2 = 4.4482216152605 N (standard gravity, 1901; the product is exact in decimal), 1 min =
// 60 s, 1 deg = pi/180 rad; SI prefixes are powers of ten.
// Tolerances: a unit that is a power of ten is applied in the decimal digits, so the result is
// the double nearest the exact decimal value and is compared with ==. A unit with another factor
// costs one more rounding (the product of two doubles), so it is compared within 1 ulp of the
// exact value, written as a decimal literal.
#include <clocale>
#include <cstdlib>
#include <filesystem>
#include <cmath>
#include <limits>
#include <regex>
#include <set>

#include <gtest/gtest.h>

#include "units/quantity.h"

namespace ascent::units {
namespace {

double si(std::string_view text) {
  const QuantityText q = read_quantity(text);
  EXPECT_EQ(q.problem, QuantityText::Problem::none) << text;
  return q.si;
}

// |got - exact| <= 1 ulp of exact.
void expect_within_one_ulp(double got, double exact) {
  EXPECT_LE(std::fabs(got - exact), std::fabs(exact) * std::numeric_limits<double>::epsilon()) << got << " vs " << exact;
}

TEST(Quantity, PowersOfTenAreExactInDecimal) {
  EXPECT_EQ(si("1.005 km"), 1005.0);  // 1.005 * 1000.0 in double is 1004.9999999999999
  EXPECT_EQ(si("89.52 km"), 89520.0);
  EXPECT_EQ(si("1 g"), 0.001);
  EXPECT_EQ(si("2.5 t"), 2500.0);
  EXPECT_EQ(si("101.325 kPa"), 101325.0);
  EXPECT_EQ(si("8.424 km/s"), 8424.0);
  EXPECT_EQ(si("398601.2 km^3/s^2"), 3.986012e14);
  EXPECT_EQ(si("6378.145 km"), 6378145.0);
  EXPECT_EQ(si("1.5e-3 kN"), 1.5);
  EXPECT_EQ(si("665 kN"), 665000.0);
}

TEST(Quantity, SiUnitsAreTheNumberItself) {
  EXPECT_EQ(si("1 kg"), 1.0);
  EXPECT_EQ(si("-0.001 rad/s"), -0.001);
  EXPECT_EQ(si("3 m"), 3.0);
  EXPECT_EQ(si("120 s"), 120.0);
  EXPECT_EQ(si("2 N"), 2.0);
  EXPECT_EQ(si("0.5 rad"), 0.5);
  EXPECT_EQ(si("7 kg/s"), 7.0);
  EXPECT_EQ(si("7 m/s"), 7.0);
  EXPECT_EQ(si("7 Pa"), 7.0);
  EXPECT_EQ(si("1.225 kg/m^3"), 1.225);
  EXPECT_EQ(si("3.986012e14 m^3/s^2"), 3.986012e14);
}

TEST(Quantity, DefinedFactors) {
  EXPECT_EQ(si("1 lb"), 0.45359237);
  EXPECT_EQ(si("1 ft"), 0.3048);
  EXPECT_EQ(si("1 nmi"), 1852.0);
  EXPECT_EQ(si("1 lbf"), 4.4482216152605);
  EXPECT_EQ(si("1 min"), 60.0);
  EXPECT_EQ(si("1 lb/s"), 0.45359237);
  EXPECT_EQ(si("1 ft/s"), 0.3048);
  expect_within_one_ulp(si("400000 lb"), 181436.948);
  expect_within_one_ulp(si("2200 lb/s"), 997.903214);
  expect_within_one_ulp(si("665000 lbf"), 2958067.3741482325);
  expect_within_one_ulp(si("665 klbf"), 2958067.3741482325);
  expect_within_one_ulp(si("100 nmi"), 185200.0);
  expect_within_one_ulp(si("9.84 ft"), 2.999232);
  expect_within_one_ulp(si("180 deg"), 3.141592653589793);
  expect_within_one_ulp(si("1 deg/s"), 0.017453292519943295);
}

TEST(Quantity, TheSpaceIsOptionalAndSingle) {
  EXPECT_EQ(si("120s"), 120.0);
  EXPECT_EQ(si("-0.001rad/s"), -0.001);
  const QuantityText two_spaces = read_quantity("120  s");
  EXPECT_EQ(two_spaces.problem, QuantityText::Problem::unknown_unit);
  EXPECT_EQ(two_spaces.unit_text, " s");
}

TEST(Quantity, NumberSyntaxIsTheYamlCoreFloat) {
  EXPECT_EQ(si("5. s"), 5.0);
  EXPECT_EQ(si(".5 s"), 0.5);
  EXPECT_EQ(si("+2 s"), 2.0);
  EXPECT_EQ(si("-.5e-3 s"), -0.0005);
  EXPECT_EQ(si("1E3 s"), 1000.0);
  EXPECT_EQ(decimal_length("5e"), 1u);   // "5" then the unit "e"
  EXPECT_EQ(decimal_length("1e+"), 1u);
  EXPECT_EQ(decimal_length("."), 0u);
  EXPECT_EQ(decimal_length("+"), 0u);
  EXPECT_EQ(decimal_length("e3"), 0u);
  EXPECT_EQ(decimal_length("1.2.3"), 3u);
  EXPECT_EQ(decimal_length("0x1F"), 1u);  // hexadecimal is for bare YAML integers only
}

TEST(Quantity, UnitNamesAreCaseSensitive) {
  for (const char* text : {"1 KG", "1 Kg", "1 S", "1 LB", "1 Rad", "1 kpa", "1 n"}) {
    EXPECT_EQ(read_quantity(text).problem, QuantityText::Problem::unknown_unit) << text;
  }
}

TEST(Quantity, ProblemsAreTold) {
  EXPECT_EQ(read_quantity("fast").problem, QuantityText::Problem::no_number);
  EXPECT_EQ(read_quantity("").problem, QuantityText::Problem::no_number);
  EXPECT_EQ(read_quantity("120").problem, QuantityText::Problem::no_unit);
  EXPECT_EQ(read_quantity("120 ").problem, QuantityText::Problem::no_unit);
  const QuantityText sec = read_quantity("5 sec");
  EXPECT_EQ(sec.problem, QuantityText::Problem::unknown_unit);
  EXPECT_EQ(sec.unit_text, "sec");
  const QuantityText huge = read_quantity("1e999 km");
  EXPECT_EQ(huge.problem, QuantityText::Problem::out_of_range);
  EXPECT_EQ(huge.kind, Kind::length);
  EXPECT_EQ(read_quantity("1e-400 m").problem, QuantityText::Problem::out_of_range);
  // Within range as a number, beyond it once the factor is applied.
  EXPECT_EQ(read_quantity("1e306 nmi").problem, QuantityText::Problem::out_of_range);
  // An exponent far beyond int range saturates instead of wrapping around to a small number.
  EXPECT_EQ(read_quantity("1e99999999999999999999 km").problem, QuantityText::Problem::out_of_range);
}

TEST(Quantity, KindsOfUnits) {
  EXPECT_EQ(kind_of_unit("rad/s"), Kind::angular_rate);
  EXPECT_EQ(kind_of_unit("rad"), Kind::angle);
  EXPECT_EQ(kind_of_unit("t"), Kind::mass);
  EXPECT_EQ(kind_of_unit("nmi"), Kind::length);
  EXPECT_FALSE(kind_of_unit("sec").has_value());
  // Unit names are unique across kinds but `g` (the gram, and standard gravity as the contract
  // writes accelerations), so a unit alone says which kind was meant, or the field's kind does.
  std::set<std::string_view> names;
  std::size_t count = 0;
  for (const auto& k : all_kinds()) {
    EXPECT_EQ(&info(k.kind), &k);
    for (const auto& u : k.units) {
      names.insert(u.name);
      ++count;
    }
  }
  EXPECT_EQ(names.size() + 1, count);
  EXPECT_EQ(kind_of_unit("g"), Kind::mass);
  EXPECT_EQ(kind_of_unit("g", Kind::acceleration), Kind::acceleration);
  EXPECT_EQ(kind_of_unit("g", Kind::time), Kind::mass);  // a kind without a `g`: the first kind's
}

TEST(Quantity, AccelerationIsInStandardGravities) {
  // Reference: g0 = 9.80665 m/s^2 by definition (CGPM 1901); the contract's `max_acceleration: 6 g`.
  const QuantityText six_g = read_quantity("6 g", Kind::acceleration);
  ASSERT_EQ(six_g.problem, QuantityText::Problem::none);
  EXPECT_EQ(six_g.kind, Kind::acceleration);
  EXPECT_EQ(six_g.si, 6 * 9.80665);
  EXPECT_EQ(read_quantity("12.5 m/s^2").si, 12.5);
  EXPECT_EQ(read_quantity("12.5 m/s^2").kind, Kind::acceleration);
  const QuantityText grams = read_quantity("6 g");
  EXPECT_EQ(grams.kind, Kind::mass);
  EXPECT_EQ(grams.si, 6e-3);
  EXPECT_EQ(expected_text(Kind::acceleration),
            "an acceleration: a number in m/s^2 or \"<number> <unit>\" with unit m/s^2, g");
  // The schema's pattern names each unit once, though two kinds have `g`.
  EXPECT_NE(quantity_pattern({Kind::mass, Kind::acceleration}).find("(kg|g|t|lb|m/s\\^2)$"), std::string::npos)
      << quantity_pattern({Kind::mass, Kind::acceleration});
}

TEST(Quantity, ExpectedTextListsTheUnits) {
  EXPECT_EQ(expected_text(Kind::angular_rate),
            "an angular rate: a number in rad/s or \"<number> <unit>\" with unit rad/s, deg/s");
  EXPECT_EQ(expected_text(Kind::force), "a force: a number in N or \"<number> <unit>\" with unit N, kN, lbf, klbf");
  EXPECT_EQ(expected_text(Kind::dimensionless), "a number");
}

// A decimal-comma locale to switch to: an installed one, or else one compiled with glibc's
// localedef from Debian's `locales` data into a folder of the test's own, which setlocale finds
// through LOCPATH (glibc reads it at every call). Empty when neither can be had.
// `built` is the folder made for it (to remove afterwards), empty for an installed locale.
std::string decimal_comma_locale(std::string& built) {
  for (const char* name : {"de_DE.UTF-8", "fr_FR.UTF-8", "de_DE", "ru_RU.UTF-8"}) {
    if (std::setlocale(LC_NUMERIC, name) != nullptr) return name;
  }
  char folder[] = "/tmp/ascent-locale-XXXXXX";
  if (mkdtemp(folder) == nullptr) return "";
  built = folder;
  const std::string command =
      std::string("localedef -i de_DE -f UTF-8 ") + folder + "/de_DE.UTF-8 >/dev/null 2>&1";
  if (std::system(command.c_str()) != 0) return "";
  setenv("LOCPATH", folder, 1);
  return std::setlocale(LC_NUMERIC, "de_DE.UTF-8") != nullptr ? "de_DE.UTF-8" : "";
}

TEST(Quantity, ParsingIgnoresTheLocale) {
  // A decimal-comma locale must not turn "1.5" into 1 (strtod would).
  const char* previous = std::setlocale(LC_ALL, nullptr);
  const std::string saved = previous ? previous : "C";
  std::string built;
  const std::string locale = decimal_comma_locale(built);
  struct RemoveBuilt {
    const std::string& folder;
    ~RemoveBuilt() {
      if (!folder.empty()) std::filesystem::remove_all(folder);
    }
  } remove_built{built};
  if (locale.empty()) {
    std::setlocale(LC_ALL, saved.c_str());
    GTEST_SKIP() << "no decimal-comma locale installed and localedef could not build one "
                    "(Debian's `locales`, which scripts/setup.sh installs)";
  }
  ASSERT_NE(std::setlocale(LC_ALL, locale.c_str()), nullptr);
  ASSERT_STREQ(std::localeconv()->decimal_point, ",") << locale << " is not a decimal-comma locale";
  EXPECT_EQ(si("1.5 s"), 1.5);
  EXPECT_EQ(parse_decimal("2.25"), 2.25);
  std::setlocale(LC_ALL, saved.c_str());
}

// The schema's pattern and the loader's reader accept the same strings (the schema cannot see
// that 1e999 overflows; both agree it is a length written correctly).
TEST(Quantity, SchemaPatternAgreesWithTheReader) {
  const std::vector<Kind> kinds = {Kind::length, Kind::time};
  const std::regex pattern(quantity_pattern(kinds), std::regex::ECMAScript);
  for (const char* text : {"1 m", "1m", "1  m", "-2.5e3 km", "+.5 nmi", "5. ft", "1e999 km", "3 s", "2 min", "1 kg",
                           "1 M", "m", "1", " 1 m", "1 m ", "1.2.3 m", "1e m", "0x10 m", "1,5 m", ".e3 m"}) {
    const QuantityText q = read_quantity(text);
    const bool reader_accepts = (q.problem == QuantityText::Problem::none ||
                                 q.problem == QuantityText::Problem::out_of_range) &&
                                (q.kind == Kind::length || q.kind == Kind::time);
    EXPECT_EQ(std::regex_match(std::string(text), pattern), reader_accepts) << text;
  }
}

}  // namespace
}  // namespace ascent::units
