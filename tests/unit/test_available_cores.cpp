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

}  // namespace
}  // namespace chutewear
