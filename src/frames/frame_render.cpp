#include "brougham/frames/frame_render.hpp"

#include <cstdio>
#include <fstream>
#include <iterator>

#include "brougham/core/build_info.hpp"
#include "brougham/core/diagnostics.hpp"
#include "brougham/core/hash.hpp"
#include "brougham/core/version.hpp"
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

ImageMetadata frame_metadata(const RenderSettings& settings, const std::string& scene_hash) {
    return {{"Software", std::string("brougham ") + version},
            {"brougham:rasterizer",
             settings.rasterizer == RasterizerKind::reference ? "reference" : "tiled"},
            {"brougham:simd", simd_target},
            {"brougham:scene-hash", scene_hash}};
}

std::string scene_hash(const Scene& scene, std::span<const std::string> overrides, View view) {
    std::ifstream in(scene.file, std::ios::binary);
    if (!in) throw Error(FileLoc{scene.file.string()}, "cannot read the scene file");
    const std::string text{std::istreambuf_iterator<char>(in), {}};
    // Each piece ends in a NUL, so pieces cannot run into one another.
    std::uint64_t h = fnv1a64(std::string_view("brougham scene hash 1\0", 22));
    h = fnv1a64(text, h);
    h = fnv1a64(std::string_view("\0", 1), h);
    for (const std::string& o : overrides) h = fnv1a64(o + '\0', h);
    h = fnv1a64(std::to_string(scene.image.width) + "x" + std::to_string(scene.image.height) +
                    '\0' + view_name(view) + '\0',
                h);
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    return std::string("fnv1a64:") + hex;
}

} // namespace brougham
