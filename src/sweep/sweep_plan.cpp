#include "sweep/sweep_plan.h"

#include <fmt/format.h>

#include "base/input_error.h"

namespace ascent::sweep {

void SweepPlan::case_values(std::uint64_t case_number, std::vector<double>& values) const {
  values.resize(columns.size());
  // The grid point, 0-based, in mixed radix with the last list or range the fastest digit.
  std::uint64_t grid = (case_number - 1) / samples;
  for (std::size_t j = columns.size(); j-- > 0;) {
    const VarySpec& column = columns[j];
    if (column.form == SpecForm::distribution) {
      values[j] = column.draw(seed, case_number, j + 1);
      continue;
    }
    const std::uint64_t n = column.point_count();
    values[j] = column.point(grid % n);
    grid /= n;
  }
}

SweepPlan make_sweep_plan(const MissionSettings& mission, const std::vector<std::string>& varies,
                          std::optional<std::uint64_t> samples, std::uint64_t seed) {
  if (varies.empty()) {
    throw InputError(InputError::Kind::shape, "--vary", 0, 0, "", "no --vary", "at least one --vary PATH=SPEC");
  }
  SweepPlan plan;
  plan.seed = seed;
  for (const std::string& text : varies) {
    VarySpec column = parse_vary(mission, text);
    for (const VarySpec& earlier : plan.columns) {
      if (earlier.path.text == column.path.text) {
        throw InputError(InputError::Kind::shape, "--vary", 0, 0, column.path.text, "a second --vary of this path",
                         "each path varied once (a list takes several values: a,b,c)");
      }
    }
    if (column.form == SpecForm::distribution) {
      if (!samples) {
        throw InputError(InputError::Kind::shape, "--vary", 0, 0, column.path.text,
                         "the distribution " + column.spec + " without --samples",
                         "--samples N: the number of draws per grid point");
      }
    } else {
      // Checked step by step, so the product cannot overflow before it is found too large.
      plan.grid_points *= column.point_count();
      if (plan.grid_points > kMaxCases) {
        throw InputError(InputError::Kind::shape, "--vary", 0, 0, column.path.text,
                         fmt::format("a grid of more than {} points", kMaxCases),
                         fmt::format("a sweep of at most {} cases", kMaxCases));
      }
    }
    plan.columns.push_back(std::move(column));
  }
  plan.samples = samples.value_or(1);
  if (plan.samples > kMaxCases / plan.grid_points) {
    throw InputError(InputError::Kind::shape, "--samples", 0, 0, "",
                     fmt::format("{} samples at each of {} grid points", plan.samples, plan.grid_points),
                     fmt::format("a sweep of at most {} cases", kMaxCases));
  }
  plan.case_count = plan.grid_points * plan.samples;
  return plan;
}

CaseRange shard_cases(std::uint64_t case_count, std::uint64_t shard, std::uint64_t shards) {
  // K <= N <= 10^9 and M <= 10^9 (kMaxCases), so K M < 2^64.
  const auto bound = [&](std::uint64_t k) { return k * case_count / shards; };
  return CaseRange{bound(shard - 1) + 1, bound(shard)};
}

}  // namespace ascent::sweep
