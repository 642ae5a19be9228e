// Prints two hashes of 10 million evaluations each: first of portable::pow, log2 and exp2
// (math/portable_math.hpp), then of libm's std::pow on the same inputs. tests/
// cpu_independent_bits.cmake runs it with and without glibc's FMA variants hidden: the first
// line must not change; the second shows whether libm's did.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "brougham/math/portable_math.hpp"

namespace {

struct Hash {
    std::uint64_t h = 1469598103934665603ull;
    void add(std::uint64_t v) { h = (h ^ v) * 1099511628211ull; }
};

} // namespace

int main() {
    Hash portable, libm;
    constexpr int n = 2000000;
    for (int i = 1; i <= n; ++i) {
        const float x = float(i) / float(n);    // n·h, an albedo, a level's footprint
        const float y = 1.0f + 200.0f * x;      // a shininess
        const double d = double(i) / double(n); // an sRGB value
        portable.add(std::uint32_t(std::bit_cast<std::uint32_t>(brougham::portable::pow(x, y))));
        portable.add(std::bit_cast<std::uint64_t>(brougham::portable::pow(d, 1.0 / 2.4)));
        portable.add(std::bit_cast<std::uint64_t>(brougham::portable::pow(d, 2.4)));
        portable.add(std::bit_cast<std::uint32_t>(brougham::portable::log2(1.0f + 1000.0f * x)));
        portable.add(std::bit_cast<std::uint32_t>(brougham::portable::exp2(-20.0f + 40.0f * x)));
        libm.add(std::bit_cast<std::uint32_t>(std::pow(x, y)));
        libm.add(std::bit_cast<std::uint64_t>(std::pow(d, 1.0 / 2.4)));
        libm.add(std::bit_cast<std::uint64_t>(std::pow(d, 2.4)));
        libm.add(std::bit_cast<std::uint32_t>(std::log2(1.0f + 1000.0f * x)));
        libm.add(std::bit_cast<std::uint32_t>(std::exp2(-20.0f + 40.0f * x)));
    }
    std::printf("portable %016llx\nlibm %016llx\n", (unsigned long long)portable.h,
                (unsigned long long)libm.h);
}
