#include "brougham/core/cpu_quota.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace brougham {

namespace {

std::string_view trimmed(std::string_view s) {
    const auto first = s.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

std::optional<long long> integer(std::string_view text) {
    text = trimmed(text);
    long long v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return v;
}

std::optional<std::string> file_text(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) return std::nullopt;
    return std::string{std::istreambuf_iterator<char>(in), {}};
}

std::optional<double> tighter(std::optional<double> a, std::optional<double> b) {
    if (!a) return b;
    if (!b) return a;
    return std::min(*a, *b);
}

// The cgroup at `relative` below `root` and each one above it, up to `root` itself.
std::optional<double> limit_along(const std::filesystem::path& root, std::string_view relative,
                                  bool v2) {
    std::filesystem::path path =
        (root / std::filesystem::path(std::string(trimmed(relative))).relative_path())
            .lexically_normal();
    if (path.filename().empty()) path = path.parent_path(); // "<root>/" for the root cgroup
    std::optional<double> limit;
    for (;;) {
        if (v2) {
            if (const auto text = file_text(path / "cpu.max"))
                limit = tighter(limit, parse_cgroup_v2_cpu_max(*text));
        } else {
            const auto quota = file_text(path / "cpu.cfs_quota_us");
            const auto period = file_text(path / "cpu.cfs_period_us");
            if (quota && period) limit = tighter(limit, parse_cgroup_v1_quota(*quota, *period));
        }
        if (path == root || !path.has_parent_path() || path.parent_path() == path) break;
        path = path.parent_path();
        if (path.string().size() < root.string().size()) break;
    }
    return limit;
}

} // namespace

std::optional<double> parse_cgroup_v2_cpu_max(std::string_view text) {
    text = trimmed(text);
    const auto space = text.find(' ');
    if (space == std::string_view::npos) return std::nullopt;
    const auto quota = integer(text.substr(0, space)), period = integer(text.substr(space + 1));
    if (!quota || !period || *quota <= 0 || *period <= 0) return std::nullopt; // "max"
    return double(*quota) / double(*period);
}

std::optional<double> parse_cgroup_v1_quota(std::string_view quota_text,
                                            std::string_view period_text) {
    const auto quota = integer(quota_text), period = integer(period_text);
    if (!quota || !period || *quota <= 0 || *period <= 0) return std::nullopt; // -1: no limit
    return double(*quota) / double(*period);
}

std::optional<double> cgroup_cpu_limit(const std::filesystem::path& proc_self_cgroup,
                                       const std::filesystem::path& cgroup_root) {
    const auto listing = file_text(proc_self_cgroup);
    if (!listing) return std::nullopt;
    std::optional<double> limit;
    std::istringstream lines(*listing);
    for (std::string line; std::getline(lines, line);) {
        // "<id>:<controllers>:<path>"; v2 is "0::<path>".
        const auto first = line.find(':'), second = line.find(':', first + 1);
        if (first == std::string::npos || second == std::string::npos) continue;
        const std::string controllers = line.substr(first + 1, second - first - 1);
        const std::string relative = line.substr(second + 1);
        if (controllers.empty()) {
            limit = tighter(limit, limit_along(cgroup_root, relative, true));
            continue;
        }
        std::vector<std::string> names;
        std::istringstream split(controllers);
        for (std::string name; std::getline(split, name, ',');) names.push_back(name);
        if (std::find(names.begin(), names.end(), "cpu") == names.end()) continue;
        for (const char* mount : {"cpu,cpuacct", "cpuacct,cpu", "cpu"})
            limit = tighter(limit, limit_along(cgroup_root / mount, relative, false));
    }
    return limit;
}

} // namespace brougham
