// Uses brougham's public API from the installed package, the way another program would:
//  1. the quaternion and camera maths: orients an object with the tutorial's incremental rule,
//     places a camera and projects the object's corner;
//  2. a whole render: parse_scene_file → load_scene_assets → render_scene → resolve_framebuffer
//     → write_image, of a scene given on the command line or, without one, of a small scene
//     (a unit cube under a light) it writes into a scratch folder itself; then it reads the
//     picture back through the OpenImageIO plugin and prints where that was loaded from.
// Prints what it did and exits 0 when the numbers and the picture are what they should be
// (non-zero otherwise), so CI can run it:  brougham_consumer [SCENE.toml [OUT.png]]
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <brougham/assets/mesh_cache.hpp>
#include <brougham/core/diagnostics.hpp>
#include <brougham/image/image_io.hpp>
#include <brougham/math/camera.hpp>
#include <brougham/math/quaternion.hpp>
#include <brougham/math/transform.hpp>
#include <brougham/raster/resolve.hpp>
#include <brougham/render/scene_renderer.hpp>
#include <brougham/scene/scene.hpp>
#include <brougham/scene/scene_assets.hpp>
#include <brougham/scene/scene_parser.hpp>

namespace {

// A cube turned 30° about y and 20° about x, lit from the upper left, 160 × 120.
void write_demo_scene(const std::filesystem::path& folder) {
    std::filesystem::create_directories(folder);
    std::ofstream(folder / "cube.obj") << R"(v -1 -1 -1
v 1 -1 -1
v 1 1 -1
v -1 1 -1
v -1 -1 1
v 1 -1 1
v 1 1 1
v -1 1 1
f 1 4 3 2
f 5 6 7 8
f 1 5 8 4
f 2 3 7 6
f 4 8 7 3
f 1 2 6 5
)";
    std::ofstream(folder / "demo.toml") << R"([image]
width = 160
height = 120
background = [0.0, 0.0, 0.0]

[camera]
position = [0.0, 0.0, 6.0]
look_at = [0.0, 0.0, 0.0]

[[light]]
type = "directional"
direction = [0.5, -0.7, -1.0]

[[object]]
mesh = "cube.obj"
orientation = [ { axis = [0, 1, 0], angle = 30 }, { axis = [1, 0, 0], angle = 20 } ]
normals = "flat"
)";
}

// Renders `scene_file` to `output` through the library; returns whether the centre is lit.
bool render(const std::filesystem::path& scene_file, const std::filesystem::path& output) {
    brougham::Diagnostics diagnostics;
    const brougham::Scene scene = brougham::parse_scene_file(scene_file, diagnostics);
    brougham::MeshCache cache;
    const brougham::SceneAssets assets = brougham::load_scene_assets(scene, cache, diagnostics);
    for (const std::string& w : diagnostics.warnings())
        std::fprintf(stderr, "warning: %s\n", w.c_str());

    brougham::Framebuffer fb = brougham::make_framebuffer(scene);
    brougham::raster::DrawStats stats;
    brougham::render_scene(scene, assets, brougham::RenderSettings{}, fb, stats);
    brougham::Image image = brougham::resolve_framebuffer(fb, scene.camera);
    image.exposure = scene.image.exposure;
    brougham::write_image(image, output);

    const std::size_t centre = image.pixel_count() / 2 + std::size_t(image.width) / 2;
    std::printf("rendered %s -> %s: %dx%d, %zu triangles in, centre coverage %.2f, depth %.3f\n",
                scene_file.string().c_str(), output.string().c_str(), image.width, image.height,
                std::size_t(stats.triangles_in), image.coverage[centre], image.depth[centre]);
    const brougham::FloatImage written = brougham::read_image(output);
    // Reading goes through the OpenImageIO plugin: the installed package's, found through the
    // run path the package gives this program (src/image/oiio_plugin.hpp).
    std::printf("OpenImageIO plugin: %s\n", brougham::image_plugin_path().string().c_str());
    return written.width == image.width && image.coverage[centre] == 1.0f &&
           std::isfinite(image.depth[centre]);
}

} // namespace

int main(int argc, char** argv) {
    bool rendered = false;
    try {
        const std::filesystem::path scratch =
            std::filesystem::temp_directory_path() / "brougham_consumer";
        if (argc < 2) write_demo_scene(scratch);
        const std::filesystem::path scene = argc >= 2 ? argv[1] : scratch / "demo.toml";
        const std::filesystem::path output = argc >= 3 ? argv[2] : scratch / "demo.png";
        rendered = render(scene, output);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "brougham_consumer: %s\n", e.what());
        return 1;
    }

    using brougham::Camera;
    using brougham::Quaternion;
    constexpr float pi = std::numbers::pi_v<float>;

    // 90 steps of 1° about +y, the tutorial's `total = local * total`, renormalized as it drifts.
    const Quaternion local = Quaternion::from_axis_angle({0, 1, 0}, pi / 180);
    Quaternion total = Quaternion::identity();
    for (int i = 0; i < 90; ++i) {
        total = local * total;
        total.renormalize_if_needed(1e-5f);
    }
    // A quarter turn about y takes +x to −z.
    const glm::vec3 x_turned = total.rotate({1, 0, 0});
    std::printf("orientation (w, x, y, z) = (%.6f, %.6f, %.6f, %.6f); +x -> (%.6f, %.6f, %.6f)\n",
                total.w, total.x, total.y, total.z, x_turned.x, x_turned.y, x_turned.z);

    brougham::Transform object;
    object.orientation = total;
    object.position = {0, 0, -1};

    const Camera camera = Camera::look_at({0, 0, 4}, {0, 0, 0}, {0, 1, 0});
    const float aspect = 16.0f / 9.0f;
    const glm::vec4 clip =
        camera.clip_from_world(aspect) * object.world_from_object() * glm::vec4(1, 0, 0, 1);
    // The corner lands at world (0, 0, −2): 6 units straight ahead, so at the image centre.
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    std::printf("object +x corner in NDC: (%.6f, %.6f, %.6f)\n", ndc.x, ndc.y, ndc.z);

    const bool ok = rendered && std::fabs(x_turned.z + 1) < 1e-4f && std::fabs(ndc.x) < 1e-4f &&
                    std::fabs(ndc.y) < 1e-4f && ndc.z > -1 && ndc.z < 1;
    std::printf("%s\n", ok ? "ok" : "WRONG");
    return ok ? 0 : 1;
}
