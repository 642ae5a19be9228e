// encode_srgb_rgba (brougham/image/srgb.hpp), the resolve's encode of a tile row, as a SIMD
// kernel at the widest width the CPU has: compiled once per target by Highway (as
// raster/tile_kernels.cpp is: foreach_target.h includes this file again for each target, and
// only the code between HWY_BEFORE_NAMESPACE and HWY_AFTER_NAMESPACE is compiled for it) and
// dispatched at run time (brougham/raster/simd_target.hpp). Every target gives the bytes of
// the scalar encode_srgb_with (srgb_encode_table.hpp): one IEEE multiply by the scale per
// component (no FMA), the same compares, and the same table read, as a gather.

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "image/srgb_encode_kernel.cpp"
#include <hwy/foreach_target.h> // must come before highway.h

#include <hwy/highway.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>

#include <glm/vec4.hpp>

#include "brougham/image/srgb.hpp"
#include "image/srgb_encode_table.hpp"

HWY_BEFORE_NAMESPACE();
namespace brougham {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// encode_srgb_with in every lane: the codes as 32-bit integers. Adds the NaN lanes to `nans`.
template <class DF>
HWY_INLINE hn::Vec<hn::RebindToSigned<DF>> encode_lanes(DF df, hn::Vec<DF> linear,
                                                        std::size_t& nans) {
    const hn::RebindToSigned<DF> di;
    const SrgbEncodeTable& table = srgb_encode_table;
    nans += hn::CountTrue(df, hn::Ne(linear, linear));
    const auto saturated = hn::RebindMask(di, hn::Ge(linear, hn::Set(df, 1.0f)));
    // (0, 1): the lanes the table encodes (a NaN compares false).
    const auto inside = hn::AndNot(saturated, hn::RebindMask(di, hn::Gt(linear, hn::Zero(df))));
    // No lane to look up (a background of black or of saturated colour): no gathers.
    if (hn::AllFalse(di, inside)) return hn::IfThenElseZero(saturated, hn::Set(di, 255));
    // The bucket of each lane inside; bucket 0 for the others keeps every read in the table.
    const auto bits = hn::BitCast(di, linear);
    const auto bucket = hn::IfThenElseZero(inside, hn::ShiftRight<srgb_bucket_shift>(bits));
    const auto entry =
        hn::GatherIndex(di, reinterpret_cast<const std::int32_t*>(table.buckets.data()), bucket);
    // The entry's code, plus one from the low bits of its step up (all values below 2^25).
    const auto code = hn::ShiftRight<srgb_code_shift>(entry);
    const auto below_step = hn::Lt(hn::And(bits, hn::Set(di, std::int32_t(srgb_low_mask))),
                                   hn::And(entry, hn::Set(di, std::int32_t(srgb_step_mask))));
    const auto step = hn::IfThenZeroElse(below_step, hn::Set(di, 1));
    return hn::IfThenElse(saturated, hn::Set(di, 255),
                          hn::IfThenElseZero(inside, hn::Add(code, step)));
}

// `count` colours of 4 floats from `rgba` into 3 · count bytes at `out`.
std::size_t EncodeSrgbRgbaRows(const float* rgba, std::size_t count, float scale,
                               std::uint8_t* out) {
    const hn::ScalableTag<float> df;
    const hn::Rebind<std::uint8_t, decltype(df)> d8;
    const std::size_t lanes = hn::Lanes(df);
    const auto scale_lanes = hn::Set(df, scale);
    std::size_t nans = 0, i = 0;
    for (; i + lanes <= count; i += lanes) {
        hn::Vec<decltype(df)> r, g, b, a;
        hn::LoadInterleaved4(df, rgba + 4 * i, r, g, b, a);
        const auto r8 = hn::DemoteTo(d8, encode_lanes(df, hn::Mul(r, scale_lanes), nans));
        const auto g8 = hn::DemoteTo(d8, encode_lanes(df, hn::Mul(g, scale_lanes), nans));
        const auto b8 = hn::DemoteTo(d8, encode_lanes(df, hn::Mul(b, scale_lanes), nans));
        hn::StoreInterleaved3(r8, g8, b8, d8, out + 3 * i);
    }
    for (; i < count; ++i)
        for (std::size_t c = 0; c < 3; ++c) {
            const float value = rgba[4 * i + c] * scale;
            nans += std::isnan(value);
            out[3 * i + c] = encode_srgb_with(srgb_encode_table, value);
        }
    return nans;
}

} // namespace HWY_NAMESPACE
} // namespace brougham
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace brougham {

HWY_EXPORT(EncodeSrgbRgbaRows);

std::size_t encode_srgb_rgba(std::span<const glm::vec4> colors, float scale,
                             std::span<std::uint8_t> out) {
    if (out.size() != colors.size() * 3)
        throw std::invalid_argument("encode_srgb_rgba: output must hold 3 bytes per colour");
    static_assert(sizeof(glm::vec4) == 4 * sizeof(float));
    return HWY_DYNAMIC_DISPATCH(EncodeSrgbRgbaRows)(reinterpret_cast<const float*>(colors.data()),
                                                    colors.size(), scale, out.data());
}

} // namespace brougham
#endif
