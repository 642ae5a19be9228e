#pragma once
// The CPU time a process may use by its cgroup's quota: a container started with `--cpus 2`
// (Docker, Kubernetes limits, systemd CPUQuota) runs on a machine with many more cores, and a
// thread pool sized by the core count would oversubscribe its share and run slower. The default
// thread count (render/scene_renderer.hpp) is therefore lowered to this quota.
//
// Read from the process's own cgroup, the one /proc/self/cgroup names, and every cgroup above it
// (the tightest limit wins):
//   cgroup v2   <root>/<path>/cpu.max            "<quota> <period>" or "max <period>"
//   cgroup v1   <root>/cpu,cpuacct/<path>/ or <root>/cpu/<path>/  cpu.cfs_quota_us and
//               cpu.cfs_period_us (a quota of -1 is no limit)
// A cgroup that sets no limit, or files that are missing or unreadable, set none.

#include <filesystem>
#include <optional>
#include <string_view>

namespace brougham {

// quota / period in CPUs from cpu.max's text; nullopt for "max" or a malformed text.
std::optional<double> parse_cgroup_v2_cpu_max(std::string_view text);
// The same from v1's two files' texts; nullopt for a quota of -1 or malformed texts.
std::optional<double> parse_cgroup_v1_quota(std::string_view quota, std::string_view period);

// The tightest CPU limit of the process's cgroups, in CPUs (1.5 for a quota of 150000 per
// 100000); nullopt when none is set. The two paths exist for tests.
std::optional<double>
cgroup_cpu_limit(const std::filesystem::path& proc_self_cgroup = "/proc/self/cgroup",
                 const std::filesystem::path& cgroup_root = "/sys/fs/cgroup");

} // namespace brougham
