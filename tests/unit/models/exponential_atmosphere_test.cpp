// Exponential atmosphere (exponential_profile): rho = rho0 e^(-h/H), p = p_sl e^(-h/H),
// c = sqrt(1.4 p / rho), from the interface contract (/work/shared/spec/interface.md, "More
// models"), with the contract's example {density: 1.225 kg/m^3, scale_height: 7.5 km} and the
// default sea-level pressure 101325 Pa.
//
// Reference values, computed in 40-digit decimal arithmetic (Python's decimal module): at h = H,
// e^-1 = 0.36787944117144233, so rho = 1.225 e^-1 = 0.45065231543501684 kg/m^3 and
// p = 101325 e^-1 = 37275.384376696393 Pa; c = sqrt(1.4 * 101325 / 1.225) = sqrt(115800) =
// 340.29399054347110 m/s at every altitude; T = p / (rho R_air) with R_air = R*/M0 = 8314.32 /
// 28.9644 = 287.05307204706467 J/(kg K): 101325 / (1.225 * 287.05307...) = 288.14980144411776 K.
// Tolerances: one exp and a product: 1e-15 relative (a couple of ulp) for rho and p; c and T are
// one division and a sqrt: 1e-15.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "physics/atmosphere.h"
#include "physics/exponential_atmosphere.h"

namespace {

using ascent::ExponentialAtmosphereSettings;
using ascent::exponential_profile;

const ExponentialAtmosphereSettings kModel{1.225, 7500.0};
constexpr double kSeaLevel = 101325.0;

TEST(ExponentialAtmosphereTest, SeaLevelIsTheParameters) {
  const auto p = exponential_profile(kModel, kSeaLevel, 0.0);
  EXPECT_EQ(p.density_kg_m3, 1.225);
  EXPECT_EQ(p.pressure_pa, kSeaLevel);
}

TEST(ExponentialAtmosphereTest, OneScaleHeightUp) {
  const auto p = exponential_profile(kModel, kSeaLevel, 7500.0);
  EXPECT_NEAR(p.density_kg_m3, 0.45065231543501684, 1e-15 * 0.45);
  EXPECT_NEAR(p.pressure_pa, 37275.384376696393, 1e-15 * 37275.0);
}

TEST(ExponentialAtmosphereTest, IsothermalConstantSoundSpeedAndTemperature) {
  const double c = std::sqrt(1.4 * 101325.0 / 1.225);
  const double t = 101325.0 / (1.225 * ascent::kAirGasConstant);
  EXPECT_NEAR(c, 340.29399054347110, 1e-15 * c);
  EXPECT_NEAR(t, 288.14980144411776, 1e-15 * t);
  for (double h : {-2000.0, 0.0, 1234.5, 30000.0, 150000.0}) {
    const auto p = exponential_profile(kModel, kSeaLevel, h);
    EXPECT_NEAR(p.speed_of_sound_m_s, c, 1e-15 * c) << h;
    EXPECT_NEAR(p.temperature_k, t, 1e-15 * t) << h;
    // And c really is sqrt(1.4 p / rho) of the returned p and rho.
    EXPECT_NEAR(p.speed_of_sound_m_s, std::sqrt(1.4 * p.pressure_pa / p.density_kg_m3), 1e-13 * c) << h;
  }
}

TEST(ExponentialAtmosphereTest, PressureFollowsTheEnvironmentsSeaLevelPressure) {
  // Eq. (6) divides by sea_level_pressure: the model's p(0) is that same number, so p/p(0) is
  // e^(-h/H) whatever it is set to.
  const auto p = exponential_profile(kModel, 90000.0, 15000.0);
  EXPECT_NEAR(p.pressure_pa / 90000.0, std::exp(-2.0), 1e-15);
  EXPECT_NEAR(p.density_kg_m3 / 1.225, std::exp(-2.0), 1e-15);
}

TEST(ExponentialAtmosphereTest, BelowSeaLevelGrowsAndFarAboveIsVacuum) {
  EXPECT_NEAR(exponential_profile(kModel, kSeaLevel, -7500.0).density_kg_m3, 1.225 * std::exp(1.0), 1e-14);
  const auto far = exponential_profile(kModel, kSeaLevel, 7500.0 * 800.0);  // e^-800 underflows
  EXPECT_EQ(far.density_kg_m3, 0.0);
  EXPECT_EQ(far.pressure_pa, 0.0);
  EXPECT_TRUE(std::isnan(far.speed_of_sound_m_s));
}

TEST(ExponentialAtmosphereTest, SampleMatchesProfile) {
  const auto p = exponential_profile(kModel, kSeaLevel, 4321.0);
  const ascent::AtmosphereSample s = ascent::exponential_atmosphere(kModel, kSeaLevel, 4321.0);
  EXPECT_EQ(s.pressure_pa, p.pressure_pa);
  EXPECT_EQ(s.density_kg_m3, p.density_kg_m3);
  EXPECT_EQ(s.speed_of_sound_m_s, p.speed_of_sound_m_s);
}

TEST(ExponentialAtmosphereTest, ValidationNamesTheField) {
  EXPECT_NO_THROW(ascent::validate(kModel));
  try {
    ascent::validate(ExponentialAtmosphereSettings{0.0, 7500.0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("density"), std::string::npos);
  }
  try {
    ascent::validate(ExponentialAtmosphereSettings{1.2, -1.0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("scale_height"), std::string::npos);
  }
  EXPECT_THROW(ascent::validate(ExponentialAtmosphereSettings{1.2, std::nan("")}), std::invalid_argument);
  EXPECT_THROW(ascent::validate(kModel, 0.0), std::invalid_argument);
}

}  // namespace
