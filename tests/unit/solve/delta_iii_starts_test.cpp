// Issue 22's done-when: Betts' Delta III (missions/benchmarks/delta-iii.yaml) from the shipped
// start and from five perturbed ones reaches the published optimum within 0.01 % with the default
// flight budget, with SLSQP and with IPOPT. Reference: Betts, Practical Methods for Optimal Control
// Using Nonlinear Programming, 2nd ed., section 6.15: 7529.712 kg. The tolerance is the issue's
// 0.01 % (0.75 kg); this program's optimum lies 0.125 kg below Betts' (its steering is node tables,
// not a free control), inside it. Before the feasibility phase, two of these starts ended
// infeasible after 20000 flights and IPOPT failed from all of them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <string>

#include "loader/load_mission.h"
#include "solve/solve_mission.h"

namespace ascent {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kBetts_kg = 7529.712;

bool has(const std::string& path, const char* part) { return path.find(part) != std::string::npos; }

// Each start: a change of the vary list's start values (SI), kept within each variable's bounds.
using Perturbation = std::function<void(OptimizeVariable&)>;

void expect_betts_from(const char* name, const Perturbation& perturb) {
  for (OptimizeMethod method : {OptimizeMethod::slsqp, OptimizeMethod::ipopt}) {
    MissionSettings m = load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/missions/benchmarks/delta-iii.yaml");
    m.expect.reset();
    m.optimize->method = method;
    for (OptimizeVariable& v : m.optimize->vary) {
      perturb(v);
      v.start = std::fmin(std::fmax(v.start, v.min), v.max);
    }
    SolveObservers observers;
    observers.gradient_jobs = 2;
    const Summary s = solve_mission(m, observers);
    const char* solver = method == OptimizeMethod::ipopt ? "ipopt" : "slsqp";
    ASSERT_TRUE(s.ok()) << name << " " << solver << ": " << s.reason;
    EXPECT_EQ(s.optimization->status, "optimal") << name << " " << solver;
    EXPECT_NEAR(s.optimization->objective_value, kBetts_kg, 1e-4 * kBetts_kg) << name << " " << solver;
    EXPECT_LE(s.optimization->evaluations, 20000) << name << " " << solver;
  }
}

TEST(DeltaIiiStarts, TheShippedStart) {
  expect_betts_from("shipped", [](OptimizeVariable&) {});
}

TEST(DeltaIiiStarts, EveryPitchFiveDegreesLower) {
  expect_betts_from("pitch -5 deg", [](OptimizeVariable& v) {
    if (has(v.path, "pitch")) v.start -= 5.0 * kDeg;
  });
}

TEST(DeltaIiiStarts, EveryPitchFiveDegreesHigher) {
  expect_betts_from("pitch +5 deg", [](OptimizeVariable& v) {
    if (has(v.path, "pitch")) v.start += 5.0 * kDeg;
  });
}

TEST(DeltaIiiStarts, EveryAngleWithinFiveDegreesAtRandom) {
  // std::mt19937's output is fixed by the standard (a distribution's is not): mapped by hand.
  std::mt19937 engine(22);
  expect_betts_from("random +-5 deg", [&engine](OptimizeVariable& v) {
    if (has(v.path, "attitude")) v.start += (static_cast<double>(engine()) / 4294967296.0 * 10.0 - 5.0) * kDeg;
  });
}

TEST(DeltaIiiStarts, EveryHeading100Degrees) {
  expect_betts_from("heading 100 deg", [](OptimizeVariable& v) {
    if (has(v.path, "heading")) v.start = 100.0 * kDeg;
  });
}

TEST(DeltaIiiStarts, A500SecondUpperBurnAtHeading80Degrees) {
  expect_betts_from("500 s at heading 80 deg", [](OptimizeVariable& v) {
    if (has(v.path, "heading")) v.start = 80.0 * kDeg;
    if (has(v.path, "duration")) v.start = 500.0;
  });
}

}  // namespace
}  // namespace ascent
