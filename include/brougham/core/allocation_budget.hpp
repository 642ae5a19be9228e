#pragma once
// The memory one command may allocate for what its input asks for, counted *before* each
// large allocation (docs/robustness.md, "Limits"). On Linux an allocation beyond the memory
// available usually succeeds and the out-of-memory killer ends the process later, so only a
// check made before allocating turns a hostile input into an error message.
//
// A command owns one budget and hands it to the loaders (through Diagnostics); each reserves
// what it is about to allocate (the framebuffer estimate, each texture from its header, the
// OBJ text's expansion, ...) and an input that does not fit is an Error naming the file and
// the figures. Reservations are upper bounds and are never given back within a command.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "brougham/core/diagnostics.hpp"

namespace brougham {

inline constexpr std::uint64_t default_memory_cap = std::uint64_t(8) << 30; // 8 GiB

// The default limit: the smaller of 8 GiB and the memory.max of the cgroup the process runs
// in (cgroup v2; v1's memory.limit_in_bytes), so a CI job in a 2 GiB container refuses a
// 3 GiB render instead of being killed.
std::uint64_t default_memory_limit();

// "8G", "512M", "1.5GiB", "2048MB", "1000000" (bytes): K, M, G, T with or without "iB"/"B",
// powers of 1024. Empty when the text is not a size or is 0.
std::optional<std::uint64_t> parse_memory_size(std::string_view text);

// "1.5 GiB", "300.0 MiB", "512 bytes".
std::string format_bytes(std::uint64_t bytes);

class AllocationBudget {
public:
    explicit AllocationBudget(std::uint64_t limit = default_memory_limit())
        : limit_(limit) {}

    std::uint64_t limit() const { return limit_; }
    std::uint64_t used() const { return used_; }
    std::uint64_t left() const { return used_ < limit_ ? limit_ - used_ : 0; }

    // Counts `bytes` against the budget before they are allocated; throws Error located at
    // `where`: "<what> needs about <bytes>, more than the <left> left of brougham's <limit>
    // memory budget (--memory-limit)".
    void reserve(std::uint64_t bytes, const FileLoc& where, const std::string& what);

private:
    std::uint64_t limit_;
    std::uint64_t used_ = 0;
};

} // namespace brougham
