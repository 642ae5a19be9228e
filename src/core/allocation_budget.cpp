#include "brougham/core/allocation_budget.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace brougham {

namespace {

// memory.max ("max" or a byte count) of the cgroup v2 this process belongs to, else the v1
// memory controller's limit.
std::optional<std::uint64_t> cgroup_memory_limit() {
    auto read_number = [](const std::string& file) -> std::optional<std::uint64_t> {
        std::ifstream in(file);
        std::string text;
        if (!(in >> text)) return std::nullopt;
        std::uint64_t value = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (ec != std::errc() || end != text.data() + text.size() || value == 0)
            return std::nullopt;
        return value;
    };
    // The limit of the process's own group, else of the nearest ancestor that has one.
    auto walk_up = [&](const std::string& root, std::string path,
                       const char* file) -> std::optional<std::uint64_t> {
        while (true) {
            if (auto limit = read_number(root + path + "/" + file))
                if (*limit < (std::uint64_t(1) << 62)) return limit; // v1's "unlimited": ~2^63
            if (path.empty() || path == "/") return std::nullopt;
            path = path.substr(0, path.rfind('/'));
        }
    };
    std::ifstream groups("/proc/self/cgroup");
    for (std::string line; std::getline(groups, line);) {
        if (line.starts_with("0::")) // cgroup v2: "0::/path"
            if (auto limit = walk_up("/sys/fs/cgroup", line.substr(3), "memory.max")) return limit;
        const std::size_t memory = line.find(":memory:"); // cgroup v1: "4:memory:/path"
        if (memory != std::string::npos)
            if (auto limit = walk_up("/sys/fs/cgroup/memory", line.substr(memory + 8),
                                     "memory.limit_in_bytes"))
                return limit;
    }
    return std::nullopt;
}

} // namespace

std::uint64_t default_memory_limit() {
    const std::optional<std::uint64_t> cgroup = cgroup_memory_limit();
    return cgroup && *cgroup < default_memory_cap ? *cgroup : default_memory_cap;
}

std::optional<std::uint64_t> parse_memory_size(std::string_view text) {
    double value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || !(value > 0) || !std::isfinite(value)) return std::nullopt;
    std::string unit(end, text.data() + text.size());
    for (char& c : unit) c = char(std::toupper(static_cast<unsigned char>(c)));
    double scale = 1;
    if (unit.empty() || unit == "B") {
        scale = 1;
    } else {
        const std::string prefixes = "KMGT";
        const std::size_t at = prefixes.find(unit[0]);
        if (at == std::string::npos) return std::nullopt;
        const std::string rest = unit.substr(1);
        if (!rest.empty() && rest != "B" && rest != "IB") return std::nullopt;
        scale = std::pow(1024.0, double(at + 1));
    }
    const double bytes = value * scale;
    if (bytes < 1 || bytes > 9.0e18) return std::nullopt;
    return static_cast<std::uint64_t>(bytes);
}

std::string format_bytes(std::uint64_t bytes) {
    const char* units[] = {"KiB", "MiB", "GiB", "TiB"};
    if (bytes < 1024) return std::to_string(bytes) + " bytes";
    double value = double(bytes) / 1024;
    int unit = 0;
    while (value >= 1024 && unit < 3) {
        value /= 1024;
        ++unit;
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.1f %s", value, units[unit]);
    return text;
}

void AllocationBudget::reserve(std::uint64_t bytes, const FileLoc& where, const std::string& what) {
    if (bytes <= left()) {
        used_ += bytes;
        return;
    }
    throw Error(where, what + " needs about " + format_bytes(bytes) + ", more than the " +
                           format_bytes(left()) + " left of brougham's " + format_bytes(limit_) +
                           " memory budget (--memory-limit)");
}

} // namespace brougham
