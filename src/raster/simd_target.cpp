#include "brougham/raster/simd_target.hpp"

#include <cctype>
#include <cstdint>
#include <stdexcept>

#include <hwy/targets.h>

#include "brougham/raster/detail/tier_loops.hpp"

namespace brougham::raster {
namespace {

std::string name_of(std::int64_t target) {
#if HWY_ARCH_X86
    switch (target) {
    case HWY_EMU128:
        return "scalar";
    case HWY_AVX3:
        return "avx512";
    case HWY_AVX3_DL:
        return "avx512-dl";
    default:
        break;
    }
#else
    if (target == HWY_EMU128) return "scalar";
#endif
    std::string name = hwy::TargetName(target);
    for (char& c : name) c = char(std::tolower(static_cast<unsigned char>(c)));
    return name;
}

// The targets compiled into this binary (HWY_TARGETS) that the CPU runs, best first: Highway
// numbers better targets with lower bits.
std::vector<std::int64_t> runnable_targets() {
    std::vector<std::int64_t> targets;
    for (std::int64_t left = HWY_TARGETS & hwy::SupportedTargets(); left != 0; left &= left - 1)
        targets.push_back(left & -left);
    return targets;
}

// Puts back the choice that was in force when SupportedTargets() returned `chosen` (before
// cpu_targets() cleared it): none when it was the CPU's own set.
void restore_choice(std::int64_t chosen) {
    hwy::SetSupportedTargetsForTest(chosen == hwy::SupportedTargets() ? 0 : chosen);
}

// What the CPU runs, whatever use_simd_target chose before.
std::vector<std::int64_t> cpu_targets() {
    hwy::SetSupportedTargetsForTest(0); // the CPU's own set
    return runnable_targets();
}

} // namespace

std::vector<std::string> available_simd_targets() {
    const std::int64_t chosen = hwy::SupportedTargets();
    std::vector<std::string> names;
    for (const std::int64_t target : cpu_targets()) names.push_back(name_of(target));
    restore_choice(chosen);
    return names;
}

std::string simd_target_in_use() {
    const std::vector<std::int64_t> targets = runnable_targets();
    return targets.empty() ? "scalar" : name_of(targets.front());
}

void use_simd_target(std::string_view name) {
    const std::int64_t chosen = hwy::SupportedTargets();
    const std::vector<std::int64_t> targets = cpu_targets();
    if (name.empty() || name == "best") return; // cpu_targets() restored the CPU's own set
    std::string available;
    for (const std::int64_t target : targets) {
        if (name_of(target) == name) {
            hwy::SetSupportedTargetsForTest(target);
            return;
        }
        available += (available.empty() ? "" : ", ") + name_of(target);
    }
    // A name it cannot run leaves the choice as it was.
    restore_choice(chosen);
    throw std::invalid_argument(
        "'" + std::string(name) +
        "' is not a SIMD target this build runs on this CPU (it has: " + available + ", or best)");
}

namespace detail {

SpanTier span_tier_in_use() {
    const std::vector<std::int64_t> targets = runnable_targets();
    if (targets.empty()) return SpanTier::baseline;
#if HWY_ARCH_X86
    // Highway numbers better targets with lower bits: AVX3 and everything above it have
    // AVX-512 F, VL, BW and DQ; AVX2 has AVX2 (with FMA, which no tier's code uses).
    if (targets.front() <= HWY_AVX3) return SpanTier::avx512;
    if (targets.front() == HWY_AVX2) return SpanTier::avx2;
#endif
    return SpanTier::baseline;
}

} // namespace detail

} // namespace brougham::raster
