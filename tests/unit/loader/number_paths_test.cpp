// The field table as the one source of every number's path, member and bound
// (loader/number_paths.h, loader/range_check.h).
//
// References: the walker's own paths. Every number the table binds is reached by one path text,
// the one `--set` takes and the messages name; so for every shipped mission and good fixture,
// setting each number to the value it already has (written shortest round-trip, which reads back
// to the same double) must load and give that value back exactly (==). The bounds are the table's
// and nothing else's: a value outside one must be refused by the loader (exit 2) and by the range
// check trials and sweep cases use, both, for every bounded number of the missions below.
#include <gtest/gtest.h>

#include <filesystem>

#include <fmt/format.h>

#include "loader/load_mission.h"
#include "loader/number_paths.h"
#include "loader/range_check.h"
#include "loader_test_support.h"

namespace ascent {
namespace {

std::vector<std::string> shipped_missions() {
  std::vector<std::string> files;
  const std::string root = ASCENT_SOURCE_DIR;
  for (const char* dir : {"missions/rally6", "missions/vehicle", "missions/gravity-turn", "tests/fixtures/good",
                          "tests/fixtures/newton"}) {
    for (const auto& entry : std::filesystem::directory_iterator(root + "/" + dir)) {
      if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool varied_by_a_target(const MissionSettings& m, const std::string& path) {
  for (const TargetSettings& t : m.targets) {
    for (const TargetVariable& v : t.vary) {
      if (v.path == path) return true;
    }
  }
  if (m.optimize) {  // an optimisation's variables are refused alike
    for (const OptimizeVariable& v : m.optimize->vary) {
      if (v.path == path) return true;
    }
  }
  return false;
}

TEST(NumberPaths, EveryNumberIsReachedByThePathSetTakes) {
  std::size_t checked = 0;
  std::size_t attitude_nodes = 0;  // tests/fixtures/good/*rotating-earth*.yaml's
  for (const std::string& file : shipped_missions()) {
    const MissionSettings m = load_mission_file(file);
    for (const loader::NumberPath& p : loader::number_paths(m)) {
      const double value = p.read(m);
      const std::string text = fmt::format("{}", value);
      if (varied_by_a_target(m, p.text)) {
        // The contract: a --set of a path a target varies is an input error (its target would
        // overwrite it), the same path all the same.
        EXPECT_THROW(load_mission_file(file, {{p.text, text}}), InputError) << file << ": " << p.text;
        continue;
      }
      MissionSettings again;
      try {
        again = load_mission_file(file, {{p.text, text}});
      } catch (const InputError& e) {
        ADD_FAILURE() << file << ": --set " << p.text << "=" << text << ": " << e.what();
        continue;
      }
      const auto found = loader::find_number_path(again, p.text);
      ASSERT_TRUE(found.has_value()) << file << ": " << p.text;
      EXPECT_EQ(found->read(again), value) << file << ": " << p.text;
      ++checked;
      if (p.text.find(".attitude.") != std::string::npos) ++attitude_nodes;
    }
  }
  EXPECT_GT(checked, 300u);
  // rotating-earth-attitude.yaml's burn1: 4 pitch and 2 heading nodes, burn2: 2 pitch nodes; and
  // optimize-rotating-earth.yaml's same 8, less the 2 pitch nodes it optimises.
  EXPECT_EQ(attitude_nodes, 14u);  // every mission's stages, environment, integrator, vehicle ...
}

TEST(NumberPaths, NamesAsTheWalkerNames) {
  const MissionSettings m = load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/missions/vehicle/table6-problem-1.yaml");
  for (const char* path : {"burn1.duration", "burn1.tilt.amplitude", "coast1.intervals", "environment.earth_radius",
                           "integrator.tolerance", "vehicle.payload", "vehicle.first.isp", "vehicle.second.stage_mass"}) {
    EXPECT_TRUE(loader::find_number_path(m, path).has_value()) << path;
  }
  // Not numbers the table binds: ids, choices, a target's own (bound by hand), absent optionals.
  for (const char* path : {"burn1.id", "integrator.method", "targets.1.tolerance", "vehicle.first.mass_flow", "burn1"}) {
    EXPECT_FALSE(loader::find_number_path(m, path).has_value()) << path;
  }
  const auto isp = loader::find_number_path(m, "vehicle.first.isp");
  MissionSettings changed = m;
  isp->write(changed, 300.0);
  EXPECT_EQ(*changed.vehicle->stages[0].specific_impulse_s, 300.0);
}

// A value just outside each bound: what the bound refuses, written as --set writes it.
std::optional<double> outside(const loader::FieldSpec& f) {
  switch (f.bound) {
    case loader::Bound::positive: return 0.0;
    case loader::Bound::non_negative: return -1.0;
    case loader::Bound::within: return f.exclusive ? f.upper : f.upper * 2.0 + 1.0;
    case loader::Bound::finite:  // the walker refuses non-finite numbers before any bound
    case loader::Bound::any: break;
  }
  return std::nullopt;
}

TEST(RangeCheck, TheLoaderAndTheRangeCheckRefuseTheSameValues) {
  std::size_t checked = 0;
  for (const char* name : {"missions/rally6/problem-1.yaml", "missions/vehicle/table6-problem-1.yaml",
                           "missions/gravity-turn/classic.yaml", "missions/rally6/fig7-two-goals.yaml",
                           "missions/rally6/problem-1-dopri5.yaml"}) {
    const std::string file = std::string(ASCENT_SOURCE_DIR) + "/" + name;
    const MissionSettings m = load_mission_file(file);
    ASSERT_EQ(loader::settings_out_of_range(m), "") << name;
    for (const loader::NumberPath& p : loader::number_paths(m)) {
      const auto bad = outside(*p.field);
      if (!bad) continue;
      EXPECT_THROW(load_mission_file(file, {{p.text, fmt::format("{}", *bad)}}), InputError) << name << ": " << p.text;
      MissionSettings written = m;
      p.write(written, *bad);
      EXPECT_NE(loader::settings_out_of_range(written), "") << name << ": " << p.text << " = " << *bad;
      ++checked;
    }
  }
  EXPECT_GT(checked, 60u);
}

// TiltWindowSlackDisagreed (fixed): a window of start 2.2 s and duration 1.1 s in a 3.3 s stage
// (2.2 + 1.1 = 3.3000000000000003 in doubles) loaded, by the loader's 1e-12 slack, but every trial
// and sweep case of it failed "no longer fits the stage". One rule now serves all three.
TEST(Regression, TiltWindowSlackDisagreed) {
  StageSettings stage;
  stage.id = "burn1";
  stage.duration_s = 3.3;
  stage.initial_mass_kg = 1000.0;
  stage.mass_flow_kg_s = 10.0;
  stage.vacuum_thrust_n = 30000.0;
  stage.diameter_m = 1.0;
  stage.tilt = TiltSettings{-0.01, 2.2, 1.1};
  ASSERT_GT(2.2 + 1.1, 3.3);
  EXPECT_TRUE(loader::tilt_window_fits(*stage.tilt, stage.duration_s));
  EXPECT_EQ(loader::stage_out_of_range(stage), "");
  stage.tilt->duration_s = 1.1 + 1e-9;  // far beyond rounding: still refused
  EXPECT_EQ(loader::stage_out_of_range(stage), "tilt window ending at 3.3000000010000003 s no longer fits the stage's 3.3 s");

  EXPECT_EQ(testing::error_of(testing::minimal_mission(),
                              {{"burn1.duration", "3.3 s"}, {"burn1.tilt.start", "2.2 s"}, {"burn1.tilt.duration", "1.1 s"}}),
            "loaded");
}

TEST(RangeCheck, NamesTheValueItRefuses) {
  MissionSettings m = load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/missions/rally6/problem-1.yaml");
  MissionSettings bad = m;
  bad.stages[0].duration_s = -3.0;
  EXPECT_EQ(loader::settings_out_of_range(bad), "burn1: duration -3 s is not positive");
  bad = m;
  bad.environment.earth_radius_m = 0.0;
  EXPECT_EQ(loader::settings_out_of_range(bad), "environment.earth_radius 0 m is not positive");
  bad = m;
  bad.integrator.tolerance = 0.5;
  EXPECT_EQ(loader::settings_out_of_range(bad), "integrator.tolerance 0.5 is not a tolerance from 1e-14 to 1e-2");
}

}  // namespace
}  // namespace ascent
