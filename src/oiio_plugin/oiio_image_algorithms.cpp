// The two ImageBufAlgo operations `compare` and the difference heatmap use.

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "image/oiio_plugin.hpp"

namespace brougham::oiio_plugin {

CompareStats compare(const float* a, const float* b, int width, int height, int channels,
                     float fail, float warn) {
    const OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::FLOAT);
    const OIIO::ImageBuf buf_a(spec, const_cast<float*>(a)), buf_b(spec, const_cast<float*>(b));
    const OIIO::ImageBufAlgo::CompareResults r =
        OIIO::ImageBufAlgo::compare(buf_a, buf_b, fail, warn);
    return {r.meanerror,          r.rms_error,         r.PSNR, r.maxerror, r.maxx, r.maxy, r.maxc,
            std::size_t(r.nfail), std::size_t(r.nwarn)};
}

bool color_map(const float* values, int width, int height, const std::string& map, float* rgb,
               std::string& error) {
    const OIIO::ImageSpec spec(width, height, 1, OIIO::TypeDesc::FLOAT);
    const OIIO::ImageBuf positions(spec, const_cast<float*>(values));
    const OIIO::ImageBuf colored = OIIO::ImageBufAlgo::color_map(positions, 0, map);
    if (colored.has_error() || colored.nchannels() != 3) {
        error = colored.geterror();
        return false;
    }
    colored.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, rgb);
    return true;
}

} // namespace brougham::oiio_plugin
