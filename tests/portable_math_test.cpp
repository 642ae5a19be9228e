#include "brougham/math/portable_math.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

#include <gtest/gtest.h>

using namespace brougham;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr float inff = std::numeric_limits<float>::infinity();

// |got − want| in units in the last place of `want` (a double), from a long double reference.
// x87 long double carries 11 more bits than double and glibc's long double functions have no
// per-CPU variants, so the reference itself is the same on every machine.
double ulps(double got, long double want) {
    const long double ulp =
        std::ldexp(1.0L, std::max(std::ilogb(double(want)), -1022) - 52); // of a double
    return double(std::fabs(static_cast<long double>(got) - want) / ulp);
}

// The float nearest to a long double (correct rounding of a value carrying 64 bits).
float nearest_float(long double x) {
    return float(x);
}

// Log-uniform points over [2^lo, 2^hi], with `count` points per octave.
template <class F>
void for_each_point(int lo, int hi, int count, F&& f) {
    for (int e = lo; e < hi; ++e)
        for (int i = 0; i < count; ++i)
            f(std::ldexp(1.0 + double(i) / count + 0.5 / (count * 7.0), e));
}

} // namespace

// Exact where the answer is exact, and C's values at the edges.
TEST(PortableMath, ExactValuesAndEdges) {
    static_assert(portable::exp2(0.0) == 1.0 && portable::exp2(10.0) == 1024.0);
    static_assert(portable::exp2(-1074.0) == std::numeric_limits<double>::denorm_min());
    static_assert(portable::log2(1.0) == 0.0 && portable::log2(0x1p-1074) == -1074.0);
    static_assert(portable::log2(0x1p1023) == 1023.0);
    static_assert(portable::pow(2.0, 10.0) == 1024.0 && portable::pow(0.25, 0.5) == 0.5);
    static_assert(portable::pow(8.0f, 2.0f) == 64.0f);
    EXPECT_EQ(portable::exp2(1024.0), inf);
    EXPECT_EQ(portable::exp2(-1076.0), 0.0);
    EXPECT_EQ(portable::exp2(-inf), 0.0);
    EXPECT_EQ(portable::exp2(inf), inf);
    EXPECT_TRUE(std::isnan(portable::exp2(std::nan(""))));
    EXPECT_EQ(portable::log2(0.0), -inf);
    EXPECT_EQ(portable::log2(-0.0), -inf);
    EXPECT_EQ(portable::log2(inf), inf);
    EXPECT_TRUE(std::isnan(portable::log2(-1.0)));
    EXPECT_TRUE(std::isnan(portable::log2(std::nan(""))));
    EXPECT_EQ(portable::pow(std::nan(""), 0.0), 1.0);
    EXPECT_EQ(portable::pow(1.0, std::nan("")), 1.0);
    EXPECT_EQ(portable::pow(0.0, 3.0), 0.0);
    EXPECT_EQ(portable::pow(0.0, -3.0), inf);
    EXPECT_EQ(portable::pow(inf, 2.0), inf);
    EXPECT_EQ(portable::pow(inf, -2.0), 0.0);
    EXPECT_EQ(portable::pow(0.5, inf), 0.0);
    EXPECT_EQ(portable::pow(0.5f, 1000.0f), 0.0f);
    EXPECT_EQ(portable::pow(2.0f, 1000.0f), inff);
    EXPECT_TRUE(std::isnan(portable::pow(-2.0, 2.0)));
    EXPECT_TRUE(std::isnan(portable::pow(2.0, std::nan(""))));
}

// The compiler's constant evaluation and the CPU's give the same bits: the sRGB tables are
// baked by the one and checked against the other.
TEST(PortableMath, CompileTimeAndRunTimeAgree) {
    constexpr std::array<double, 8> x{1e-300, 0.0031308, 0.2, 0.5, 0.7071, 1.5, 37.25, 1e300};
    constexpr std::array<double, 8> y{-3.5, 1.0 / 2.4, 2.4, 0.01, 77.0, -1.25, 0.5, 0.001};
    constexpr auto baked = [&] {
        std::array<double, 24> r{};
        for (std::size_t i = 0; i < 8; ++i) {
            r[i] = portable::log2(x[i]);
            r[8 + i] = portable::exp2(y[i] * 9.5);
            r[16 + i] = portable::pow(x[i], y[i]);
        }
        return r;
    }();
    for (std::size_t i = 0; i < 8; ++i) {
        volatile double xi = x[i], yi = y[i]; // evaluated now, by this CPU
        EXPECT_EQ(std::bit_cast<std::uint64_t>(portable::log2(double(xi))),
                  std::bit_cast<std::uint64_t>(baked[i]));
        EXPECT_EQ(std::bit_cast<std::uint64_t>(portable::exp2(double(yi) * 9.5)),
                  std::bit_cast<std::uint64_t>(baked[8 + i]));
        EXPECT_EQ(std::bit_cast<std::uint64_t>(portable::pow(double(xi), double(yi))),
                  std::bit_cast<std::uint64_t>(baked[16 + i]));
    }
}

