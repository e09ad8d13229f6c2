// The 3-D flight over a rotating Earth (flight: rotating_earth, physics/rotating_earth.h) against
// references that do not share its code:
//  * with the Earth's rotation 0 it is the planar flight (Eq. 16-20) in the launch plane, at any
//    latitude and azimuth: the contract's acceptance rule (dopri5 at <= 1e-12; here 1e-13 on both), 1e-9 relative
//    on speed, altitude, range and mass and 1e-10 rad on psi. Those bounds are the two
//    integrations' own errors (at 1e-12 the 3-D psi missed by 1.03e-10 once in 16 cases: its
//    absolute tolerance acts on positions of 6.4e6 m), with room for the different arithmetic;
//  * a vacuum coast keeps the two-body invariants (energy, angular momentum, the orbit elements)
//    to 1e-10 relative: dopri5 at 1e-12 over 1000 s of a 7.6 km/s arc loses about 1e-12;
//  * the launch state is at rest on the pad in the Earth-fixed frame, by construction, exactly;
//  * launch.pitch_over: the classic gravity turn (missions/gravity-turn/classic.yaml) in 3-D at
//    rotation 0 is the planar one, to the same bounds as above;
//  * an attitude table's body axis has the elevation and azimuth the table gives (geometry, to
//    rounding), and a stage pitched at 90 deg throughout flies the vertical flight of a stage
//    without tilt (Eq. 16 with psi = pi/2), to the integration's error;
//  * environment.j2 turns the orbit's node at the secular rate of first-order theory,
//    dRAAN/dt = -3/2 n J2 (R/p)^2 cos i (Vallado, Eq. 9-41), to 1 % over ten orbits (the
//    osculating node also has short-period terms of order J2, 1e-3, that the mean rate omits);
//  * a vertical flight at rotation 0 stays on the radial line through the pad (thrust, gravity
//    and drag all along it), so its angular momentum is rounding: the contract's null rule
//    (|h| < 1e-9 |r||v|) leaves its orbit plane null;
//  * outside a tilt window the body axis is v_rel's direction within the launch plane, so the
//    angle between it and v_rel is the sideslip of v_rel out of that plane, atan2(|v_rel . p|,
//    |v_rel - (v_rel . p) p|), computed here from each row's state (to 1e-12 rad: a few roundings
//    of the two atan2s), and its sign, which only an in-plane angle has, is +;
//  * a flight that hits the ground: its `impact` is the ground-impact event's state, the last
//    trajectory row (dopri5 lands on the event: altitude 0 to 1 mm), bit for bit, and its stage
//    ends are those a successful flight of the same stages reports.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <limits>
#include <string>
#include <vector>

#include "../../regression/report_vehicle.h"
#include "analysis/inertial_orbit.h"
#include "flight/flight_plan.h"
#include "flight/fly.h"
#include "loader/load_mission.h"
#include "physics/rotating_earth.h"
#include "output/summary_json.h"
#include "solve/solve_mission.h"
#include "solve/trial_flights.h"

