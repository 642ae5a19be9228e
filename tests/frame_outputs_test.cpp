// A frame's size and outputs (raster/frame_outputs.hpp): a frame whose size set-up's fixed-point
// range does not cover (raster/fixed_point.hpp) is refused before anything is recorded, and the
// rasterizer stays ready for the next frame.

#include <stdexcept>

#include <gtest/gtest.h>

#include "brougham/image/image.hpp"
#include "brougham/raster/frame_outputs.hpp"
#include "brougham/raster/tiled_rasterizer.hpp"

namespace brougham::raster {
namespace {

TEST(FrameOutputs, AFrameOutsideTheFixedPointRangeIsRefused) {
    TiledRasterizer rasterizer(1);
    const FrameOutputs none;
    for (const FrameSpec spec :
         {FrameSpec{0, 8}, FrameSpec{8, -1}, FrameSpec{max_image_side + 1, 8},
          FrameSpec{8, 1 << 30}, FrameSpec{8, 8, 2}})
        EXPECT_THROW(rasterizer.begin_frame(spec, none), std::invalid_argument)
            << spec.width << "×" << spec.height << ", " << spec.samples << " samples";
    DrawStats stats;
    EXPECT_NO_THROW(rasterizer.begin_frame(FrameSpec{max_image_side, 1}, none));
    EXPECT_NO_THROW(rasterizer.end_frame(stats));
}

} // namespace
} // namespace brougham::raster