// Within 3 units in the last place of the double result over the whole double range.
TEST(PortableMath, DoubleLog2AndExp2AreWithinThreeUlps) {
    double worst_log2 = 0, worst_exp2 = 0;
    for_each_point(-1074, 1024, 512, [&](double x) {
        if (x == 1.0) return;
        worst_log2 =
            std::max(worst_log2, ulps(portable::log2(x), std::log2(static_cast<long double>(x))));
    });
    for (int i = -1; i <= 1; i += 2) // near 1, where log2 is small
        for (int k = 1; k < 4096; ++k) {
            const double x = 1.0 + i * k * 0x1p-30;
            worst_log2 = std::max(worst_log2,
                                  ulps(portable::log2(x), std::log2(static_cast<long double>(x))));
        }
    for (double t = -1022.0; t < 1024.0; t += 0.0078125 * 3.01)
        worst_exp2 =
            std::max(worst_exp2, ulps(portable::exp2(t), std::exp2(static_cast<long double>(t))));
    EXPECT_LE(worst_log2, 3.0);
    EXPECT_LE(worst_exp2, 3.0);
    std::printf("worst: log2 %.2f ulps, exp2 %.2f ulps\n", worst_log2, worst_exp2);
}

// The sRGB curve's powers: relative error below 2^-46 (a few dozen double ulps: the product
// y · log2 x carries log2's error times |y|).
TEST(PortableMath, DoublePowIsCloseOverTheSrgbRange) {
    double worst = 0;
    for (const double y : {1.0 / 2.4, 2.4})
        for_each_point(-12, 0, 4096, [&](double x) {
            const long double want =
                std::pow(static_cast<long double>(x), static_cast<long double>(y));
            const double got = portable::pow(x, y);
            worst = std::max(worst, double(std::fabs(static_cast<long double>(got) - want) / want));
        });
    EXPECT_LT(worst, 0x1p-46);
    std::printf("worst relative error: 2^%.1f\n", std::log2(worst));
}

// The float forms round the double once: within one float ulp of the correctly rounded
// result everywhere, equal to it nearly everywhere, and as close to glibc's float functions
// (themselves correctly rounded almost everywhere, but with per-CPU variants).
TEST(PortableMath, FloatFormsMatchCorrectRoundingAndLibm) {
    int checked = 0, off_correct = 0, off_libm = 0, libm_off_correct = 0;
    const auto check = [&](float got, long double exact, float libm) {
        const float want = nearest_float(exact);
        ++checked;
        if (got != want) {
            ++off_correct;
            EXPECT_LE(std::fabs(double(got) - double(want)),
                      double(std::nextafter(want, inff) - want))
                << got << " vs " << want;
        }
        if (got != libm) {
            ++off_libm;
            EXPECT_LE(std::fabs(double(got) - double(libm)),
                      double(std::nextafter(libm, inff) - libm))
                << got << " vs libm " << libm;
        }
        if (libm != want) ++libm_off_correct;
    };
    // Blinn-Phong's highlight: n·h in (0, 1], shininess from 1 to 1000.
    for (int i = 1; i <= 2000; ++i) {
        const float n_dot_h = float(i) / 2000.0f;
        for (const float shininess : {1.0f, 2.5f, 8.0f, 32.0f, 96.078431f, 250.0f, 1000.0f})
            check(portable::pow(n_dot_h, shininess),
                  std::pow(static_cast<long double>(n_dot_h), static_cast<long double>(shininess)),
                  std::pow(n_dot_h, shininess));
    }
    // The texture's level of detail: log2 of a footprint from 1 to 2^14 texels.
    for (int i = 0; i < 60000; ++i) {
        const float rho = std::ldexp(1.0f + float(i % 1000) / 1000.0f, i / 1000 % 14);
        check(portable::log2(rho), std::log2(static_cast<long double>(rho)), std::log2(rho));
    }
    // The exposure factor.
    for (int i = -2000; i <= 2000; ++i) {
        const float stops = float(i) / 100.0f;
        check(portable::exp2(stops), std::exp2(static_cast<long double>(stops)), std::exp2(stops));
    }
    EXPECT_LE(off_correct, checked / 10000) << "of " << checked;
    // Where the two differ, it is libm's float that is not the correctly rounded one.
    EXPECT_LE(off_libm, libm_off_correct + off_correct) << "of " << checked;
    EXPECT_LE(off_libm, checked / 500) << "of " << checked;
    std::printf("%d values: %d not correctly rounded, %d different from libm (libm: %d not "
                "correctly rounded)\n",
                checked, off_correct, off_libm, libm_off_correct);
}
