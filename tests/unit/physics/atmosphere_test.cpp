// Atmosphere, Eq. (14), (15) with Table 1 (rally6_atmosphere).
//
// Where the reference values come from:
//  * The literal values were computed by hand from Eq. (15) and Table 1 as printed in
//    /work/shared/reference/rally6-appendix-d.md, in 40-digit arithmetic (mpmath), and rounded to
//    17 significant digits:
//        dy = y - y0,  H = H0 + beta dy,  p = p0 (H0/H)^(1/beta),
//        rho = rho0 (H0/H)^((1+beta)/beta) / (1 + (-2/(R+y0)) dy),  c = sqrt(1.4 p / rho),
//    then 1 dyn/cm^2 = 0.1 Pa and 1 g/cm^3 = 1000 kg/m^3.
//    Example, y = 5 km (layer 1: y0 = 10, H0 = 6.4087, beta = -0.20378):
//        dy = -5, H = 6.4087 + 1.0189 = 7.4276, H0/H = 0.86282244601217082,
//        p = 2.614e5 * 0.862822...^(-4.90725) dyn/cm^2 = 53920.673785655769 Pa,
//        rho = 4.176e-4 * 0.862822...^(-3.90725) / (1 + 3.1308e-4*5) g/cm^3 = 0.74208275410513788 kg/m^3.
//    At a layer's own base (10, 55, 85 km) H = H0 and the values are exactly p0 and rho0.
//  * For points a micrometre or a metre off an edge, the test recomputes Eq. (15) with its own
//    code, written differently from src (log1p/exp instead of pow of the ratio), from its own copy
//    of Table 1.
//
// Tolerances: everything is one evaluation of Eq. (15) in double precision. pow(H0/H, 1/beta)
// amplifies the few-ulp rounding of H0/H by |1/beta| <= 565 (layer 6), i.e. <= ~3e-13 relative,
// so 1e-12 relative is the double-precision bound asked for. The jump sizes across an edge are
// differences of values that are themselves exact to 1e-12; where the test measures the jump at
// edge + 1 micrometre instead of at the edge itself, the offset's own effect (|dp/dy| * 1e-6 m,
// worked out beside each assertion) sets the tolerance.

#include <gtest/gtest.h>

#include <cmath>

#include "physics/atmosphere.h"

