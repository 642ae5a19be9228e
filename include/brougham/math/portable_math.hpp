#pragma once
// exp2, log2 and pow that give the same bits on every x86-64 CPU, at run time and at compile
// time alike.
//
// glibc's libm picks an implementation per CPU when the process starts (an IFUNC): on a CPU
// with FMA, pow and powf run a variant built with fused multiply-adds, whose last bit can
// differ from the SSE2 variant's. Every value that reaches an output image — the specular
// highlight, a texture's level of detail, the sRGB tables, the exposure factor — therefore goes
// through these functions instead: a fixed sequence of IEEE double additions, multiplications
// and one division, with no FMA (the build passes -ffp-contract=off) and no table, so every
// CPU, every SIMD width that repeats the sequence lane by lane, and the compiler's own
// constant evaluation round each step the same way.
//
// Accuracy: the double functions are within a few units in the last place of the exact
// result over their whole range (tests/portable_math_test.cpp bounds them against long
// double); the float ones evaluate in double and round once, so they are correctly rounded
// except where the exact result lies within about 2^-40 of a float rounding boundary, and they
// agree with glibc's correctly-rounding float functions almost everywhere.
//
//   log2(x) = e + log2(m),  x = m · 2^e with m in [√½, √2);
//             log2(m) = (2 / ln 2) · atanh(s), s = (m − 1) / (m + 1), |s| ≤ 0.172, by the odd
//             series s + s³/3 + … + s²¹/21 (the first term left out is below 2^-60 of s);
//   exp2(t) = 2^n · 2^f,    n = t rounded to the nearest integer, f = t − n in [−½, ½]
//             (exact); 2^f by its Taylor series in f to degree 13 (the rest is below 2^-57);
//   pow(x, y) = exp2(y · log2(x)) for x > 0.

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace brougham::portable {

namespace detail {

inline constexpr double ln2 = 0x1.62e42fefa39efp-1;          // ln 2, rounded to double
inline constexpr double two_over_ln2 = 0x1.71547652b82fep+1; // 2 / ln 2
inline constexpr double sqrt2 = 0x1.6a09e667f3bcdp+0;        // √2
inline constexpr double round_to_integer = 0x1.8p52;         // 1.5 · 2^52
inline constexpr std::uint64_t mantissa_bits = (std::uint64_t(1) << 52) - 1;

// 1/3, 1/5, …, 1/21: the atanh series after its first term, in s².
inline constexpr std::array<double, 10> atanh_coefficients{
    1.0 / 3, 1.0 / 5, 1.0 / 7, 1.0 / 9, 1.0 / 11, 1.0 / 13, 1.0 / 15, 1.0 / 17, 1.0 / 19, 1.0 / 21};

// (ln 2)^k / k!, k = 0..13: 2^f = Σ c_k f^k. Each is made from the previous one by one
// multiplication and one division, in double, by the compiler.
inline constexpr std::array<double, 14> exp2_coefficients = [] {
    std::array<double, 14> c{};
    c[0] = 1.0;
    for (int k = 1; k < 14; ++k) c[std::size_t(k)] = c[std::size_t(k - 1)] * ln2 / double(k);
    return c;
}();

// 2^n as a double, for n in [−1022, 1023].
constexpr double power_of_two(int n) {
    return std::bit_cast<double>(std::uint64_t(n + 1023) << 52);
}

} // namespace detail

// log2 of a double: −inf at ±0, NaN below 0 and at NaN, +inf at +inf.
constexpr double log2(double x) {
    if (!(x > 0.0))
        return x == 0.0 ? -std::numeric_limits<double>::infinity()
                        : std::numeric_limits<double>::quiet_NaN();
    if (x == std::numeric_limits<double>::infinity()) return x;
    int exponent = 0;
    if (x < std::numeric_limits<double>::min()) { // subnormal: scale into the normal range
        x *= 0x1p54;
        exponent = -54;
    }
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
    exponent += int(bits >> 52) - 1023;
    double m = std::bit_cast<double>((bits & detail::mantissa_bits) | (std::uint64_t(1023) << 52));
    if (m > detail::sqrt2) { // [√2, 2) → [√½, 1): halving is exact
        m *= 0.5;
        exponent += 1;
    }
    const double s = (m - 1.0) / (m + 1.0); // m − 1 is exact (Sterbenz)
    const double s2 = s * s;
    double p = detail::atanh_coefficients[9];
    for (int k = 8; k >= 0; --k) p = p * s2 + detail::atanh_coefficients[std::size_t(k)];
    const double t = s * detail::two_over_ln2;
    return double(exponent) + (t + t * (s2 * p));
}

// 2^t for a double: +inf above the double range, +0 below its smallest subnormal, NaN at NaN.
constexpr double exp2(double t) {
    if (!(t == t)) return t;
    if (t >= 1024.0) return std::numeric_limits<double>::infinity();
    if (t < -1075.0) return 0.0;
    // The nearest integer (ties to even) by the 1.5 · 2^52 addition: |t| ≤ 1075 fits.
    const double n = (t + detail::round_to_integer) - detail::round_to_integer;
    const double f = t - n; // exact: t and n are within ½ of each other
    double p = detail::exp2_coefficients[13];
    for (int k = 12; k >= 0; --k) p = p * f + detail::exp2_coefficients[std::size_t(k)];
    const int e = int(n);
    if (e > 1023) return p * detail::power_of_two(1023) * 2.0;
    if (e < -1022) return p * detail::power_of_two(e + 54) * 0x1p-54; // one rounding, to subnormal
    return p * detail::power_of_two(e);
}

// x^y for x ≥ 0 as exp2(y · log2 x), with C's values at the edges: x^0 = 1 and 1^y = 1 for
// every y (NaN too), 0^y = 0 for y > 0 and +inf for y < 0, inf^y = inf for y > 0 and 0 for
// y < 0. A negative x gives NaN, even for an integer y (unlike std::pow): the renderer raises
// only non-negative values to powers.
constexpr double pow(double x, double y) {
    if (y == 0.0 || x == 1.0) return 1.0;
    if (!(x == x) || !(y == y) || x < 0.0) return std::numeric_limits<double>::quiet_NaN();
    if (x == 0.0) return y > 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
    return exp2(y * log2(x));
}

// The float forms evaluate in double and round once.
constexpr float log2(float x) {
    return float(log2(double(x)));
}
constexpr float exp2(float t) {
    return float(exp2(double(t)));
}
constexpr float pow(float x, float y) {
    return float(pow(double(x), double(y)));
}

} // namespace brougham::portable
