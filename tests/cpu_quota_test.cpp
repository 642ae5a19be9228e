// The cgroup CPU quota that lowers the default thread count: both cgroup versions, the
// tightest of nested limits, "no limit" in each spelling, and files that are missing.

#include <gtest/gtest.h>

#include "brougham/core/cpu_quota.hpp"
#include "support/cli_process.hpp"

using namespace brougham;
using namespace brougham::testing_support;
namespace fs = std::filesystem;

TEST(CpuQuota, ParsesCgroupV2CpuMax) {
    EXPECT_DOUBLE_EQ(*parse_cgroup_v2_cpu_max("200000 100000\n"), 2.0);
    EXPECT_DOUBLE_EQ(*parse_cgroup_v2_cpu_max("150000 100000"), 1.5);
    EXPECT_FALSE(parse_cgroup_v2_cpu_max("max 100000\n"));
    EXPECT_FALSE(parse_cgroup_v2_cpu_max(""));
    EXPECT_FALSE(parse_cgroup_v2_cpu_max("100000"));
    EXPECT_FALSE(parse_cgroup_v2_cpu_max("x 100000"));
}

TEST(CpuQuota, ParsesCgroupV1QuotaAndPeriod) {
    EXPECT_DOUBLE_EQ(*parse_cgroup_v1_quota("50000\n", "100000\n"), 0.5);
    EXPECT_FALSE(parse_cgroup_v1_quota("-1\n", "100000\n"));
    EXPECT_FALSE(parse_cgroup_v1_quota("50000", "0"));
    EXPECT_FALSE(parse_cgroup_v1_quota("abc", "100000"));
}

TEST(CpuQuota, V2TakesTheTightestLimitOfTheCgroupAndItsParents) {
    TempDir dir;
    const fs::path root = dir.path / "cgroup";
    fs::create_directories(root / "outer/inner");
    write_file(root / "cpu.max", "max 100000\n");
    write_file(root / "outer/cpu.max", "300000 100000\n");
    write_file(root / "outer/inner/cpu.max", "max 100000\n");
    write_file(dir.path / "self", "0::/outer/inner\n");
    EXPECT_DOUBLE_EQ(*cgroup_cpu_limit(dir.path / "self", root), 3.0);

    write_file(root / "outer/inner/cpu.max", "150000 100000\n");
    EXPECT_DOUBLE_EQ(*cgroup_cpu_limit(dir.path / "self", root), 1.5);
}

TEST(CpuQuota, V1ReadsTheCpuControllersFolder) {
    TempDir dir;
    const fs::path root = dir.path / "cgroup";
    fs::create_directories(root / "cpu,cpuacct/docker/abc");
    write_file(root / "cpu,cpuacct/docker/abc/cpu.cfs_quota_us", "200000\n");
    write_file(root / "cpu,cpuacct/docker/abc/cpu.cfs_period_us", "100000\n");
    write_file(dir.path / "self", "12:memory:/docker/abc\n4:cpu,cpuacct:/docker/abc\n");
    EXPECT_DOUBLE_EQ(*cgroup_cpu_limit(dir.path / "self", root), 2.0);
}

TEST(CpuQuota, NoLimitWhenNothingIsSetOrReadable) {
    TempDir dir;
    const fs::path root = dir.path / "cgroup";
    fs::create_directories(root / "a");
    write_file(root / "a/cpu.max", "max 100000\n");
    write_file(dir.path / "self", "0::/a\n");
    EXPECT_FALSE(cgroup_cpu_limit(dir.path / "self", root));
    EXPECT_FALSE(cgroup_cpu_limit(dir.path / "missing", root));
    write_file(dir.path / "self", "0::/not-there\n");
    EXPECT_FALSE(cgroup_cpu_limit(dir.path / "self", root));
}
