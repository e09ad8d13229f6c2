// The "more models" keys of the contract (interface.md, "More models") load into the settings
// they say, are refused with messages at the value to change, and survive the resolved mission.
//
// References: the contract's own examples ({model: exponential, density: 1.225 kg/m^3,
// scale_height: 7.5 km}, {model: constant, drag_coefficient: 0.5, lift_slope: 0}, tolerance 1e-10,
// output_step 1 s, pitch_over at 130 m to 89.85 deg) and small table files written by the test.
// Values are written as the loader computes them (decimal times the unit's factor, one rounding),
// so == is the comparison; angles in degrees use the loader's factor pi/180.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "base/input_error.h"
#include "base/json_writer.h"
#include "loader/load_mission.h"
#include "loader_test_support.h"

namespace ascent {
namespace {

using testing::edited;
using testing::error_of;
using testing::minimal_mission;

std::string with_environment(const std::string& lines) {
  return edited(minimal_mission(), "name: fixture\n", "name: fixture\nenvironment:\n" + lines);
}

std::string with_integrator(const std::string& lines) {
  return edited(minimal_mission(), "name: fixture\n", "name: fixture\nintegrator:\n" + lines);
}

std::string with_launch(const std::string& lines) {
  return edited(minimal_mission(), "name: fixture\n", "name: fixture\nlaunch:\n" + lines);
}

// A scratch directory with a mission and its table files, removed afterwards.
class TableFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("ascent-more-models-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_ / "tables");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::filesystem::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  std::filesystem::path dir_;
};

TEST(MoreModels, NamedAtmospheresAndAerodynamics) {
  const MissionSettings m = load_mission_text(with_environment("  atmosphere: us1976\n  aerodynamics: none\n"), "m.yaml");
  EXPECT_EQ(m.environment.atmosphere, AtmosphereModel::us1976);
  EXPECT_EQ(m.environment.aerodynamics, AerodynamicsModel::none);
}

TEST(MoreModels, ExponentialAtmosphereAndConstantAerodynamics) {
  const MissionSettings m = load_mission_text(
      with_environment("  atmosphere: {model: exponential, density: 1.225 kg/m^3, scale_height: 7.5 km}\n"
                       "  aerodynamics: {model: constant, drag_coefficient: 0.5, lift_slope: 0}\n"),
      "m.yaml");
  EXPECT_EQ(m.environment.atmosphere, AtmosphereModel::exponential);
  EXPECT_EQ(m.environment.exponential_atmosphere.density_kg_m3, 1.225);
  EXPECT_EQ(m.environment.exponential_atmosphere.scale_height_m, 7500.0);
  EXPECT_EQ(m.environment.aerodynamics, AerodynamicsModel::constant);
  EXPECT_EQ(m.environment.constant_aerodynamics.drag_coefficient, 0.5);
  EXPECT_EQ(m.environment.constant_aerodynamics.lift_slope_per_rad, 0.0);
}

TEST(MoreModels, ModelMistakesAreShapeOrSemanticErrorsAtTheValue) {
  // A model with parameters named without them.
  EXPECT_NE(error_of(with_environment("  atmosphere: exponential\n")).find(
                "m.yaml:6:15: environment.atmosphere: found \"exponential\", expected one of rally6, vacuum, us1976, or a "
                "mapping {model: exponential, density, scale_height}"),
            std::string::npos)
      << error_of(with_environment("  atmosphere: exponential\n"));
  // An unknown model in a mapping, with a suggestion.
  EXPECT_NE(error_of(with_environment("  atmosphere: {model: exponentail, density: 1, scale_height: 1}\n"))
                .find("environment.atmosphere.model: found \"exponentail\", expected one of exponential, table (did you "
                      "mean exponential?)"),
            std::string::npos);
  // A missing parameter, a parameter of the wrong kind, an unknown key.
  EXPECT_NE(error_of(with_environment("  atmosphere: {model: exponential, density: 1.2}\n"))
                .find("environment.atmosphere.scale_height: found nothing (the key is missing)"),
            std::string::npos);
  EXPECT_NE(error_of(with_environment("  atmosphere: {model: exponential, density: 1.2 kg, scale_height: 7 km}\n"))
                .find("environment.atmosphere.density"),
            std::string::npos);
  EXPECT_NE(error_of(with_environment("  aerodynamics: {model: constant, drag_coefficient: 0.5, file: x}\n"))
                .find("unknown key \"file\""),
            std::string::npos);
  // Physical sense.
  EXPECT_NE(error_of(with_environment("  atmosphere: {model: exponential, density: 0, scale_height: 7 km}\n"))
                .find("environment.atmosphere.density: found 0, expected a density greater than 0"),
            std::string::npos);
  EXPECT_NE(error_of(with_environment("  aerodynamics: {model: constant, drag_coefficient: -0.1}\n"))
                .find("expected a drag coefficient of 0 or more"),
            std::string::npos);
}

TEST_F(TableFiles, TablesAreReadRelativeToTheMissionFile) {
  write("tables/atmo.csv", "altitude_km,pressure_pa,density_kg_m3\n0,101325,1.225\n10,26500,0.41\n");
  write("tables/aero.csv", "mach,cd0,cdl,lift_slope\n0,0.3,0,2\n2,0.5,0.1,3\n");
  const std::string mission = write(
      "m.yaml", with_environment("  atmosphere: {model: table, file: tables/atmo.csv}\n"
                                 "  aerodynamics: {model: table, file: tables/aero.csv}\n"));
  const MissionSettings m = load_mission_file(mission);
  ASSERT_EQ(m.environment.atmosphere, AtmosphereModel::table);
  ASSERT_TRUE(m.environment.atmosphere_table);
  EXPECT_EQ(m.environment.atmosphere_table->rows.size(), 2u);
  EXPECT_EQ(m.environment.atmosphere_table->rows.back().altitude_m, 10000.0);
  EXPECT_TRUE(std::filesystem::path(m.environment.atmosphere_table_file).is_absolute());
  EXPECT_TRUE(std::filesystem::equivalent(m.environment.atmosphere_table_file, dir_ / "tables/atmo.csv"));
  ASSERT_EQ(m.environment.aerodynamics, AerodynamicsModel::table);
  EXPECT_EQ(m.environment.aerodynamics_table->rows.size(), 2u);

  // The resolved mission names the table by its absolute path, so it loads from anywhere.
  JsonWriter w;
  write_resolved_mission(w, m);
  const MissionSettings again = load_mission_text(w.str(), "elsewhere/resolved.json");
  EXPECT_EQ(again.environment.atmosphere_table_file, m.environment.atmosphere_table_file);
  EXPECT_EQ(again.environment.aerodynamics_table_file, m.environment.aerodynamics_table_file);
}

TEST_F(TableFiles, TableProblemsPointAtTheTableLine) {
  const std::string table = write("atmo.csv", "altitude_km,pressure_pa,density_kg_m3\n0,101325,1.225\n\n10,0,0.41\n");
  const std::string mission = write("m.yaml", with_environment("  atmosphere: {model: table, file: atmo.csv}\n"));
  try {
    load_mission_file(mission);
    FAIL() << "loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), std::filesystem::path(table).lexically_normal().string());
    EXPECT_EQ(e.line(), 4);  // blank lines count, as an editor shows them
    EXPECT_EQ(e.path(), "environment.atmosphere.file");
    EXPECT_NE(e.found().find("pressure_pa must be > 0"), std::string::npos) << e.what();
  }
  // A file that is not there: at the mission's `file` value.
  const std::string missing = write("n.yaml", with_environment("  atmosphere: {model: table, file: nope.csv}\n"));
  try {
    load_mission_file(missing);
    FAIL() << "loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), missing);
    EXPECT_EQ(e.line(), 6);
    EXPECT_NE(e.found().find("cannot be read"), std::string::npos) << e.what();
  }
  // DirectoryReadAsAnEmptyTable (fixed): a directory opens as a stream on Linux and read as an
  // empty table, reported at the directory's path with no line. It is an error at `file`.
  const std::string directory = write("d.yaml", with_environment("  atmosphere: {model: table, file: tables}\n"));
  try {
    load_mission_file(directory);
    FAIL() << "loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), directory);
    EXPECT_EQ(e.line(), 6);
    EXPECT_NE(e.found().find("is a directory"), std::string::npos) << e.what();
  }
}

TEST(MoreModels, IntegratorKeys) {
  const MissionSettings plain = load_mission_text(minimal_mission(), "m.yaml");
  EXPECT_EQ(plain.integrator.method, IntegratorMethod::rk4);
  EXPECT_FALSE(plain.integrator.split_at_events);
  EXPECT_EQ(plain.integrator.tolerance, 1e-10);
  EXPECT_FALSE(plain.integrator.output_step_s);

  const MissionSettings d =
      load_mission_text(with_integrator("  method: dopri5\n  tolerance: 1e-8\n  output_step: 0.5 s\n"), "m.yaml");
  EXPECT_EQ(d.integrator.method, IntegratorMethod::dopri5);
  EXPECT_EQ(d.integrator.tolerance, 1e-8);
  ASSERT_TRUE(d.integrator.output_step_s);
  EXPECT_EQ(*d.integrator.output_step_s, 0.5);

  const MissionSettings s = load_mission_text(with_integrator("  method: rk4\n  split_at_events: true\n"), "m.yaml");
  EXPECT_TRUE(s.integrator.split_at_events);

  // YAML 1.2: yes is a string, not a boolean.
  EXPECT_NE(error_of(with_integrator("  split_at_events: yes\n")).find("expected true or false"), std::string::npos);
  EXPECT_NE(error_of(with_integrator("  method: dopri5\n  tolerance: 1e-16\n"))
                .find("integrator.tolerance: found 1e-16, expected a tolerance from 1e-14 to 1e-2"),
            std::string::npos);
  EXPECT_NE(error_of(with_integrator("  output_step: 1 s\n")).find("output_step only with method: dopri5"),
            std::string::npos);
  // --set reaches the new keys like any other.
  const MissionSettings set = load_mission_text(minimal_mission(), "m.yaml",
                                                {{"integrator.method", "dopri5"}, {"integrator.tolerance", "1e-9"}});
  EXPECT_EQ(set.integrator.method, IntegratorMethod::dopri5);
  EXPECT_EQ(set.integrator.tolerance, 1e-9);
}

TEST(MoreModels, PitchOver) {
  // By altitude only in a flight that does not steer (issue 23: see semantic_checks_test.cpp).
  const std::string untilted =
      edited(with_launch("  pitch_over: {altitude: 130 m, flight_path_angle: 89.85 deg}\n"),
             "    tilt:\n      amplitude: -0.001 rad/s\n      start: 10 s\n      duration: 25 s\n", "");
  const MissionSettings a = load_mission_text(untilted.substr(0, untilted.find("targets:\n")), "m.yaml");
  ASSERT_TRUE(a.launch.pitch_over);
  EXPECT_EQ(*a.launch.pitch_over->altitude_m, 130.0);
  EXPECT_FALSE(a.launch.pitch_over->time_s);
  EXPECT_NEAR(a.launch.pitch_over->flight_path_angle_rad, 89.85 * M_PI / 180.0, 1e-15);

  const MissionSettings t =
      load_mission_text(with_launch("  pitch_over: {time: 5 s, flight_path_angle: 89 deg}\n"), "m.yaml");
  EXPECT_EQ(*t.launch.pitch_over->time_s, 5.0);

  EXPECT_NE(error_of(with_launch("  pitch_over: {flight_path_angle: 89 deg}\n")).find("exactly one of altitude or time"),
            std::string::npos);
  EXPECT_NE(error_of(with_launch("  pitch_over: {altitude: 1 km, time: 5 s, flight_path_angle: 89 deg}\n"))
                .find("both altitude and time"),
            std::string::npos);
  EXPECT_NE(error_of(with_launch("  pitch_over: {altitude: 1 km, flight_path_angle: 90 deg}\n"))
                .find("expected an angle between 0 and 90 deg, both excluded"),
            std::string::npos);
  EXPECT_NE(error_of(with_launch("  pitch_over: {altitude: -1 m, flight_path_angle: 80 deg}\n"))
                .find("launch.pitch_over.altitude: found \"-1 m\", expected a length greater than 0"),
            std::string::npos);
  // The fixture's tilt window opens at 10 s: a pitch-over timed after it would never happen.
  EXPECT_NE(error_of(with_launch("  pitch_over: {time: 12 s, flight_path_angle: 89 deg}\n"))
                .find("the tilt window of burn1 opens at 10 s from launch"),
            std::string::npos);
}

TEST(MoreModels, ResolvedMissionRoundTripsTheNewKeys) {
  const MissionSettings m = load_mission_text(
      edited(with_integrator("  method: dopri5\n  tolerance: 1e-9\n  output_step: 2 s\n"), "name: fixture\n",
             "name: fixture\nlaunch:\n  pitch_over: {time: 4 s, flight_path_angle: 1.5}\nenvironment:\n"
             "  atmosphere: {model: exponential, density: 1.2, scale_height: 8 km}\n"
             "  aerodynamics: {model: constant, drag_coefficient: 0.3, lift_slope: 2}\n"),
      "m.yaml");
  JsonWriter w;
  write_resolved_mission(w, m);
  const MissionSettings again = load_mission_text(w.str(), "resolved.json");
  EXPECT_EQ(again.integrator.method, IntegratorMethod::dopri5);
  EXPECT_EQ(again.integrator.tolerance, 1e-9);
  EXPECT_EQ(again.integrator.output_step_s, std::optional<double>(2.0));
  EXPECT_EQ(again.integrator.split_at_events, false);
  ASSERT_TRUE(again.launch.pitch_over);
  EXPECT_EQ(again.launch.pitch_over->time_s, std::optional<double>(4.0));
  EXPECT_EQ(again.launch.pitch_over->flight_path_angle_rad, 1.5);
  EXPECT_EQ(again.environment.atmosphere, AtmosphereModel::exponential);
  EXPECT_EQ(again.environment.exponential_atmosphere.scale_height_m, 8000.0);
  EXPECT_EQ(again.environment.constant_aerodynamics.lift_slope_per_rad, 2.0);
}

TEST(MoreModels, AnAtmosphereValueOnItsOwn) {
  EXPECT_EQ(load_atmosphere_text("us1976", "MODEL").atmosphere, AtmosphereModel::us1976);
  const EnvironmentSettings e = load_atmosphere_text("{model: exponential, density: 1.225, scale_height: 7.5 km}", "MODEL");
  EXPECT_EQ(e.atmosphere, AtmosphereModel::exponential);
  EXPECT_EQ(e.exponential_atmosphere.scale_height_m, 7500.0);
  try {
    load_atmosphere_text("{model: exponential, density: 1.225}", "MODEL");
    FAIL() << "loaded";
  } catch (const InputError& err) {
    EXPECT_EQ(err.file(), "MODEL");
    EXPECT_EQ(err.path(), "atmosphere.scale_height");
  }
  EXPECT_THROW(load_atmosphere_text("standard", "MODEL"), InputError);
}

}  // namespace
}  // namespace ascent
