#pragma once
// What the exercises' checks share: seeded random cases (the same on every run), float
// distances in units in the last place, and printing for failure messages.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace exercise {

// How many random cases each "random" check draws.
inline constexpr int random_cases = 10000;

class Random {
public:
    explicit Random(unsigned seed)
        : engine_(seed) {}
    float uniform(float lo, float hi) {
        return std::uniform_real_distribution<float>(lo, hi)(engine_);
    }
    std::int64_t integer(std::int64_t lo, std::int64_t hi) {
        return std::uniform_int_distribution<std::int64_t>(lo, hi)(engine_);
    }
    glm::vec3 vec3(float lo, float hi) {
        return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)};
    }
    // A unit vector of uniformly random direction.
    glm::vec3 direction() {
        for (;;) {
            const glm::vec3 v = vec3(-1, 1);
            const float n = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
            if (n > 0.1f && n <= 1) return v / n;
        }
    }

private:
    std::mt19937 engine_;
};

// The floats between a and b, as their bit patterns order them (0 for equal, 1 for neighbours;
// +0 and −0 are 0 apart).
inline std::uint32_t ulps_between(float a, float b) {
    const auto ordered = [](float f) {
        const std::int64_t bits = std::bit_cast<std::int32_t>(f);
        return bits < 0 ? std::int64_t(INT32_MIN) - bits : bits;
    };
    const std::int64_t d = ordered(a) - ordered(b);
    return std::uint32_t(std::min<std::int64_t>(d < 0 ? -d : d, UINT32_MAX));
}

// One unit in the last place of |x|: the gap from |x| to the next float up.
inline float ulp_of(float x) {
    const float m = std::fabs(x);
    return std::nextafter(m, INFINITY) - m;
}

inline std::string text(const glm::mat3& m) {
    std::ostringstream out;
    out.precision(9);
    for (int r = 0; r < 3; ++r) {
        out << (r ? "\n  | " : "  | ");
        for (int c = 0; c < 3; ++c) out << m[c][r] << (c < 2 ? "  " : " |");
    }
    return out.str();
}

inline std::string text(const glm::vec3& v) {
    std::ostringstream out;
    out.precision(9);
    out << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return out.str();
}

inline float max_abs_diff(const glm::mat3& a, const glm::mat3& b) {
    float m = 0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) m = std::max(m, std::fabs(a[c][r] - b[c][r]));
    return m;
}

} // namespace exercise
