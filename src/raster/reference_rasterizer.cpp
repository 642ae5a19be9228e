#include "brougham/raster/reference_rasterizer.hpp"

#include "brougham/raster/resolve.hpp"

namespace brougham::raster {

void ReferenceRasterizer::begin_frame(const FrameSpec& spec, const FrameOutputs& outputs) {
    if (frame_) throw std::logic_error("ReferenceRasterizer::begin_frame: a frame is open");
    size_outputs(spec, outputs);
    spec_ = spec;
    outputs_ = outputs;
    if (outputs.framebuffer) {
        frame_ = outputs.framebuffer;
    } else {
        if (!own_ || own_->width() != spec.width || own_->height() != spec.height ||
            own_->samples() != spec.samples)
            own_ = std::make_unique<Framebuffer>(spec.width, spec.height, spec.samples);
        frame_ = own_.get();
    }
    frame_->clear(spec.background);
}

void ReferenceRasterizer::end_frame(DrawStats& stats) {
    if (!frame_) throw std::logic_error("ReferenceRasterizer::end_frame: no frame begun");
    Stopwatch timer;
    const IeeeFloatScope ieee;
    const std::size_t nans = resolve_outputs(*frame_, outputs_, 1);
    finish_outputs(spec_, outputs_, nans);
    stats.ms_resolve += timer.lap_ms();
    frame_ = nullptr;
}

} // namespace brougham::raster
