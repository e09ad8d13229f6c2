// The random draws of a sweep: SplitMix64 and Box-Muller, written out here rather than taken from
// <random>, whose distributions differ between C++ libraries; every draw is a pure function of
// (seed S, case c, column j), so a case replays alone and a shard draws what the whole sweep does.
//
// The rule, for the README and anyone re-implementing it (all arithmetic modulo 2^64):
//   mix(x)   = z ^ (z >> 31), where z = x + 0x9E3779B97F4A7C15,
//              z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9, z = (z ^ (z >> 27)) * 0x94D049BB133111EB
//              (SplitMix64's output for state x)
//   key      = mix(mix(mix(S) ^ c) ^ j)          c counts cases from 1, j the --vary columns from 1
//   r1, r2   = mix(key), mix(key + 0x9E3779B97F4A7C15)   (the SplitMix64 stream started at `key`)
//   uniform  u  = (r1 >> 11) * 2^-53                      in [0, 1)
//   normal   z  = sqrt(-2 ln u1) cos(2 pi u2),  u1 = ((r1 >> 11) + 1) * 2^-53 in (0, 1],
//                                               u2 = (r2 >> 11) * 2^-53
#pragma once

#include <cmath>
#include <cstdint>

namespace ascent::sweep {

constexpr std::uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ULL;

constexpr std::uint64_t splitmix64_mix(std::uint64_t x) {
  std::uint64_t z = x + kGoldenGamma;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

constexpr std::uint64_t draw_key(std::uint64_t seed, std::uint64_t case_number, std::uint64_t column) {
  return splitmix64_mix(splitmix64_mix(splitmix64_mix(seed) ^ case_number) ^ column);
}

// A double in [0, 1) from the top 53 bits.
constexpr double unit_interval(std::uint64_t r) { return static_cast<double>(r >> 11) * 0x1.0p-53; }

// Uniform in [0, 1).
inline double uniform_draw(std::uint64_t seed, std::uint64_t case_number, std::uint64_t column) {
  return unit_interval(splitmix64_mix(draw_key(seed, case_number, column)));
}

// Standard normal, Box-Muller's cosine branch (one draw per case and column, nothing cached).
inline double normal_draw(std::uint64_t seed, std::uint64_t case_number, std::uint64_t column) {
  const std::uint64_t key = draw_key(seed, case_number, column);
  const std::uint64_t r1 = splitmix64_mix(key);
  const std::uint64_t r2 = splitmix64_mix(key + kGoldenGamma);
  const double u1 = static_cast<double>((r1 >> 11) + 1) * 0x1.0p-53;  // (0, 1]: the log stays finite
  const double u2 = unit_interval(r2);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace ascent::sweep
