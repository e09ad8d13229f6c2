#include "physics/us1976_atmosphere.h"

#include <array>
#include <cmath>
#include <cstddef>

#include "physics/atmosphere.h"

namespace ascent {
namespace {

using namespace us1976;

constexpr std::size_t kLayers = 7;
constexpr std::array<double, kLayers + 1> kBaseGeopotentialM = {0.0,     11000.0, 20000.0, 32000.0,
                                                                47000.0, 51000.0, 71000.0, kTopGeopotentialAltitudeM};
constexpr std::array<double, kLayers> kLapseK_m = {-6.5e-3, 0.0, 1.0e-3, 2.8e-3, 0.0, -2.8e-3, -2.0e-3};

constexpr double kHydrostaticK_m = kStandardGravity_m_s2 * kMolarMassKg_kmol / kGasConstantJ_kmolK;  // g0' M0 / R*

// Table 8 of the 1976 standard: M/M0 against geometric altitude, 80 to 86 km every 0.5 km.
constexpr double kRatioStartM = 80000.0;
constexpr double kRatioStepM = 500.0;
constexpr std::array<double, 13> kMolecularWeightRatio = {1.000000, 0.999996, 0.999989, 0.999971, 0.999941,
                                                          0.999909, 0.999870, 0.999829, 0.999786, 0.999741,
                                                          0.999694, 0.999641, 0.999579};

struct LayerBase {
  double temperature_k;
  double pressure_pa;
};

// Base of layer i from the layer below run up to its top; index kLayers is the 84.852 km top
// that the isothermal extension starts from.
double layer_temperature(std::size_t i, const LayerBase& base, double h_m) {
  return base.temperature_k + kLapseK_m[i] * (h_m - kBaseGeopotentialM[i]);
}

double layer_pressure(std::size_t i, const LayerBase& base, double h_m) {
  const double dh = h_m - kBaseGeopotentialM[i];
  if (i == kLayers || kLapseK_m[i] == 0.0) return base.pressure_pa * std::exp(-kHydrostaticK_m * dh / base.temperature_k);
  const double t = base.temperature_k + kLapseK_m[i] * dh;
  return base.pressure_pa * std::pow(base.temperature_k / t, kHydrostaticK_m / kLapseK_m[i]);
}

const std::array<LayerBase, kLayers + 1>& layer_bases() {
  static const std::array<LayerBase, kLayers + 1> bases = [] {
    std::array<LayerBase, kLayers + 1> b{};
    b[0] = {288.15, 101325.0};
    for (std::size_t i = 0; i < kLayers; ++i) {
      const double top = kBaseGeopotentialM[i + 1];
      b[i + 1] = {layer_temperature(i, b[i], top), layer_pressure(i, b[i], top)};
    }
    return b;
  }();
  return bases;
}

// Layer i covers H_b(i) <= H < H_b(i+1); the first also covers H < 0; index kLayers (the
// isothermal extension) covers H >= 84.852 km.
std::size_t layer_index(double h_m) {
  std::size_t i = 0;
  while (i < kLayers && h_m >= kBaseGeopotentialM[i + 1]) ++i;
  return i;
}

double temperature_from_layer(std::size_t i, double h_m) {
  const LayerBase& base = layer_bases()[i];
  return i == kLayers ? base.temperature_k : layer_temperature(i, base, h_m);
}

double molecular_weight_ratio(double z_m) {
  if (!(z_m > kRatioStartM)) return 1.0;
  const double u = (z_m - kRatioStartM) / kRatioStepM;
  const std::size_t last = kMolecularWeightRatio.size() - 1;
  if (u >= static_cast<double>(last)) return kMolecularWeightRatio[last];
  const std::size_t j = static_cast<std::size_t>(u);
  const double s = u - static_cast<double>(j);
  return kMolecularWeightRatio[j] + s * (kMolecularWeightRatio[j + 1] - kMolecularWeightRatio[j]);
}

}  // namespace

double us1976_geopotential_altitude_m(double geometric_altitude_m) {
  return kEarthRadiusM * geometric_altitude_m / (kEarthRadiusM + geometric_altitude_m);
}

double us1976_molecular_temperature_k(double geometric_altitude_m) {
  const double h = us1976_geopotential_altitude_m(geometric_altitude_m);
  return temperature_from_layer(layer_index(h), h);
}

AtmosphereProfile us1976_profile(double geometric_altitude_m) {
  const double h = us1976_geopotential_altitude_m(geometric_altitude_m);
  const std::size_t i = layer_index(h);
  const double t_m = temperature_from_layer(i, h);
  AtmosphereProfile out;
  out.pressure_pa = layer_pressure(i, layer_bases()[i], h);
  out.density_kg_m3 = out.pressure_pa * kMolarMassKg_kmol / (kGasConstantJ_kmolK * t_m);
  out.speed_of_sound_m_s = std::sqrt(kAirGamma * kGasConstantJ_kmolK * t_m / kMolarMassKg_kmol);
  out.temperature_k = t_m * molecular_weight_ratio(geometric_altitude_m);
  return out;
}

AtmosphereSample us1976_atmosphere(double geometric_altitude_m) {
  const AtmosphereProfile p = us1976_profile(geometric_altitude_m);
  AtmosphereSample s;
  s.pressure_pa = p.pressure_pa;
  s.density_kg_m3 = p.density_kg_m3;
  s.speed_of_sound_m_s = p.speed_of_sound_m_s;
  return s;
}

std::vector<double> us1976_layer_edges_m() {
  std::vector<double> edges;
  for (std::size_t i = 1; i <= kLayers; ++i) {
    const double h = kBaseGeopotentialM[i];
    edges.push_back(kEarthRadiusM * h / (kEarthRadiusM - h));  // z = r0 H / (r0 - H)
  }
  return edges;
}

}  // namespace ascent
