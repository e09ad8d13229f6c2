// The default of `ascent sweep --jobs`: the CPUs this process may use, from its affinity mask
// (interface.md, "Sweeps"), not the machine's count, so `taskset -c 0 ascent sweep ...` or a
// cgroup/Slurm allocation of one core runs one worker. Reference values: the mask the test sets
// itself (one CPU), and the mask it started with, which the kernel reports the same way.
#include <sched.h>

#include <gtest/gtest.h>

#include "cli/sweep_command.h"

namespace ascent {
namespace {

TEST(AvailableCpus, FollowsTheAffinityMaskNotTheMachine) {
  cpu_set_t original;
  CPU_ZERO(&original);
  ASSERT_EQ(sched_getaffinity(0, sizeof original, &original), 0);
  const unsigned allowed = static_cast<unsigned>(CPU_COUNT(&original));
  EXPECT_EQ(available_cpus(), allowed);

  int first = 0;
  while (!CPU_ISSET(first, &original)) ++first;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(first, &one);
  ASSERT_EQ(sched_setaffinity(0, sizeof one, &one), 0);
  EXPECT_EQ(available_cpus(), 1u);
  ASSERT_EQ(sched_setaffinity(0, sizeof original, &original), 0);
  EXPECT_EQ(available_cpus(), allowed);
}

}  // namespace
}  // namespace ascent
