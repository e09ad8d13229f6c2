// Which values each case of a sweep takes: a pure function of the case number, so cases can be
// computed in any order, on any thread or machine, and give the same row.
//   Lists and ranges form a grid, the last one varying fastest; with --samples N every grid point
//   g (from 1) gets N draws s = 1..N: case (g - 1) N + s. Distribution columns are drawn per case.
//   --shard K/N runs cases floor((K-1) M / N) + 1 ... floor(K M / N) of M.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "settings/mission_settings.h"
#include "sweep/vary_spec.h"

namespace ascent::sweep {

struct SweepPlan {
  std::vector<VarySpec> columns;  // in --vary order
  std::uint64_t samples = 1;      // draws per grid point
  std::uint64_t seed = 0;
  std::uint64_t grid_points = 1;  // the product of the list and range sizes
  std::uint64_t case_count = 1;   // grid_points * samples

  // The value of every column for case `case_number` (from 1), SI, into `values` (one per column).
  void case_values(std::uint64_t case_number, std::vector<double>& values) const;
};

// Parses every --vary against `mission`; throws InputError (exit 2) for a bad one, for a path
// given twice, for a distribution without --samples, and for more than kMaxCases cases.
SweepPlan make_sweep_plan(const MissionSettings& mission, const std::vector<std::string>& varies,
                          std::optional<std::uint64_t> samples, std::uint64_t seed);

// Cases first..last (inclusive, from 1); empty when first > last.
struct CaseRange {
  std::uint64_t first = 1;
  std::uint64_t last = 0;
  std::uint64_t size() const { return last >= first ? last - first + 1 : 0; }
};

// Shard `shard` (from 1) of `shards` (at most kMaxShards) of `case_count` cases, by the
// contract's formula.
constexpr std::uint64_t kMaxShards = kMaxCases;
CaseRange shard_cases(std::uint64_t case_count, std::uint64_t shard, std::uint64_t shards);

}  // namespace ascent::sweep
