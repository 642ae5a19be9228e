#include "brougham/frames/frame_render.hpp"

#include "brougham/scene/animation.hpp"

namespace brougham {

Scene draw_frame(View view, const Scene& scene, const SceneAssets& assets, SceneRenderer& renderer,
                 int frame, const FrameBuffers& buffers, raster::DrawStats& stats) {
    Scene posed = scene_at_frame(scene, frame);
    render_view(view, posed, assets, renderer, buffers, stats);
    if (Image* image = buffers.image) {
        image->exposure = posed.image.exposure;
        image->scene_path = posed.file.string();
    }
    return posed;
}

} // namespace brougham
