// The accuracy study of the integrators on the report's Run 1 and Run 2
// (missions/rally6/problem-1.yaml, problem-2.yaml; study/integrator_study.h, the numbers
// `ascent study` prints into the README): the agreement of independent methods, the order of
// each, the cost of 1e-8, and steps never straddling a discontinuity.
//
// Where the reference values come from: no stored numbers. Two independent converged methods must
// agree with each other (dopri5 at 1e-10 and RK4 split at events with 64x the report's
// intervals), every error is measured against dopri5 at 1e-13 (which RK4 split at 256x meets to
// 1e-12), and the discontinuities are the mission's stage boundaries and tilt window edges and
// the flight's own event functions (flight/discontinuities.h).
//
// Why the tolerances are what they are (measured values in the README table, printed here too):
//  * agreement: the contract asks "about 1e-8 relative on the final state"; measured 1e-10 .. 1e-9
//    (solved final state, fixed-amplitude flight, converged amplitude): asserted 1e-8;
//  * split RK4 is fourth order: the observed order log2(e(N/2)/e(N)) of the fixed-amplitude
//    flight's error, from 4x to 64x (2x is still pre-asymptotic, 3.2), measured 3.75 .. 3.99:
//    asserted in [3.5, 4.5] (third order would be 3, fifth 5);
//  * plain RK4 is not: a tilt window edge falls inside a step for every mesh of the report's runs,
//    and Table 1's jumps (25, 45, 55 km) and the Mach 1.28 and 1.5 branch points wherever they
//    fall: its least-squares order over 1x .. 64x is measured 2.9 (Run 1) and 3.4 (Run 2), erratic
//    from mesh to mesh (2.8 .. 5.3): asserted below 3.5, and split more accurate than plain at
//    every mesh from 4x on (measured 7 .. 60 times);
//  * dopri5's global error follows its tolerance: fitted slope of log(error) on log(tolerance)
//    over 1e-8 .. 1e-12. Error-per-step control of a fifth-order pair gives a global error
//    ~ tol^(5/6), a slope of 0.83, about which the error scatters from tolerance to tolerance
//    (event landings, the accepted-step pattern): measured 0.90 (Run 1) and 0.75 (Run 2),
//    asserted in [0.6, 1.25]; and every error below 30 tolerances (measured at most 9);
//  * work: the cheapest dopri5 tolerance reaching 1e-8 (fixed amplitude) takes fewer RHS
//    evaluations than any RK4 mesh of the table that does (measured 936 against 18000, 786 against
//    9084), and at least one RK4 mesh does, so the comparison is never empty;
//  * straddling: a step [a, b] straddles a known time t_e when a < t_e - d and b > t_e + d, and a
//    state event when the event function's sign differs at a and b and the linearly interpolated
//    crossing lies inside by more than d; d = 1e-6 s, far above the 1e-12-relative bracket a
//    landed step ends in past its crossing and far below a step (0.01 .. 10 s). Zero for dopri5
//    (tolerances 1e-6, 1e-10, 1e-13) and split RK4 (1x, 8x, 64x); and, so the count can fail,
//    every tilt window edge and state crossing for the report's own mesh.
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "flight/discontinuities.h"
#include "flight/flight_plan.h"
#include "flight/fly.h"
#include "loader/load_mission.h"
#include "study/study_tables.h"
#include "least_squares.h"  // tests/support

