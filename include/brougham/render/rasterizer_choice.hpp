#pragma once
// The one place that turns a renderer's RasterizerKind into a rasterizer to draw with.
//
// Draws are templates over the shader (raster/shader.hpp), so they cannot go through a virtual
// rasterizer; instead the caller passes a generic callable, instantiated once for each kind.

#include "brougham/raster/reference_rasterizer.hpp"
#include "brougham/raster/tiled_rasterizer.hpp"
#include "brougham/render/scene_renderer.hpp"

namespace brougham {

// Calls draw(rasterizer) with the rasterizer `renderer`'s settings chose and it keeps: the
// tiled one (its threads and working memory) or the reference one (its framebuffer, and the
// settings' hooks, none by default).
template <class Draw>
void with_chosen_rasterizer(SceneRenderer& renderer, Draw&& draw) {
    if (raster::TiledRasterizer* tiled = renderer.tiled_rasterizer()) {
        draw(*tiled);
        return;
    }
    draw(*renderer.reference_rasterizer());
}

} // namespace brougham
