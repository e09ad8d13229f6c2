// thrust_scale and isp_scale (contract, "Closed-loop guidance"): what is flown differs from what
// is stated. Reference values by hand from the definitions: thrust and mass flow both times
// thrust_scale (Isp unchanged), the thrust times isp_scale at the same flow; a derived burn
// burns its propellant at the flown flow, so it lasts M_p / (thrust_scale mdot); a vehicle
// stage's scales and a stage of motion's multiply. Exact arithmetic on a few doubles: 1e-12
// relative. At 1 every flown number is the stated one bit for bit (x * 1 == x).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "loader/load_mission.h"
#include "physics/forces.h"

namespace ascent {
namespace {

const std::string kVehicle = std::string(ASCENT_SOURCE_DIR) + "/missions/vehicle/table6-problem-1.yaml";

const StageSettings& stage(const MissionSettings& m, const std::string& id) {
  for (const StageSettings& s : m.stages)
    if (s.id == id) return s;
  throw std::logic_error("no stage " + id);
}

TEST(FlownScales, TheFlownThrustAndFlowAreTheStatedTimesTheScales) {
  const MissionSettings nominal = load_mission_file(kVehicle);
  const MissionSettings m = load_mission_file(kVehicle, {{"burn2.thrust_scale", "0.95"}, {"vehicle.second.isp_scale", "1.02"}});
  const StageSettings& s0 = stage(nominal, "burn2");
  const StageSettings& s = stage(m, "burn2");
  // What the mission states is unchanged (guidance reads it); the model flies the scaled.
  EXPECT_EQ(s.mass_flow_kg_s, s0.mass_flow_kg_s);
  EXPECT_EQ(s.vacuum_thrust_n, s0.vacuum_thrust_n);
  const StageModel flown = make_stage_model(s);
  EXPECT_NEAR(flown.mass_flow_kg_s / (0.95 * s0.mass_flow_kg_s), 1.0, 1e-12);
  EXPECT_NEAR(flown.vacuum_thrust_n / (0.95 * 1.02 * s0.vacuum_thrust_n), 1.0, 1e-12);
  // The derived burn burns the same propellant at the flown flow.
  EXPECT_NEAR(s.duration_s / (s0.duration_s / 0.95), 1.0, 1e-12);
}

TEST(FlownScales, AtOneTheFlownIsTheStatedBitForBit) {
  const MissionSettings m = load_mission_file(kVehicle);
  for (const StageSettings& s : m.stages) {
    const StageModel flown = make_stage_model(s);
    EXPECT_EQ(flown.mass_flow_kg_s, s.mass_flow_kg_s);
    EXPECT_EQ(flown.vacuum_thrust_n, s.vacuum_thrust_n);
  }
}

TEST(FlownScales, AVehicleStagesScaleEqualsItsBurnsScale) {
  const MissionSettings a = load_mission_file(kVehicle, {{"vehicle.second.thrust_scale", "0.97"}});
  const MissionSettings b = load_mission_file(kVehicle, {{"burn2.thrust_scale", "0.97"}});
  EXPECT_EQ(stage(a, "burn2").duration_s, stage(b, "burn2").duration_s);
  EXPECT_EQ(make_stage_model(stage(a, "burn2")).mass_flow_kg_s, make_stage_model(stage(b, "burn2")).mass_flow_kg_s);
}

}  // namespace
}  // namespace ascent