namespace ascent {
namespace {

constexpr double kDeg = M_PI / 180.0;

MissionSettings problem1(double latitude_deg, double azimuth_deg, double rotation_rate_rad_s) {
  MissionSettings m = testing::report_mission(TiltSettings{-8.0677e-3, 10.0, 25.0}, TiltSettings{-6.0e-3, 0.0, 150.0});
  m.integrator.method = IntegratorMethod::dopri5;
  m.integrator.tolerance = 1e-13;
  m.environment.rotation_rate_rad_s = rotation_rate_rad_s;
  LaunchSiteSettings site;
  site.latitude_rad = latitude_deg * kDeg;
  site.longitude_rad = -80.6 * kDeg;
  site.azimuths_rad = {azimuth_deg * kDeg};
  m.launch_site = site;
  return m;
}

std::vector<StateRecord> stage_ends(const MissionSettings& m) {
  const FlightPlan plan = make_flight_plan(m, m.stages);
  std::vector<StateRecord> ends(m.stages.size());
  const FlightOutcome outcome = fly_model(plan, 0, m.stages.size() - 1, FlightStart{},
                                          [&](std::size_t i, double stage_time_s, double time_s, const auto& x) {
                                            ends[i] = state_record(plan, i, stage_time_s, time_s, x);
                                          });
  EXPECT_EQ(outcome.termination, Termination::ok);
  return ends;
}

TEST(RotatingEarth, WithoutRotationItIsThePlanarFlightInTheLaunchPlane) {
  MissionSettings planar = problem1(0.0, 90.0, 0.0);
  const std::vector<StateRecord> reference = stage_ends(planar);
  for (const double latitude : {0.0, 28.5, -45.0, 80.0}) {
    for (const double azimuth : {0.0, 90.0, 135.0, 270.0}) {
      MissionSettings m = problem1(latitude, azimuth, 0.0);
      m.flight.model = FlightModel::rotating_earth;
      const std::vector<StateRecord> flown = stage_ends(m);
      for (std::size_t i = 0; i < flown.size(); ++i) {
        SCOPED_TRACE(::testing::Message() << "latitude " << latitude << ", azimuth " << azimuth << ", stage " << i);
        const StateRecord& a = flown[i];
        const StateRecord& b = reference[i];
        EXPECT_NEAR(a.speed_m_s, b.speed_m_s, 1e-9 * b.speed_m_s);
        EXPECT_NEAR(a.altitude_m, b.altitude_m, 1e-9 * b.altitude_m);
        EXPECT_NEAR(a.range_m, b.range_m, 1e-9 * b.range_m);
        EXPECT_NEAR(a.mass_kg, b.mass_kg, 1e-9 * b.mass_kg);
        EXPECT_NEAR(a.flight_path_angle_rad, b.flight_path_angle_rad, 1e-10);
        EXPECT_NEAR(a.crossrange_m, 0.0, 1e-6) << "in the launch plane";
        EXPECT_EQ(a.inertial_speed_m_s, a.speed_m_s) << "no rotation: inertial is air-relative";
      }
    }
  }
}

TEST(RotatingEarth, TheLaunchStateIsAtRestOnThePad) {
  MissionSettings m = problem1(28.5, 90.0, 7.292116e-5);
  m.flight.model = FlightModel::rotating_earth;
  const FlightPlan plan = make_flight_plan(m, m.stages);
  const EciState x = eci_launch_state(m.environment, plan.frame);
  const Vec3 v_rel = air_velocity(m.environment, x);
  EXPECT_EQ(v_rel.x, 0.0);
  EXPECT_EQ(v_rel.y, 0.0);
  EXPECT_EQ(v_rel.z, 0.0);
  StateRecord r;
  fill_eci_record(m.environment, plan.frame, 0.0, x, r);
  EXPECT_NEAR(r.latitude_rad, 28.5 * kDeg, 1e-15);
  EXPECT_NEAR(r.longitude_rad, -80.6 * kDeg, 1e-15);
  EXPECT_NEAR(r.altitude_m, 0.0, 1e-8);
  EXPECT_EQ(r.flight_path_angle_rad, M_PI / 2.0);
  EXPECT_TRUE(std::isnan(r.heading_rad)) << "at rest: no heading";
  // omega (R cos L0): the pad's eastward speed, 408.6 m/s at 28.5 deg.
  EXPECT_NEAR(r.inertial_speed_m_s, 7.292116e-5 * 6378145.0 * std::cos(28.5 * kDeg), 1e-9);
}

TEST(RotatingEarth, AVacuumCoastKeepsTheTwoBodyInvariants) {
  MissionSettings m = problem1(28.5, 45.0, 7.292116e-5);
  m.flight.model = FlightModel::rotating_earth;
  m.environment.atmosphere = AtmosphereModel::vacuum;
  StageSettings coast;
  coast.id = "coast";
  coast.duration_s = 1000.0;
  coast.initial_mass_kg = 1000.0;
  coast.intervals = 10;
  m.stages = {coast};
  const FlightPlan plan = make_flight_plan(m, m.stages);
  // 200 km up, 7.6 km/s inertial, 10 deg above the horizontal, heading north-east.
  EciState start;
  const LocalFrame local = local_frame(plan.frame.position_m);
  start.position_m = (6378145.0 + 200e3) * local.up;
  const Vec3 horizontal = std::sin(45.0 * kDeg) * local.east + std::cos(45.0 * kDeg) * local.north;
  start.velocity_m_s = 7600.0 * (std::cos(10.0 * kDeg) * horizontal + std::sin(10.0 * kDeg) * local.up);
  start.vertical_rise = 0.0;
  EciState end;
  const FlightOutcome outcome = fly_stages(plan, 0, 0, start, NoFlightObserver{}, &end);
  ASSERT_EQ(outcome.termination, Termination::ok);
  const double mu = m.environment.gravitational_parameter_m3_s2;
  const auto energy = [&](const EciState& s) {
    return dot(s.velocity_m_s, s.velocity_m_s) / 2.0 - mu / norm(s.position_m);
  };
  EXPECT_NEAR(energy(end), energy(start), 1e-10 * std::fabs(energy(start)));
  const Vec3 h0 = cross(start.position_m, start.velocity_m_s);
  const Vec3 h1 = cross(end.position_m, end.velocity_m_s);
  EXPECT_NEAR(norm(h1 - h0), 0.0, 1e-10 * norm(h0));
  const Injection a = injection_from_eci(mu, 6378145.0, start.position_m, start.velocity_m_s);
  const Injection b = injection_from_eci(mu, 6378145.0, end.position_m, end.velocity_m_s);
  EXPECT_NEAR(b.semi_major_axis_m, a.semi_major_axis_m, 1e-10 * a.semi_major_axis_m);
  EXPECT_NEAR(b.eccentricity, a.eccentricity, 1e-10);
  EXPECT_NEAR(b.inclination_rad, a.inclination_rad, 1e-10);
  EXPECT_NEAR(b.raan_rad, a.raan_rad, 1e-10);
  EXPECT_NEAR(b.argument_of_perigee_rad, a.argument_of_perigee_rad, 1e-10);
  EXPECT_GT(std::fabs(b.true_anomaly_rad - a.true_anomaly_rad), 0.1) << "it moved along the orbit";
}

TEST(RotatingEarth, J2TurnsTheNodeAtTheSecularRate) {
  MissionSettings m = problem1(0.0, 90.0, 0.0);
  m.flight.model = FlightModel::rotating_earth;
  m.environment.atmosphere = AtmosphereModel::vacuum;
  m.environment.j2 = 1.08263e-3;
  const double mu = m.environment.gravitational_parameter_m3_s2;
  const double R = m.environment.earth_radius_m;
  const double a = R + 500e3;
  const double inclination = 51.6 * kDeg;
  const double n = std::sqrt(mu / (a * a * a));
  StageSettings coast;
  coast.id = "coast";
  coast.duration_s = 10.0 * 2.0 * M_PI / n;
  coast.initial_mass_kg = 1000.0;
  coast.intervals = 10;
  m.stages = {coast};
  const FlightPlan plan = make_flight_plan(m, m.stages);
  // On the ascending node (RAAN 0): r along x, v in the plane tilted by i about x.
  EciState start;
  start.position_m = {a, 0.0, 0.0};
  start.velocity_m_s = std::sqrt(mu / a) * Vec3{0.0, std::cos(inclination), std::sin(inclination)};
  start.vertical_rise = 0.0;
  EciState end;
  ASSERT_EQ(fly_stages(plan, 0, 0, start, NoFlightObserver{}, &end).termination, Termination::ok);
  const Injection orbit = injection_from_eci(mu, R, end.position_m, end.velocity_m_s);
  const double drift = std::remainder(orbit.raan_rad, 2.0 * M_PI);
  const double secular = -1.5 * n * m.environment.j2 * (R / a) * (R / a) * std::cos(inclination) * coast.duration_s;
  EXPECT_LT(secular, -0.05) << "about -0.054 rad (-3.1 deg) over ten orbits at 500 km, 51.6 deg";
  EXPECT_NEAR(drift, secular, 0.01 * std::fabs(secular));
}

TEST(RotatingEarth, ThePitchOverIsThePlanarOneWithoutRotation) {
  MissionSettings planar =
      load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/missions/gravity-turn/classic.yaml");
  planar.integrator.tolerance = 1e-13;
  planar.integrator.output_step_s.reset();
  const std::vector<StateRecord> reference = stage_ends(planar);
  MissionSettings m = planar;
  m.flight.model = FlightModel::rotating_earth;
  m.environment.rotation_rate_rad_s = 0.0;
  LaunchSiteSettings site;
  site.latitude_rad = 40.0 * kDeg;
  site.azimuths_rad = {60.0 * kDeg};
  m.launch_site = site;
  const StateRecord a = stage_ends(m).back();
  const StateRecord& b = reference.back();
  EXPECT_NEAR(a.speed_m_s, b.speed_m_s, 1e-9 * b.speed_m_s);
  EXPECT_NEAR(a.altitude_m, b.altitude_m, 1e-9 * b.altitude_m);
  EXPECT_NEAR(a.range_m, b.range_m, 1e-9 * b.range_m);
  EXPECT_NEAR(a.flight_path_angle_rad, b.flight_path_angle_rad, 1e-10);
  EXPECT_NEAR(a.crossrange_m, 0.0, 1e-6) << "the turn stays in the launch plane";
}

TEST(RotatingEarth, AnAttitudeTableSetsTheBodyAxisElevationAndAzimuth) {
  MissionSettings m = problem1(28.5, 90.0, 7.292116e-5);
  m.flight.model = FlightModel::rotating_earth;
  m.stages[2].tilt.reset();
  m.stages[2].attitude = AttitudeSettings{{{0.0, 40.0 * kDeg}, {100.0, 20.0 * kDeg}}, {{0.0, 80.0 * kDeg}, {50.0, 100.0 * kDeg}}};
  const FlightPlan plan = make_flight_plan(m, m.stages);
  EciState x = eci_launch_state(m.environment, plan.frame);
  x.position_m = (1.0 + 80e3 / 6378145.0) * x.position_m;
  x.velocity_m_s = x.velocity_m_s + Vec3{1000.0, 2000.0, 500.0};
  // Stage time 25 s: pitch 40 + (20 - 40) 25/100 = 35 deg; heading 80 + 20 25/50 = 90 deg.
  const EciForceSample f = eci_forces(plan.stages[2].model, m.environment, plan.frame, 25.0, x, false);
  const LocalFrame local = local_frame(x.position_m);
  EXPECT_NEAR(std::asin(dot(f.body_axis, local.up)), 35.0 * kDeg, 1e-14);
  EXPECT_NEAR(std::atan2(dot(f.body_axis, local.east), dot(f.body_axis, local.north)), 90.0 * kDeg, 1e-14);
  // Past the last node the last angle holds: 20 deg at 150 s.
  const EciForceSample later = eci_forces(plan.stages[2].model, m.environment, plan.frame, 150.0, x, false);
  EXPECT_NEAR(std::asin(dot(later.body_axis, local.up)), 20.0 * kDeg, 1e-14);
}

TEST(RotatingEarth, AStagePitchedUpThroughoutFliesTheVerticalFlight) {
  MissionSettings planar = problem1(0.0, 90.0, 0.0);
  planar.stages.resize(1);
  planar.stages[0].tilt.reset();
  planar.stages[0].duration_s = 100.0;
  const StateRecord reference = stage_ends(planar).back();
  MissionSettings m = problem1(10.0, 30.0, 0.0);
  m.flight.model = FlightModel::rotating_earth;
  m.stages = planar.stages;
  m.stages[0].attitude = AttitudeSettings{{{0.0, 90.0 * kDeg}, {50.0, 90.0 * kDeg}}, {}};
  const StateRecord a = stage_ends(m).back();
  EXPECT_NEAR(a.altitude_m, reference.altitude_m, 1e-9 * reference.altitude_m);
  EXPECT_NEAR(a.speed_m_s, reference.speed_m_s, 1e-9 * reference.speed_m_s);
  EXPECT_NEAR(a.range_m, 0.0, 1e-6);
}

// Review finding: the rise's end was computed in launch time and brought back to stage time,
// (130 + 0.1) - 130 = 0.09999999999999432, 5.7e-15 s beside the tilt window's own cut at 0.1 s;
// dopri5 could not step across the sliver and the flight failed.
TEST(Regression, RiseEndBesideALaterTiltStartLeftASliverStep) {
  MissionSettings m = problem1(28.5, 90.0, 7.292116e-5);
  m.flight.model = FlightModel::rotating_earth;
  m.integrator.tolerance = 1e-10;
  m.stages[0].tilt.reset();
  m.stages[2].tilt = TiltSettings{-0.001, 0.1, 25.0};
  const FlightPlan plan = make_flight_plan(m, m.stages);
  EXPECT_EQ(plan.stages[2].model.vertical_until_s, 0.1) << "the tilt's own start, exactly";
  EXPECT_EQ(plan.stages[3].model.vertical_until_s, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(fly_model(plan, 0, 3, FlightStart{}, NoFlightObserver{}).termination, Termination::ok);
}

// Review finding: a pitch-over timed at the instant a tilt window opens was skipped in 3-D (the
// rise was ended first, and the pitch-over then found no rise to end), while the planar model,
// whose psi is pi/2 up to that instant, kicks there. At rotation 0 the two must agree.
TEST(Regression, PitchOverAtATiltStartWasSkippedIn3D) {
  MissionSettings planar =
      load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/missions/gravity-turn/classic.yaml");
  planar.integrator.tolerance = 1e-12;
  planar.integrator.output_step_s.reset();
  planar.launch.pitch_over = PitchOverSettings{std::nullopt, 20.0, 89.85 * kDeg};
  planar.stages[0].tilt = TiltSettings{-1e-6, 20.0, 10.0};
  const StateRecord b = stage_ends(planar).back();
  MissionSettings m = planar;
  m.flight.model = FlightModel::rotating_earth;
  m.environment.rotation_rate_rad_s = 0.0;
  LaunchSiteSettings site;
  site.azimuths_rad = {90.0 * kDeg};
  m.launch_site = site;
  const StateRecord a = stage_ends(m).back();
  EXPECT_NEAR(a.flight_path_angle_rad, b.flight_path_angle_rad, 1e-10);
  EXPECT_NEAR(a.speed_m_s, b.speed_m_s, 1e-9 * b.speed_m_s);
}

// Issue 23, item 6: the angle-of-attack panel of a 3-D gravity turn showed a +-0.2 deg sawtooth
// where the report's alpha is 0. The size is real: the thrust follows v_rel's part in the launch
// plane, and v_rel leaves the plane (Coriolis, the turning air), so the axis and the flow differ by
// that sideslip. The sign was noise: (b x v_rel) . p is 0 in exact arithmetic there, and its
// rounding flipped the reported alpha from row to row.
TEST(Regression, GravityTurnAlphaSignFlickeredWithTheSideslip) {
  MissionSettings m = load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/missions/gravity-turn/classic.yaml");
  m.flight.model = FlightModel::rotating_earth;
  LaunchSiteSettings site;
  site.latitude_rad = 28.5 * kDeg;
  site.longitude_rad = -80.6 * kDeg;
  site.azimuths_rad = {90.0 * kDeg};
  m.launch_site = site;
  m.expect.reset();
  const FlightPlan plan = make_flight_plan(m, m.stages);
  const Vec3 p = plan.frame.plane_normal;
  const Vec3 omega = earth_rate(m.environment);
  SolveObservers observers;
  std::size_t rows = 0, sideslipping = 0;
  double largest = 0.0;
  observers.on_trajectory = [&](const TrajectoryRow& row) {
    const Vec3 v_rel = row.state.velocity_m_s - cross(omega, row.state.position_m);
    const double out = dot(v_rel, p);
    const double sideslip = std::atan2(std::abs(out), norm(v_rel - out * p));
    if (row.state.altitude_m <= 130.0 + 1e-6) return;  // the vertical rise (b = u), to the pitch-over
    ++rows;
    sideslipping += sideslip > 1e-6;
    largest = std::max(largest, sideslip);
    EXPECT_GE(row.alpha_rad, 0.0) << "t = " << row.state.time_s;
    EXPECT_NEAR(row.alpha_rad, sideslip, 1e-12) << "t = " << row.state.time_s;
  };
  const Summary s = solve_mission(m, observers);
  ASSERT_EQ(s.termination, Termination::ok) << s.reason;
  EXPECT_GT(rows, 200u);
  EXPECT_GT(sideslipping, rows / 2) << "the flight must leave the plane, or the test shows nothing";
  std::printf("largest sideslip %.4f deg over %zu rows\n", largest / kDeg, rows);
}

// Issue 23, item 4: a ground impact's summary had no impact point, and `stages` was empty for the
// stages that had completed. Both models, both ways a flight fails: the final flight (no target)
// and a target's trial (Problem 1's own target, at the last stage).
TEST(Regression, GroundImpactSummaryHadNoImpactPoint) {
  constexpr double kLbf = 4.4482216152605;  // N
  for (const char* file : {"/missions/rotating-earth/cape-canaveral-due-east.yaml", "/missions/rally6/problem-1-dopri5.yaml"}) {
    for (const bool with_target : {false, true}) {
      SCOPED_TRACE(::testing::Message() << file << (with_target ? ", a trial" : ", the final flight"));
      MissionSettings m = load_mission_file(std::string(ASCENT_SOURCE_DIR) + file);
      const bool three_d = m.flight.model == FlightModel::rotating_earth;
      m.expect.reset();
      m.integrator.method = IntegratorMethod::dopri5;  // the report's mesh takes 500 s steps on a 5000 s coast
      if (!with_target) m.targets.clear();  // the file's own tilt, flown as the final flight
      m.stages[2].vacuum_thrust_n = 60000.0 * kLbf;  // 27 % of burn2's thrust: suborbital
      const Summary ok = solve_mission(m);  // the same stages with the last coast as written
      m.stages.back().duration_s = 5000.0;  // long enough to come down
      SolveObservers observers;
      std::optional<TrajectoryRow> last;
      observers.on_trajectory = [&](const TrajectoryRow& row) { last = row; };
      const Summary s = solve_mission(m, observers);
      ASSERT_EQ(s.termination, Termination::ground_impact) << s.reason;
      ASSERT_TRUE(s.impact);
      ASSERT_EQ(s.stages.size(), m.stages.size() - 1) << "every stage before the last completed";
      for (std::size_t i = 0; i < s.stages.size(); ++i) {
        EXPECT_EQ(s.stages[i].id, m.stages[i].id);
        EXPECT_EQ(s.stages[i].orbit.has_value(), three_d);
        // The final flight is the reference flight up to there; a trial flew its own tilt.
        if (!with_target) EXPECT_EQ(s.stages[i].end.speed_m_s, ok.stages.at(i).end.speed_m_s);
      }
      EXPECT_EQ(s.impact->time_s, *s.failed_time_s);
      if (!with_target) {  // the final flight's rows end at the impact
        ASSERT_TRUE(last);
        EXPECT_EQ(s.impact->time_s, last->state.time_s);
        EXPECT_NEAR(last->state.altitude_m, 0.0, 1e-3);
        EXPECT_EQ(s.impact->speed_m_s, last->state.speed_m_s);
        if (three_d) {
          EXPECT_EQ(s.impact->latitude_rad, last->state.latitude_rad);
          EXPECT_EQ(s.impact->longitude_rad, last->state.longitude_rad);
        } else {
          EXPECT_EQ(s.impact->range_m, last->state.range_m);
        }
      }
      const std::string json = summary_json(s, m);
      const std::size_t at = json.find("\"impact\": {\n    \"time_s\": ");
      ASSERT_NE(at, std::string::npos) << json;
      const std::string impact = json.substr(at, json.find('}', at) - at);
      EXPECT_EQ(impact.find("\"latitude_deg\"") != std::string::npos, three_d) << impact;
      EXPECT_EQ(impact.find("\"longitude_deg\"") != std::string::npos, three_d) << impact;
      EXPECT_EQ(impact.find("\"range_km\"") != std::string::npos, !three_d) << impact;
      EXPECT_NE(impact.find("\"speed_km_s\""), std::string::npos) << impact;
    }
  }
}

// Issue 23, item 3: a vertical flight reported i = 162.83 deg, raan 275.36 deg and argp 196.13 deg,
// the plane of an angular momentum of rounding. At rotation 0 the flight is radial by symmetry,
// whatever the latitude and azimuth, so every angle of the plane must be null.
TEST(Regression, VerticalFlightHadAnOrbitPlaneFromRounding) {
  MissionSettings m = problem1(28.5, 30.0, 0.0);
  m.flight.model = FlightModel::rotating_earth;
  for (StageSettings& stage : m.stages) stage.tilt.reset();
  m.stages.resize(1);
  m.targets.clear();
  const Summary s = solve_mission(m);
  ASSERT_EQ(s.termination, Termination::ok) << s.reason;
  ASSERT_EQ(s.injections.size(), 1u);
  const Injection& i = s.injections.front();
  EXPECT_NEAR(i.inertial_flight_path_angle_rad, M_PI / 2.0, 1e-9) << "a radial state";
  EXPECT_TRUE(std::isnan(i.inclination_rad)) << i.inclination_rad;
  EXPECT_TRUE(std::isnan(i.raan_rad)) << i.raan_rad;
  EXPECT_TRUE(std::isnan(i.argument_of_perigee_rad)) << i.argument_of_perigee_rad;
  EXPECT_TRUE(std::isnan(i.true_anomaly_rad)) << i.true_anomaly_rad;
  EXPECT_FALSE(std::isnan(i.eccentricity)) << "the orbit's size and shape stay";
}

}  // namespace
}  // namespace ascent
