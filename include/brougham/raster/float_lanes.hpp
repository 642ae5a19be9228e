#pragma once
// W floats that are computed together, one per lane: what a span of fragments
// (raster/shader.hpp) holds per varying, and what a span shader computes with. Written like a
// float — `sqrt((x * x + y * y) + z * z)`, `select(0.0f < d, d, 0.0f)` — and kept in SIMD
// registers as a GCC vector (W = 4: one SSE register; W = 8: one AVX register).
//
// Every operation is lane-wise and exactly the IEEE 754 operation a float would do (+ − × ÷,
// sqrt, negation, comparison), so lane i of a computation has the bits of the same computation
// on floats: a span shader that writes its one-fragment code's expressions in the same order
// gets the same bits at every width and on every instruction set. There is no FMA (the build
// contracts nothing: -ffp-contract=off), no approximate reciprocal and no operation across
// lanes. `min`/`max` are left out on purpose: std::max(0.0f, d) is `0 < d ? d : 0`, a
// select, and the select says which operand a NaN or a signed zero gives.
//
// The instruction set is the caller's: these are inline functions, compiled into whatever
// calls them, so the span code the tiled rasterizer compiles per SIMD target
// (raster/detail/tier_loops.hpp) uses that target's instructions.

#include <cstdint>
#include <cstring>

namespace brougham::raster {

namespace detail {

// GCC vector types by lane count (a vector_size that depends on a template parameter is not
// accepted, hence one specialization each).
template <int W>
struct LaneVectors;
template <>
struct LaneVectors<4> {
    typedef float Float __attribute__((vector_size(16)));
    typedef std::int32_t Int __attribute__((vector_size(16)));
};
template <>
struct LaneVectors<8> {
    typedef float Float __attribute__((vector_size(32)));
    typedef std::int32_t Int __attribute__((vector_size(32)));
};

} // namespace detail

// Which lanes a comparison holds for: lane i is all ones or all zeros.
template <int W>
struct LaneMask {
    typename detail::LaneVectors<W>::Int lanes;

    // Bit i set for lane i.
    std::uint32_t bits() const {
        std::uint32_t b = 0;
        for (int i = 0; i < W; ++i) b |= std::uint32_t(lanes[i] != 0) << i;
        return b;
    }
    friend LaneMask operator&(const LaneMask& p, const LaneMask& q) { return {p.lanes & q.lanes}; }
    friend LaneMask operator|(const LaneMask& p, const LaneMask& q) { return {p.lanes | q.lanes}; }
    friend LaneMask operator!(const LaneMask& p) { return {~p.lanes}; }
};

template <int W>
class FloatLanes {
public:
    using Vector = typename detail::LaneVectors<W>::Float;
    static constexpr int width = W;

    FloatLanes() = default; // uninitialized, as a float
    // Every lane x (implicit, as a float converts: `lanes * 2.0f`, `select(m, d, 0.0f)`).
    FloatLanes(float x)
        : v_(broadcast(x)) {}

    static FloatLanes load(const float* p) {
        FloatLanes r;
        std::memcpy(&r.v_, p, sizeof r.v_);
        return r;
    }
    void store(float* p) const { std::memcpy(p, &v_, sizeof v_); }

    // Lane i holds float(i).
    static FloatLanes lane_index() {
        FloatLanes r;
        for (int i = 0; i < W; ++i) r.v_[i] = float(i);
        return r;
    }

    float operator[](int i) const { return v_[i]; }
    void set(int i, float x) { v_[i] = x; }

    friend FloatLanes operator+(const FloatLanes& p, const FloatLanes& q) {
        return of(p.v_ + q.v_);
    }
    friend FloatLanes operator-(const FloatLanes& p, const FloatLanes& q) {
        return of(p.v_ - q.v_);
    }
    friend FloatLanes operator*(const FloatLanes& p, const FloatLanes& q) {
        return of(p.v_ * q.v_);
    }
    friend FloatLanes operator/(const FloatLanes& p, const FloatLanes& q) {
        return of(p.v_ / q.v_);
    }
    friend FloatLanes operator-(const FloatLanes& p) { return of(-p.v_); } // flips the sign bit
    FloatLanes& operator+=(const FloatLanes& q) { return *this = *this + q; }
    FloatLanes& operator-=(const FloatLanes& q) { return *this = *this - q; }
    FloatLanes& operator*=(const FloatLanes& q) { return *this = *this * q; }
    FloatLanes& operator/=(const FloatLanes& q) { return *this = *this / q; }

    friend LaneMask<W> operator<(const FloatLanes& p, const FloatLanes& q) { return {p.v_ < q.v_}; }
    friend LaneMask<W> operator>(const FloatLanes& p, const FloatLanes& q) { return {p.v_ > q.v_}; }
    friend LaneMask<W> operator<=(const FloatLanes& p, const FloatLanes& q) {
        return {p.v_ <= q.v_};
    }
    friend LaneMask<W> operator>=(const FloatLanes& p, const FloatLanes& q) {
        return {p.v_ >= q.v_};
    }

    // Lane i of `if_true` where the mask holds, else of `if_false`: the lane form of `m ? t : f`.
    friend FloatLanes select(const LaneMask<W>& m, const FloatLanes& if_true,
                             const FloatLanes& if_false) {
        return of(m.lanes ? if_true.v_ : if_false.v_);
    }
    // The IEEE square root of every lane (std::sqrt's bits; the build has -fno-math-errno).
    friend FloatLanes sqrt(const FloatLanes& p) {
        FloatLanes r;
        for (int i = 0; i < W; ++i) r.v_[i] = __builtin_sqrtf(p.v_[i]);
        return r;
    }

private:
    static FloatLanes of(const Vector& v) {
        FloatLanes r;
        r.v_ = v;
        return r;
    }
    // Lane 0 shuffled into every lane. (A braced list of W copies is the obvious form, but
    // GCC splits it into halves built lane by lane when it inlines it into AVX code.)
    static Vector broadcast(float x) {
        Vector v = {};
        v[0] = x;
        if constexpr (W == 4)
            return __builtin_shufflevector(v, v, 0, 0, 0, 0);
        else
            return __builtin_shufflevector(v, v, 0, 0, 0, 0, 0, 0, 0, 0);
    }

    Vector v_;
};

} // namespace brougham::raster
