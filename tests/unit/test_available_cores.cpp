// SPDX-License-Identifier: MIT
// The default thread count (issue 20, item 3): the cores of the affinity mask, capped by a
// cgroup v2 CPU quota.
#include <gtest/gtest.h>
#include <sched.h>

#include "dem/parallel.hpp"

namespace chutewear {
namespace {

TEST(AvailableCores, CgroupQuotaGivesWholeCores) {
  EXPECT_EQ(cgroup_quota_cores("200000 100000\n"), 2);
  EXPECT_EQ(cgroup_quota_cores("150000 100000"), 1);   // 1.5 cores: a second thread would wait
  EXPECT_EQ(cgroup_quota_cores("50000 100000\n"), 1);  // below one core: still one thread
  EXPECT_EQ(cgroup_quota_cores("800000 100000\n"), 8);
  EXPECT_EQ(cgroup_quota_cores("max 100000\n"), std::nullopt);  // no limit
  EXPECT_EQ(cgroup_quota_cores(""), std::nullopt);
  EXPECT_EQ(cgroup_quota_cores("100000"), std::nullopt);
  EXPECT_EQ(cgroup_quota_cores("-1 100000"), std::nullopt);
  EXPECT_EQ(cgroup_quota_cores("100000 0"), std::nullopt);
}

TEST(AvailableCores, NeverMoreThanTheAffinityMaskAllows) {
  cpu_set_t mask;
  CPU_ZERO(&mask);
  ASSERT_EQ(sched_getaffinity(0, sizeof mask, &mask), 0);
  EXPECT_GE(available_cores(), 1);
  EXPECT_LE(available_cores(), CPU_COUNT(&mask));
}

// Spin only where every thread has a core to itself: on an idle 2-core machine 2 threads spin,
// beside one busy process they sleep at once (a spinner would hold the core the thread it waits
// for needs), and one thread beside one busy process still has its core.
TEST(WaitSpinCount, SpinsOnlyWhenEveryThreadHasAFreeCore) {
  EXPECT_EQ(wait_spin_count(0.0, 2, 2), kIdleSpinCount);
  EXPECT_EQ(wait_spin_count(0.5, 2, 2), kIdleSpinCount);
  EXPECT_EQ(wait_spin_count(0.6, 2, 2), 0);
  EXPECT_EQ(wait_spin_count(1.0, 2, 2), 0);
  EXPECT_EQ(wait_spin_count(1.0, 1, 2), kIdleSpinCount);
  EXPECT_EQ(wait_spin_count(3.0, 4, 16), kIdleSpinCount);
  EXPECT_EQ(wait_spin_count(13.0, 4, 16), 0);
}

}  // namespace
}  // namespace chutewear
