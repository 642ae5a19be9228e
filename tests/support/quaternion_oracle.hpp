#pragma once
// Helpers shared by the quaternion tests: conversion to GLM (the oracle), seeded random inputs,
// and error measures. GLM's glm::quat stores (x, y, z, w) while brougham::Quaternion is the
// tutorial's (w, x, y, z) (docs/quaternions.md), so every conversion names the fields instead of
// relying on order.

#include <algorithm>
#include <cmath>
#include <random>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "brougham/math/quaternion.hpp"

namespace brougham::test {

inline glm::quat to_glm(const Quaternion& q) {
    glm::quat g;
    g.w = q.w;
    g.x = q.x;
    g.y = q.y;
    g.z = q.z;
    return g;
}

inline Quaternion from_glm(const glm::quat& g) {
    return {g.w, g.x, g.y, g.z};
}

inline float max_abs_diff(const Quaternion& a, const Quaternion& b) {
    return std::max(
        {std::fabs(a.w - b.w), std::fabs(a.x - b.x), std::fabs(a.y - b.y), std::fabs(a.z - b.z)});
}

inline float max_abs_diff(glm::vec3 a, glm::vec3 b) {
    const glm::vec3 d = glm::abs(a - b);
    return std::max({d.x, d.y, d.z});
}

template <int C, int R>
float max_abs_diff(const glm::mat<C, R, float>& a, const glm::mat<C, R, float>& b) {
    float m = 0;
    for (int c = 0; c < C; ++c)
        for (int r = 0; r < R; ++r) m = std::max(m, std::fabs(a[c][r] - b[c][r]));
    return m;
}

// Frobenius norm of M·Mᵀ − I: zero exactly for an orthogonal matrix.
inline double orthogonality_error(const glm::mat3& m) {
    double sum = 0;
    for (int r = 0; r < 3; ++r)
        for (int s = 0; s < 3; ++s) {
            double dot = 0; // (M·Mᵀ)[r][s] = row r · row s; m[c][r] is row r, column c
            for (int c = 0; c < 3; ++c) dot += double(m[c][r]) * double(m[c][s]);
            const double e = dot - (r == s ? 1.0 : 0.0);
            sum += e * e;
        }
    return std::sqrt(sum);
}

// Seeded random inputs: the same cases on every run and every machine with libstdc++.
class RandomCases {
public:
    explicit RandomCases(unsigned seed)
        : engine_(seed) {}

    float uniform(float lo, float hi) {
        return std::uniform_real_distribution<float>(lo, hi)(engine_);
    }

    glm::vec3 vec3(float lo = -1, float hi = 1) {
        return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)};
    }

    // A non-zero axis of random direction and length in roughly [0.1, 1.7].
    glm::vec3 axis() {
        for (;;) {
            const glm::vec3 a = vec3();
            if (glm::length(a) > 0.1f) return a;
        }
    }

    // A uniformly distributed unit quaternion (normalized 4D Gaussian).
    Quaternion unit_quaternion() {
        std::normal_distribution<float> n;
        for (;;) {
            const Quaternion q{n(engine_), n(engine_), n(engine_), n(engine_)};
            if (q.norm2() > 1e-4f) return q.normalized();
        }
    }

    // Any quaternion with components in [−1, 1] (not unit length).
    Quaternion quaternion() {
        return {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
    }

private:
    std::mt19937 engine_;
};

inline constexpr int random_cases = 10000; // per randomized test
inline constexpr float glm_tolerance = 1e-5f;

} // namespace brougham::test