namespace ascent {
namespace {

MissionSettings run_mission(const std::string& name) {
  return load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/missions/rally6/" + name);
}

const MissionStudy& study(int run) {
  static const MissionStudy run1 = run_mission_study(run_mission("problem-1.yaml"), "Run 1", 0);
  static const MissionStudy run2 = run_mission_study(run_mission("problem-2.yaml"), "Run 2", 0);
  return run == 1 ? run1 : run2;
}

const StudyRow& row(const MissionStudy& s, const std::string& label) {
  for (const StudyRow& r : s.rows)
    if (r.run.method.label == label) return r;
  throw std::logic_error("no study row " + label);
}

using ascent::testing::fitted_slope;

class Study : public ::testing::TestWithParam<int> {};

TEST_P(Study, AdaptiveAt1e10AgreesWithSplitRk4At64xTo1e8) {
  const MissionStudy& s = study(GetParam());
  const StudyRow& adaptive = row(s, "dopri5 1e-10");
  const StudyRow& split = row(s, "rk4 split x64");
  ASSERT_TRUE(adaptive.run.solved.ok()) << adaptive.run.solved.reason;
  ASSERT_TRUE(split.run.solved.ok()) << split.run.solved.reason;
  const double solved = final_state_error(*adaptive.run.solved.final, *split.run.solved.final);
  const double fixed = final_state_error(adaptive.flight.final, split.flight.final);
  const double amplitude = std::fabs(adaptive.run.target_values[0] / split.run.target_values[0] - 1.0);
  std::printf("[ Run %d: dopri5 1e-10 against rk4 split x64: final state %.1e, fixed-amplitude flight %.1e, "
              "amplitude %.1e ]\n",
              GetParam(), solved, fixed, amplitude);
  EXPECT_LE(solved, 1e-8);
  EXPECT_LE(fixed, 1e-8);
  EXPECT_LE(amplitude, 1e-8);
}

TEST_P(Study, SplitRk4IsFourthOrderPlainRk4IsNot) {
  const MissionStudy& s = study(GetParam());
  std::vector<double> log_n, log_plain;
  for (int factor = 1; factor <= 64; factor *= 2) {
    const StudyRow& plain = row(s, "rk4 x" + std::to_string(factor));
    const StudyRow& split = row(s, "rk4 split x" + std::to_string(factor));
    std::printf("[ Run %d x%d: plain %.2e (order %.2f), split %.2e (order %.2f) ]\n", GetParam(), factor,
                plain.fixed_error, plain.observed_order, split.fixed_error, split.observed_order);
    log_n.push_back(std::log(factor));
    log_plain.push_back(-std::log(plain.fixed_error));
    if (factor >= 4) {
      EXPECT_GE(split.observed_order, 3.5) << factor;
      EXPECT_LE(split.observed_order, 4.5) << factor;
      EXPECT_LT(split.fixed_error, plain.fixed_error) << factor;
    }
  }
  const double plain_order = fitted_slope(log_n, log_plain);
  std::printf("[ Run %d: plain RK4 fitted order over 1x..64x: %.2f ]\n", GetParam(), plain_order);
  EXPECT_LT(plain_order, 3.5);
}

TEST_P(Study, AdaptiveErrorFollowsTheTolerance) {
  const MissionStudy& s = study(GetParam());
  std::vector<double> log_tol, log_err;
  for (int e = 6; e <= 12; ++e) {
    const double tol = std::pow(10.0, -e);
    char label[32];
    std::snprintf(label, sizeof label, "dopri5 1e-%02d", e);
    const StudyRow& r = row(s, label);
    EXPECT_LE(r.fixed_error, 30.0 * tol) << label;
    if (e >= 8) {
      log_tol.push_back(std::log(tol));
      log_err.push_back(std::log(r.fixed_error));
    }
  }
  const double slope = fitted_slope(log_tol, log_err);
  std::printf("[ Run %d: dopri5 error against tolerance, fitted slope over 1e-8..1e-12: %.2f ]\n", GetParam(), slope);
  EXPECT_GE(slope, 0.6);
  EXPECT_LE(slope, 1.25);
}

bool is_rk4(const StudyMethod& m) { return m.integrator.method == IntegratorMethod::rk4; }
bool is_dopri5(const StudyMethod& m) { return m.integrator.method == IntegratorMethod::dopri5; }

TEST_P(Study, AdaptiveReaches1e8WithFewerEvaluationsThanAnyRk4Mesh) {
  const MissionStudy& s = study(GetParam());
  const StudyRow* adaptive = cheapest_within(s, 1e-8, is_dopri5);
  ASSERT_NE(adaptive, nullptr);
  int rk4_meshes_reaching = 0;
  for (const StudyRow& r : s.rows) {
    if (!is_rk4(r.run.method) || !(r.fixed_error <= 1e-8)) continue;
    ++rk4_meshes_reaching;
    std::printf("[ Run %d: %s reaches 1e-8 with %zu RHS evaluations; %s with %zu ]\n", GetParam(),
                r.run.method.label.c_str(), r.flight.outcome.counts.rhs_evaluations, adaptive->run.method.label.c_str(),
                adaptive->flight.outcome.counts.rhs_evaluations);
    EXPECT_LT(adaptive->flight.outcome.counts.rhs_evaluations, r.flight.outcome.counts.rhs_evaluations);
  }
  EXPECT_GE(rk4_meshes_reaching, 1);
}

// ---- no step straddles a discontinuity ----

struct Row {
  double time;
  State state;
};

std::vector<Row> rows_of(const MissionSettings& mission, const IntegratorSettings& integrator, int mesh_factor = 1) {
  MissionSettings m = mission;
  m.integrator = integrator;
  for (StageSettings& s : m.stages) s.intervals *= mesh_factor;
  std::vector<Row> rows;
  const FlightPlan plan = make_flight_plan(m, m.stages);
  fly_stages(plan, 0, m.stages.size() - 1, launch_state(),
             [&](std::size_t, double, double t, const State& x) { rows.push_back({t, x}); });
  return rows;
}

// The steps of a flight (consecutive rows: with dopri5 and split RK4 every accepted step ends on a
// row) that straddle a discontinuity: a stage boundary or tilt window edge strictly inside it by
// more than d, or a state event (Table 1 layer edge, Mach branch point: the flight's own event
// functions, flight/discontinuities.h) whose sign differs at its two ends with the crossing,
// interpolated linearly between them, inside by more than d. A step that lands on a crossing
// ends a hair past it (at the far end of a 1e-12 bracket), so its interpolated crossing is at its
// end, not inside.
int straddling_steps(const MissionSettings& m, const std::vector<Row>& rows, double d) {
  std::vector<double> known;
  double start = 0.0;
  for (const StageSettings& s : m.stages) {
    known.push_back(start);
    if (s.tilt) {
      known.push_back(start + s.tilt->start_s);
      known.push_back(start + s.tilt->start_s + s.tilt->duration_s);
    }
    start += s.duration_s;
  }
  const FlightPlan plan = make_flight_plan(m, m.stages);
  const FlightEventList<State> list = flight_events<State>(plan, false);
  if (m.environment.atmosphere == AtmosphereModel::rally6 && m.environment.aerodynamics == AerodynamicsModel::rally6) {
    EXPECT_EQ(list.events.size(), 9u + 3u + 2u);  // Table 1's nine edges, three Mach points, apex, impact
  } else {
    EXPECT_GT(list.events.size(), 2u);  // the models' edges, besides apex and impact
  }
  int n = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const double a = rows[k - 1].time, b = rows[k].time;
    if (!(b > a)) continue;  // a stage boundary, seen twice
    for (double te : known)
      if (a < te - d && b > te + d) ++n;
    for (const Event<State>& e : list.events) {
      const double ga = e.function(a, rows[k - 1].state), gb = e.function(b, rows[k].state);
      if (event_sign(ga) == 0 || event_sign(gb) == 0 || event_sign(ga) == event_sign(gb)) continue;
      const double crossing = a + (b - a) * ga / (ga - gb);
      if (crossing > a + d && crossing < b - d) ++n;
    }
  }
  return n;
}

TEST_P(Study, NoStepStraddlesADiscontinuity) {
  const MissionStudy& s = study(GetParam());
  const MissionSettings fixed =
      with_converged_values(run_mission(GetParam() == 1 ? "problem-1.yaml" : "problem-2.yaml"), s.reference.solved);
  const double d = 1e-6;
  IntegratorSettings split, report;
  split.split_at_events = true;
  for (double tol : {1e-6, 1e-10, 1e-13}) {
    IntegratorSettings adaptive;
    adaptive.method = IntegratorMethod::dopri5;
    adaptive.tolerance = tol;
    EXPECT_EQ(straddling_steps(fixed, rows_of(fixed, adaptive), d), 0) << tol;
  }
  for (int factor : {1, 8, 64}) EXPECT_EQ(straddling_steps(fixed, rows_of(fixed, split, factor), d), 0) << factor;
  // The report's mesh steps across every tilt window edge and every state event (so the count can
  // fail): Run 1 has 2 edges and 8 crossings on the way up, Run 2 4 edges and 8 crossings.
  const int on_report_mesh = straddling_steps(fixed, rows_of(fixed, report), d);
  std::printf("[ Run %d: steps of the report's mesh straddling a discontinuity: %d ]\n", GetParam(), on_report_mesh);
  EXPECT_GE(on_report_mesh, GetParam() == 1 ? 10 : 12);
}

// The same for the other models' discontinuities, on Run 1 flown with its first guess: US76's
// layer edges (missions/rally6/problem-1-us1976.yaml), and a table atmosphere and a table of
// aerodynamic coefficients, whose every row is a kink and whose last atmosphere row a jump to
// vacuum (rows made up for the test: an exponential atmosphere every 20 km to 120 km, five Mach
// rows). The tables are written to a scratch folder and named by absolute path with --set.
TEST(StudyOtherModels, NoStepStraddlesADiscontinuity) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("ascent-straddle-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream atmo(dir / "atmo.csv");
    atmo << "altitude_km,pressure_pa,density_kg_m3\n";
    for (int km = 0; km <= 120; km += 20) {
      atmo << km << "," << 101325.0 * std::exp(-km / 7.2) << "," << 1.225 * std::exp(-km / 7.5) << "\n";
    }
    std::ofstream aero(dir / "aero.csv");
    aero << "mach,cd0,cdl,lift_slope\n0,0.25,2,3\n0.8,0.3,2.5,3.5\n1.2,0.5,3,4\n2,0.4,2.5,3.5\n5,0.3,2,3\n";
  }
  const std::vector<MissionSettings> missions = {
      load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/missions/rally6/problem-1-us1976.yaml"),
      load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/missions/rally6/problem-1.yaml",
                        {{"environment.atmosphere", "{model: table, file: " + (dir / "atmo.csv").string() + "}"},
                         {"environment.aerodynamics", "{model: table, file: " + (dir / "aero.csv").string() + "}"}}),
  };
  std::filesystem::remove_all(dir);
  IntegratorSettings split, report;
  split.split_at_events = true;
  for (const MissionSettings& m : missions) {
    for (double tol : {1e-6, 1e-10}) {
      IntegratorSettings adaptive;
      adaptive.method = IntegratorMethod::dopri5;
      adaptive.tolerance = tol;
      EXPECT_EQ(straddling_steps(m, rows_of(m, adaptive), 1e-6), 0) << m.name << " dopri5 " << tol;
    }
    EXPECT_EQ(straddling_steps(m, rows_of(m, split), 1e-6), 0) << m.name << " split RK4";
    // So the count can fail: the report's mesh steps across some of these models' edges too.
    EXPECT_GT(straddling_steps(m, rows_of(m, report), 1e-6), 0) << m.name << " report's mesh";
  }
}

INSTANTIATE_TEST_SUITE_P(Runs, Study, ::testing::Values(1, 2), [](const auto& info) {
  return "Run" + std::to_string(info.param);
});

}  // namespace
}  // namespace ascent