namespace {

using ascent::AtmosphereSample;
using ascent::rally6_atmosphere;

// Table 1 as the reference page gives it: y_f km, y0 km, rho0 g/cm^3, -2/(R+y0) 1/km, H0 km, beta,
// p0 dyn/cm^2.
struct Row {
  double top_km, base_km, rho0, curvature, h0, beta, p0;
};
constexpr Row kRows[] = {
    {10, 10, 4.176e-4, -3.1308e-4, 6.4087, -2.0378e-1, 2.614e5},
    {25, 10, 4.176e-4, -3.1308e-4, 6.4087, 2.0064e-3, 2.614e5},
    {45, 25, 4.048e-5, -3.1235e-4, 6.4388, 6.994e-2, 2.534e4},
    {55, 55, 5.650e-7, -3.1099e-4, 7.8707, 2.4469e-3, 4.283e2},
    {85, 85, 9.193e-9, -3.0945e-4, 5.7235, -7.2257e-2, 5.02},
    {90, 85, 9.193e-9, -3.0945e-4, 5.7235, 1.7711e-3, 5.02},
    {100, 90, 3.842e-9, -3.0921e-4, 5.7323, 6.1446e-2, 2.098},
    {120, 100, 6.642e-10, -3.0873e-4, 6.3487, 2.6826e-1, 4.005e-1},
    {140, 120, 3.613e-11, -3.0778e-4, 10.7986, 2.3350e-1, 4.324e-2},
};

struct PRho {
  double p_pa, rho_kg_m3;
};

// Eq. (15) for one row, independent of the layer search: ln(H0/H) = -log1p(beta dy / H0).
PRho layer_formula(const Row& row, double altitude_m) {
  const double dy = altitude_m / 1000.0 - row.base_km;
  const double ln_ratio = -std::log1p(row.beta * dy / row.h0);
  const double p_dyn = row.p0 * std::exp(ln_ratio / row.beta);
  const double rho_g = row.rho0 * std::exp(ln_ratio * (1.0 + row.beta) / row.beta) / (1.0 + row.curvature * dy);
  return {p_dyn / 10.0, rho_g * 1000.0};
}

constexpr double kRel = 1e-12;

void expect_rel(double got, double want, double rel, const char* what) {
  EXPECT_NEAR(got, want, rel * std::fabs(want)) << what;
}

struct HandValue {
  double altitude_m, p_pa, rho_kg_m3, c_m_s;
};

// mpmath, 40 digits, from the formulas in the file comment. The layer is the one whose
// y_f(i-1) < y <= y_f(i).
constexpr HandValue kHand[] = {
    {0.0, 101325.50917703377, 1.2243604495921387, 340.38371126162615},         // layer 1, dy = -10
    {-100.0, 102530.79190842205, 1.2359040038656895, 340.79938635206661},      // y <= 0: layer 1 too
    {5000.0, 53920.673785655769, 0.74208275410513788, 318.94478367412172},     // layer 1
    {11000.0, 22364.016094728075, 0.35727674402172249, 296.03055676351051},    // layer 2
    {20000.0, 5504.2765001631051, 0.087934526595502393, 296.02911302085469},   // layer 2, dy = 10
    {30000.0, 1189.5923456145922, 0.018052691349484167, 303.7330980131397},    // layer 3
    {50000.0, 80.882748485667132, 0.0010669820188150246, 325.77174778146967},  // layer 4, dy = -5
    {60000.0, 22.355673946325033, 0.00030879159112457208, 318.36489138900834}, // layer 5
    {87500.0, 0.32439870170991293, 5.9406356532058848e-6, 276.49489223657415}, // layer 6, dy = 2.5
    {95000.0, 0.089700482576353599, 1.5615086163094268e-6, 283.58889153960184},   // layer 7, dy = 5
    {110000.0, 0.010765055810360015, 1.2588965535509439e-7, 346.00082825455833},  // layer 8, dy = 10
    {130000.0, 0.0018697780204733645, 1.2885305761284116e-8, 450.72503247005465},  // layer 9
    // The edges themselves, each owned by the layer below it:
    {10000.0, 26140.0, 0.4176, 296.03057209831933},                            // layer 1 at its base
    {25000.0, 2530.3991650143277, 0.040425328408606575, 296.02729536456047},   // layer 2, dy = 15
    {45000.0, 152.43063951636942, 0.0020130267803914587, 325.59323846469122},  // layer 3, dy = 20
    {55000.0, 42.83, 0.000565, 325.77205777708834},                            // layer 4 at its base
    {85000.0, 0.502, 9.193e-6, 276.49497721418186},                            // layer 5 at its base
    {90000.0, 0.20970125180260482, 3.8402157076777962e-6, 276.49464178121457}, // layer 6, dy = 5
    {100000.0, 0.040003472722164053, 6.6369931367661649e-7, 290.48732058159907},  // layer 7, dy = 10
    {120000.0, 0.004082863917883832, 3.6926186353445532e-8, 393.44066173608692},  // layer 8, dy = 20
    {140000.0, 0.00092775569783183335, 5.4452015158665242e-9, 488.39797499270256},  // layer 9, dy = 20
};

TEST(PhysicsAtmosphere, HandValuesInsideLayersAndAtEdges) {
  for (const HandValue& h : kHand) {
    SCOPED_TRACE(h.altitude_m);
    const AtmosphereSample s = rally6_atmosphere(h.altitude_m);
    expect_rel(s.pressure_pa, h.p_pa, kRel, "pressure");
    expect_rel(s.density_kg_m3, h.rho_kg_m3, kRel, "density");
    expect_rel(s.speed_of_sound_m_s, h.c_m_s, kRel, "speed of sound");
  }
}

TEST(PhysicsAtmosphere, SpeedOfSoundIsSqrtOf1Point4POverRho) {
  // Eq. (14) on the sample's own p and rho; c at 10 km by hand: sqrt(1.4 * 26140 / 0.4176)
  // = sqrt(87634.0996169...) = 296.030572098 m/s.
  for (double y : {0.0, 5000.0, 10000.0, 33333.0, 72000.0, 139999.0}) {
    const AtmosphereSample s = rally6_atmosphere(y);
    expect_rel(s.speed_of_sound_m_s, std::sqrt(1.4 * s.pressure_pa / s.density_kg_m3), 1e-15, "c");
  }
  EXPECT_NEAR(rally6_atmosphere(10000.0).speed_of_sound_m_s, 296.030572098, 1e-9);
}

TEST(PhysicsAtmosphere, EachEdgeBelongsToTheLayerBelowAndTheNextLayerStartsJustAbove) {
  // Layer i covers y_f(i-1) < y <= y_f(i): at the edge the lower row's formula, a micrometre above
  // it the upper row's, a metre either side the respective rows.
  for (int i = 0; i + 1 < 9; ++i) {
    const Row& lower = kRows[i];
    const Row& upper = kRows[i + 1];
    const double edge_m = lower.top_km * 1000.0;
    SCOPED_TRACE(edge_m);
    for (double y : {edge_m - 1.0, edge_m}) {
      const PRho want = layer_formula(lower, y);
      const AtmosphereSample s = rally6_atmosphere(y);
      expect_rel(s.pressure_pa, want.p_pa, kRel, "p at/below edge: lower layer");
      expect_rel(s.density_kg_m3, want.rho_kg_m3, kRel, "rho at/below edge: lower layer");
    }
    for (double y : {edge_m + 1e-6, edge_m + 1.0}) {
      const PRho want = layer_formula(upper, y);
      const AtmosphereSample s = rally6_atmosphere(y);
      expect_rel(s.pressure_pa, want.p_pa, kRel, "p above edge: upper layer");
      expect_rel(s.density_kg_m3, want.rho_kg_m3, kRel, "rho above edge: upper layer");
    }
    // A metre above the edge the two rows differ measurably even where they share y0 (10, 85 km):
    // ln p differs in second order, (beta_l - beta_u) u^2 / 2 with u = 1 m / H0, i.e. 2.4e-9 at
    // 10 km and 1.1e-9 at 85 km; so the assertions above do tell the layers apart.
    const PRho wrong = layer_formula(lower, edge_m + 1.0);
    EXPECT_GT(std::fabs(rally6_atmosphere(edge_m + 1.0).pressure_pa / wrong.p_pa - 1.0), 1e-10);
  }
}

TEST(PhysicsAtmosphere, JumpAt25KmWhereTable1ChangesY0) {
  // Layer 2 (y0 = 10) at 25 km gives 2530.3991650143277 Pa, 0.040425328408606575 kg/m^3 (hand,
  // above); layer 3 at its base 25 km gives p0 = 2534 Pa, rho0 = 0.04048 kg/m^3. The jump is
  //   dp = 2534 - 2530.3991650143277 = 3.6008349856723 Pa (+0.142 %),
  //   drho = 0.04048 - 0.040425328408606575 = 5.4671591393425e-5 kg/m^3 (+0.135 %).
  // Measured at 25 km + 1 micrometre: layer 3 there is lower than at its base by
  // p/H0 * 1e-9 km = 2534/6.4388 * 1e-9 = 3.9e-7 Pa, and rho by ~ rho (1+beta)/(beta H0) 1e-9
  // = 9.6e-11 kg/m^3; the tolerances are a little over those.
  const AtmosphereSample at = rally6_atmosphere(25000.0);
  const AtmosphereSample above = rally6_atmosphere(25000.0 + 1e-6);
  EXPECT_NEAR(above.pressure_pa - at.pressure_pa, 3.6008349856723, 5e-7);
  EXPECT_NEAR(above.density_kg_m3 - at.density_kg_m3, 5.4671591393425e-5, 2e-10);
  // And the other edges where the rows' y0 differ jump too, by the hand values
  // (upper(edge) / lower(edge) - 1 in p, mpmath): 45 km +0.305 %, 55 km -0.158 %, 90 km +0.0471 %,
  // 100 km +0.116 %, 120 km +5.91 %; at 10 and 85 km the rows share y0 and p, rho are continuous.
  struct Jump {
    double edge_m, rel_p;
  };
  for (const Jump& j : {Jump{45000, 0.00304784777184}, Jump{55000, -0.00157800970942},
                        Jump{90000, 0.000470899417845}, Jump{100000, 0.00116308096947},
                        Jump{120000, 0.0590605239278}}) {
    const double rel = rally6_atmosphere(j.edge_m + 1e-6).pressure_pa / rally6_atmosphere(j.edge_m).pressure_pa - 1.0;
    // 12 digits quoted; the micrometre offset moves the ratio by < 1e-9 km / H0 = 1.8e-10.
    EXPECT_NEAR(rel, j.rel_p, 5e-10) << j.edge_m;
  }
  for (double edge_m : {10000.0, 85000.0}) {
    const double rel = rally6_atmosphere(edge_m + 1e-6).pressure_pa / rally6_atmosphere(edge_m).pressure_pa - 1.0;
    EXPECT_NEAR(rel, 0.0, 1e-9) << edge_m;  // only the micrometre's own slope, 1e-9 km / H0 = 1.7e-10
  }
}

TEST(PhysicsAtmosphere, VacuumAbove140Km) {
  for (double y : {140000.0 + 1e-6, 140001.0, 200000.0, 1.0e7}) {
    SCOPED_TRACE(y);
    const AtmosphereSample s = rally6_atmosphere(y);
    EXPECT_EQ(s.pressure_pa, 0.0);
    EXPECT_EQ(s.density_kg_m3, 0.0);
    EXPECT_TRUE(std::isnan(s.speed_of_sound_m_s));
  }
  // 140 km itself is still layer 9 (hand value above), not vacuum.
  EXPECT_GT(rally6_atmosphere(140000.0).density_kg_m3, 0.0);
}

TEST(PhysicsAtmosphere, ModelSwitch) {
  ascent::EnvironmentSettings vacuum, rally6;
  vacuum.atmosphere = ascent::AtmosphereModel::vacuum;
  const AtmosphereSample vac = ascent::atmosphere(vacuum, 0.0);
  EXPECT_EQ(vac.pressure_pa, 0.0);
  EXPECT_EQ(vac.density_kg_m3, 0.0);
  EXPECT_TRUE(std::isnan(vac.speed_of_sound_m_s));
  const AtmosphereSample std6 = ascent::atmosphere(rally6, 5000.0);
  EXPECT_EQ(std6.pressure_pa, rally6_atmosphere(5000.0).pressure_pa);
  EXPECT_EQ(std6.density_kg_m3, rally6_atmosphere(5000.0).density_kg_m3);
}

}  // namespace
