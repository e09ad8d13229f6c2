// The mission as plain data: what the loader produces and everything downstream consumes.
// Everything is SI (kg, m, s, N, rad, Pa); names carry the unit. Nothing here knows YAML.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "settings/guidance_settings.h"
#include "settings/model_settings.h"
#include "settings/vehicle_settings.h"

namespace ascent {

// Eq. (18): alpha(t) = C (t - t0) [1 - (t - t0)/td] for t0 < t <= t0 + td, else 0.
struct TiltSettings {
  double amplitude_rad_s = 0.0;  // C
  double start_s = 0.0;          // t0, counted from the start of its own stage of motion
  double duration_s = 0.0;       // td
};

// One node of an attitude table: an angle at a time of its stage (stage time, s).
struct AttitudeNode {
  double time_s = 0.0;
  double angle_rad = 0.0;
};

// The 3-D model's steering by tables (`attitude:`, instead of `tilt`): the body axis's
// elevation theta above the local horizontal (pitch) and the azimuth beta of its horizontal part
// (heading), each linear in stage time between nodes and constant outside them. Node times are
// at least two, strictly increasing, >= 0; nodes past the stage's end are allowed and unused.
struct AttitudeSettings {
  std::vector<AttitudeNode> pitch;
  std::vector<AttitudeNode> heading;  // empty: the launch azimuth throughout
  // The node times are fractions (0 to 1) of the stage's duration: the program keeps its shape
  // when the duration varies (an optimised burn). The flight's model multiplies them out
  // (physics/forces.cpp); the settings keep them as written.
  bool stretch = false;
};

// One stage of motion (a burn or a coast), as the listing's per-stage arrays hold it.
struct StageSettings {
  std::string id;
  double duration_s = 0.0;        // TBD
  double initial_mass_kg = 0.0;   // SMZ: mass when this stage of motion begins
  double mass_flow_kg_s = 0.0;    // SMD; 0 for a coast
  double vacuum_thrust_n = 0.0;   // TH; 0 for a coast
  double thrust_ratio = 1.0;      // VSLR, x of Eq. (5): vacuum / sea-level thrust
  double diameter_m = 0.0;        // DI; reference area S = pi d^2 / 4
  int intervals = 1;              // NI: RK4 steps in this stage
  std::optional<TiltSettings> tilt;  // absent: alpha = 0 (gravity turn)
  std::optional<AttitudeSettings> attitude;  // rotating_earth only; never with `tilt`
  // What is flown differs from what is stated (contract, "Closed-loop guidance"): the flown thrust
  // and mass flow are thrust_scale times the stated (Isp unchanged), the flown thrust isp_scale
  // times more at the same flow. Only the flight sees them; guidance knows the stated stage.
  double thrust_scale = 1.0;
  double isp_scale = 1.0;
  // The vehicle stage's scales, which the vehicle form's derivation writes (not keys of a stage of
  // motion): the flown values are the stated times both.
  double vehicle_thrust_scale = 1.0;
  double vehicle_isp_scale = 1.0;
};

// One row of environment.wind's table: at this geometric altitude, a horizontal wind of this
// speed blowing FROM this azimuth (from north through east: the meteorological convention).
struct WindRow {
  double altitude_m = 0.0;
  double speed_m_s = 0.0;
  double from_azimuth_rad = 0.0;
};

// environment.wind (3-D only): rows strictly increasing in altitude, at least one; speed and
// azimuth each linear in altitude between rows (angles as written, no wrapping, as the attitude
// tables), the first row's values below it and no wind above the last (physics/wind.h).
struct WindSettings {
  std::vector<WindRow> rows;
};

enum class AtmosphereModel { rally6, vacuum, us1976, exponential, table };
enum class AerodynamicsModel { rally6, none, constant, table };

struct EnvironmentSettings {
  double gravitational_parameter_m3_s2 = 3.986012e14;  // K of Eq. (1), (2)
  double earth_radius_m = 6378145.0;                   // R
  double sea_level_pressure_pa = 101325.0;             // p(0) of Eq. (6)
  double rotation_rate_rad_s = 7.292116e-5;            // omega_E: Eq. (25)-(26), and the 3-D model's Earth
  double j2 = 0.0;                                     // the 3-D model's oblateness term; 0: a spherical field
  AtmosphereModel atmosphere = AtmosphereModel::rally6;
  AerodynamicsModel aerodynamics = AerodynamicsModel::rally6;
  // The parameters of the model chosen (the others stay empty). Tables are shared, not copied:
  // a plan copies the environment for every trial flight.
  ExponentialAtmosphereSettings exponential_atmosphere;             // AtmosphereModel::exponential
  std::shared_ptr<const AtmosphereTableSettings> atmosphere_table;  // AtmosphereModel::table
  std::string atmosphere_table_file;                                // its file, as the loader found it
  ConstantAerodynamicsSettings constant_aerodynamics;               // AerodynamicsModel::constant
  std::shared_ptr<const AerodynamicsTableSettings> aerodynamics_table;  // AerodynamicsModel::table
  std::string aerodynamics_table_file;
  // Dispersions (the contract's "Dispersions and Monte Carlo statistics"): the density of every
  // atmosphere model is multiplied by density_scale (p and c unchanged); the wind table's speed
  // by wind_scale. Both are number paths, so a sweep disperses them. No wind: none is flown.
  double density_scale = 1.0;
  std::shared_ptr<const WindSettings> wind;  // shared, as the tables above: absent, no wind
  double wind_scale = 1.0;
};

enum class IntegratorMethod { rk4, dopri5 };

struct IntegratorSettings {
  IntegratorMethod method = IntegratorMethod::rk4;
  // rk4: end steps on every discontinuity of the right-hand side (tilt window edges exactly;
  // atmosphere layer edges and Mach branch points located as events). dopri5 always does.
  bool split_at_events = false;
  double tolerance = 1e-10;  // dopri5: relative and absolute, in each state component's SI unit
  std::optional<double> output_step_s;  // dopri5: rows every output_step from launch; absent: every step
  // dopri5: the most trial steps one stage of motion may take, plus max_steps_per_breakpoint for
  // each known time inside it (tilt edges, attitude nodes); beyond it the flight fails
  // integration_failed (flight/fly_with_events.h). Not a mission key: the contract's largest
  // valid stage is 10^6 RK4 steps, and dopri5 gets as many; the fuzzer lowers it.
  std::size_t max_steps_per_stage = 1000000;
  std::size_t max_steps_per_breakpoint = 100;
};

// The classic gravity-turn start: a vertical rise (psi = pi/2 exactly), then, at a given altitude
// or time from launch, the flight-path angle is set once; after that alpha = 0 flies the turn.
struct PitchOverSettings {
  std::optional<double> altitude_m;  // exactly one of altitude and time
  std::optional<double> time_s;      // from launch
  double flight_path_angle_rad = 0.0;
};

// Which equations fly the mission: the report's planar Eq. (16)-(20) over a stationary Earth, or
// a point mass in three dimensions (ECI position and velocity) over a rotating spherical Earth.
enum class FlightModel { planar, rotating_earth };

struct FlightSettings {
  FlightModel model = FlightModel::planar;
};

struct LaunchSettings {
  std::optional<PitchOverSettings> pitch_over;  // absent: the report's launch (psi stays pi/2 until a tilt)
};

// A numeric field of a stage of motion that a target may vary.
enum class StageField {
  duration,
  initial_mass,
  mass_flow,
  vacuum_thrust,
  thrust_ratio,
  diameter,
  tilt_amplitude,
  tilt_start,
  tilt_duration,
  attitude_pitch,    // node `node` of the pitch table, its angle
  attitude_heading,  // node `node` of the heading table, its angle
  thrust_scale,
  isp_scale,
};

struct StageParameter {
  std::size_t stage_index = 0;
  StageField field = StageField::tilt_amplitude;
  std::size_t node = 0;  // attitude fields: the node's index from 0 (paths count from 1)
};

// What a target's goal constrains: a component of the state at the end of its `at` stage.
// The first four and `mass` read the state; the inertial and orbit goals read the flown inertial
// state (rotating_earth) or the post-hoc injection of `launch_site` (planar); the last six exist
// in the 3-D model only.
enum class GoalKind {
  flight_path_angle,
  altitude,
  speed,
  range,
  inertial_speed,
  inertial_flight_path_angle,
  semi_major_axis,
  eccentricity,
  inclination,
  perigee_altitude,
  apogee_altitude,
  mass,
  raan,
  argument_of_perigee,
  latitude,
  longitude,
  heading,
  crossrange,
};

// A stage value a target adjusts.
struct TargetVariable {
  std::string path;          // as written, e.g. "burn1.tilt.amplitude"
  StageParameter parameter;  // resolved by the loader
  double start = 0.0;        // SI, of the value's kind: the first guess (secant) or the start (Newton)
  double tolerance = 2e-6;   // EPS: converged when the step in this value is below it, SI
};

// A goal: a component of the state at the end of the target's `at` stage.
struct TargetGoal {
  GoalKind kind = GoalKind::flight_path_angle;
  double value = 0.0;      // SI (rad, m, m/s)
  double tolerance = 1e-6; // goal_tolerance, SI: the goal must then hold this well; default by
                           // the goal's kind: 1e-6 rad, 1 m, 1e-3 m/s
  std::string written_unit;  // the unit the mission wrote `value` in ("deg"); empty for a bare number
};

// How a target is solved: the report's secant method on one value from two guesses (`vary` a
// path), or Newton's method on n values for n goals (`vary` a list of paths, from `start`).
enum class TargetMethod { secant, newton };

struct TargetSettings {
  TargetMethod method = TargetMethod::secant;
  std::vector<TargetVariable> vary;  // secant: exactly one; newton: one or more
  double second_guess = 0.0;         // secant only: the second trial value, SI
  std::size_t at_stage_index = 0;    // the goals hold at the END of this stage
  std::vector<TargetGoal> goals;     // as many as `vary`, in the field table's goal order
  int max_iterations = 50;           // secant updates after the two guesses, or Newton updates
};

// `optimize`: the largest (or smallest) objective over bounded values, the constraints met. The
// flights inside are a target's trials (solve/trial.h): every value written through set_values().
enum class ObjectiveKind {
  final_mass,  // the mass at the end of the last stage
  final_time,  // the time from launch at the end of the last stage
  payload,     // the vehicle form's `vehicle.payload` (one of the variables)
  goal,        // a goal quantity at the end of a stage
};

struct OptimizeObjective {
  bool maximize = true;               // `maximize:`; false for `minimize:`
  ObjectiveKind kind = ObjectiveKind::final_mass;
  GoalKind goal = GoalKind::mass;     // ObjectiveKind::goal
  std::size_t at_stage_index = 0;     // ObjectiveKind::goal: at the end of this stage (`at`)
};

// A decision variable: any number of the mission by its path (loader/number_paths.h), within
// [min, max] (SI, of the path's kind), from `start`.
struct OptimizeVariable {
  std::string path;  // as written: "burn1.attitude.pitch.2", "vehicle.payload", "launch_site.azimuth"
  double start = 0.0;
  double min = 0.0;
  double max = 0.0;
};

// Flight maxima a path constraint bounds, over the final flight's rows as `events` reports them.
enum class FlightLimit { max_dynamic_pressure, max_acceleration };

struct OptimizeConstraint {
  enum class Form {
    equal,    // goal at the end of `at` == value, within tolerance
    bounded,  // min <= goal at the end of `at` <= max (either may be absent)
    limit,    // the flight's maximum of `limit` <= value
  };
  Form form = Form::equal;
  GoalKind goal = GoalKind::altitude;  // equal, bounded
  std::size_t at_stage_index = 0;      // equal, bounded
  FlightLimit limit = FlightLimit::max_dynamic_pressure;  // limit
  double value = 0.0;                  // equal: the goal value; limit: the largest allowed (Pa, m/s^2)
  std::optional<double> min;           // bounded
  std::optional<double> max;
  // How far outside the constraint the result may lie, SI: default the goal's default
  // goal_tolerance (1e-6 rad, 1 m, 1e-3 m/s, ...), or for a limit 1e-6 of the limit.
  double tolerance = 0.0;
};

enum class OptimizeMethod { slsqp, ipopt };

struct OptimizeSettings {
  OptimizeObjective objective;
  std::vector<OptimizeVariable> vary;           // one or more
  std::vector<OptimizeConstraint> constraints;  // zero or more, in the file's order
  OptimizeMethod method = OptimizeMethod::slsqp;
  double tolerance = 1e-9;    // relative on the objective
  int max_evaluations = 20000;  // flights, the finite differences' included
};

// Where Eq. (25)-(26) take the launch: the summary's `injection` and injection-table.csv.
enum class AzimuthForm { value, list, range };
struct LaunchSiteSettings {
  double latitude_rad = 0.0;              // L0, geocentric
  double longitude_rad = 0.0;             // the pad's (rotating_earth); Earth-fixed, east positive
  std::vector<double> azimuths_rad;       // a0 from north through east, in order; the first is
                                          // the summary's `injection`
  AzimuthForm azimuth_form = AzimuthForm::value;  // how `azimuth` was written (a range expanded)
  double azimuth_from_rad = 0.0;          // the range, when azimuth_form is range
  double azimuth_to_rad = 0.0;
  double azimuth_step_rad = 0.0;
  std::size_t rotation_stage_index = 0;   // y1 is the altitude at the end of this stage (planar only)
};

// One expected number: passes when |got - value| <= tolerance or <= rel_tolerance * |value|.
struct ExpectedValue {
  double value = 0.0;
  std::optional<double> tolerance;      // SI, same kind as value
  std::optional<double> rel_tolerance;  // dimensionless
};

// Any subset of the state at a point; each present value is compared.
struct ExpectedState {
  std::optional<ExpectedValue> time;
  std::optional<ExpectedValue> speed;
  std::optional<ExpectedValue> flight_path_angle;
  std::optional<ExpectedValue> altitude;
  std::optional<ExpectedValue> range;
  std::optional<ExpectedValue> mass;
  // The 3-D model's (undefined, so never passing, in the planar one).
  std::optional<ExpectedValue> latitude;
  std::optional<ExpectedValue> longitude;
  std::optional<ExpectedValue> heading;
  std::optional<ExpectedValue> crossrange;
  std::optional<ExpectedValue> inertial_speed;
};

struct ExpectedStageState {
  std::size_t stage_index = 0;
  ExpectedState state;
};

// What `expect.injection` checks: the summary's `injection` (the first launch azimuth).
struct ExpectedInjection {
  std::optional<ExpectedValue> inertial_speed;
  std::optional<ExpectedValue> inertial_flight_path_angle;
  std::optional<ExpectedValue> inertial_azimuth;
  std::optional<ExpectedValue> inclination;
  std::optional<ExpectedValue> semi_major_axis;
  std::optional<ExpectedValue> eccentricity;
  std::optional<ExpectedValue> perigee_altitude;
  std::optional<ExpectedValue> apogee_altitude;
  std::optional<ExpectedValue> period;
  std::optional<ExpectedValue> raan;  // these three: the 3-D model's
  std::optional<ExpectedValue> argument_of_perigee;
  std::optional<ExpectedValue> true_anomaly;
  std::optional<std::string> orbit;  // closed, suborbital or escape
};

// A target's expected converged value(s): one per `vary` path, in its order.
struct ExpectedTarget {
  std::vector<ExpectedValue> values;
};

struct ExpectSettings {
  std::vector<ExpectedTarget> targets;  // targets[i] belongs to mission targets[i]
  std::optional<ExpectedState> final;
  std::vector<ExpectedStageState> stages;
  std::optional<ExpectedInjection> injection;
  bool expect_failure = false;         // `status: failed`
  std::string reason_substring;        // with expect_failure: the reason must contain it
  std::optional<ExpectedValue> capability;  // the payload capability, kg
};

struct MissionSettings {
  std::string source;  // the file it came from ("-" or "<stdin>" for standard input)
  std::string name;
  std::string description;
  FlightSettings flight;
  EnvironmentSettings environment;
  IntegratorSettings integrator;
  LaunchSettings launch;
  std::vector<StageSettings> stages;
  std::vector<TargetSettings> targets;
  std::optional<LaunchSiteSettings> launch_site;
  std::optional<ExpectSettings> expect;
  // The vehicle form: `stages` were derived from it (vehicle/derive_stages.h); after changing it,
  // write it through set_values() (solve/set_values.h), which derives them again.
  std::optional<VehicleSettings> vehicle;
  std::optional<CapabilitySettings> capability;  // solve for the largest payload instead
  std::optional<OptimizeSettings> optimize;      // optimise instead (never with targets)
  std::optional<GuidanceSettings> guidance;      // closed-loop guidance of the upper burns (3-D only)
};

}  // namespace ascent
