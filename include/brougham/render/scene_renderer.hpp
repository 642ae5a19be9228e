#pragma once
// Draws a loaded scene into a framebuffer: for each object, its matrices, then per material
// range the shader its material names, looked up in the renderer's ShaderRegistry
// (shader_registry.hpp), and one draw on the chosen rasterizer.

#include <memory>

#include <glm/mat3x3.hpp>

#include "brougham/image/image.hpp"
#include "brougham/math/quaternion.hpp"
#include "brougham/raster/draw_call.hpp"
#include "brougham/raster/draw_stats.hpp"
#include "brougham/raster/frame_outputs.hpp"
#include "brougham/raster/framebuffer.hpp"
#include "brougham/raster/reference_hooks.hpp"
#include "brougham/scene/scene.hpp"
#include "brougham/scene/scene_assets.hpp"

namespace brougham {

enum class RasterizerKind { tiled, reference };

// What the framebuffer's colour holds.
enum class ShadingOverride {
    none,   // each object's own material
    normals // every object shows its world normal as (n + 1) / 2 (the `normals` view)
};

// A course exercise's functions in place of brougham's own along the reference rasterizer's
// path (exercises/README.md); null hooks are brougham's own. The tiled rasterizer stays the
// library's: SceneRenderer refuses hooks with it.
struct ReferenceHooks {
    // Each object's rotation matrix from its orientation, in place of Quaternion::to_mat3
    // (exercise 1): world_from_object = T · rotation_matrix(q) · S (times the fit matrix), in
    // the colour and the shadow passes.
    glm::mat3 (*rotation_matrix)(const Quaternion& orientation) = nullptr;
    raster::ReferenceRasterHooks raster; // coverage, interpolation (exercises 2, 3)

    bool any() const { return rotation_matrix || raster.any(); }
};

struct RenderSettings {
    RasterizerKind rasterizer = RasterizerKind::tiled;
    int threads = 0; // tiled only; ≤ 0 = default_thread_count()
    ShadingOverride shading = ShadingOverride::none;
    ReferenceHooks reference_hooks; // reference rasterizer only
};

// The rasterizer's cull mode for a scene object's `cull`.
raster::FaceCull face_cull_of(CullMode mode);

// What a draw of scene object number `index` asks of the rasterizer, whatever its shader: the
// object's cull mode, whether world_from_object mirrors (det < 0, so front faces wind the
// other way), its object id (index + 1; 0 means nothing drawn) and every triangle.
raster::DrawSettings draw_settings_of(const SceneObject& object, const glm::mat4& world_from_object,
                                      std::size_t index);

// A loaded object's world_from_object: its transform times the mesh's fit matrix.
inline glm::mat4 world_from_object_of(const SceneObject& object, const ObjectAssets& loaded) {
    return object.transform.world_from_object() * loaded.object_from_mesh;
}
// The same with the rotation made by `hooks.rotation_matrix` when it is set.
glm::mat4 world_from_object_of(const SceneObject& object, const ObjectAssets& loaded,
                               const ReferenceHooks& hooks);

// The threads a render uses when not told: the CPUs the process may run on (its affinity
// mask, as TBB counts them), lowered to its cgroup's CPU quota rounded up (core/cpu_quota.hpp),
// so a container given 2 CPUs on a 64-core host draws with 2 threads, not 64. At least 1. The
// image does not depend on it (docs/design.md §3).
int default_thread_count();

// The threads the tiled rasterizer uses when asked for `requested` (≤ 0: default_thread_count).
int rasterizer_thread_count(int requested);

// The framebuffer size the scene asks for (after any --width/--height override was applied
// to scene.image).
Framebuffer make_framebuffer(const Scene& scene);

// The frame the scene asks for: its [image] size and samples — or the size and samples of the
// outputs' framebuffer when there is one, which the frame is drawn into as it is — and its
// background (alpha 1).
raster::FrameSpec frame_spec_of(const Scene& scene, const raster::FrameOutputs& outputs);

// What a frame of a scene is resolved into (raster/frame_outputs.hpp): the buffers its caller
// keeps from frame to frame; only those given are made. The image's depth comes from the
// scene's camera, the rgb8 bytes take the scene's exposure.
struct FrameBuffers {
    Framebuffer* framebuffer = nullptr;
    Image* image = nullptr;
    Rgb8Image* rgb8 = nullptr;
};

// The outputs of a frame of `scene` into `buffers`.
raster::FrameOutputs frame_outputs_of(const Scene& scene, const FrameBuffers& buffers);

namespace raster {
class TiledRasterizer;
class ReferenceRasterizer;
} // namespace raster
class ShaderRegistry;

// Draws scenes with one set of settings and one set of shaders, frame after frame. It keeps
// the tiled rasterizer — its threads and its working memory — between frames, so a sequence or
// a benchmark does not pay for them again each frame. One frame at a time.
//
// A material's `shading` names a shader of the renderer's registry (by default the built-in
// ones); a name the registry does not hold is an Error naming the object and the name. The
// normals override draws every object with the built-in normals shader.
class SceneRenderer {
public:
    // Throws std::invalid_argument when settings.reference_hooks are set with the tiled
    // rasterizer, or only one of the two coverage hooks is.
    explicit SceneRenderer(const RenderSettings& settings); // the built-in shaders
    SceneRenderer(const RenderSettings& settings, const ShaderRegistry& shaders); // a copy
    ~SceneRenderer();
    SceneRenderer(SceneRenderer&&) noexcept;
    SceneRenderer& operator=(SceneRenderer&&) noexcept;

    // The settings it draws with, `threads` resolved (default_thread_count() for ≤ 0).
    const RenderSettings& settings() const { return settings_; }
    const ShaderRegistry& shaders() const { return *shaders_; }
    // The rasterizer it keeps, for draws with other shaders (the uv and barycentric views):
    // the tiled one, or (null tiled) the reference one with the settings' hooks, as the
    // settings ask.
    raster::TiledRasterizer* tiled_rasterizer() { return tiled_.get(); }
    raster::ReferenceRasterizer* reference_rasterizer() { return reference_.get(); }

    // One frame: the shadow maps, then every object, shaded as `shading` says (by default as
    // the settings say), from the scene's background into `buffers`. Stats accumulate into
    // `stats`.
    void render(const Scene& scene, const SceneAssets& assets, const FrameBuffers& buffers,
                raster::DrawStats& stats) {
        render(scene, assets, buffers, stats, settings_.shading);
    }
    void render(const Scene& scene, const SceneAssets& assets, const FrameBuffers& buffers,
                raster::DrawStats& stats, ShadingOverride shading);
    // The same into `fb` (the scene's size) alone.
    void render(const Scene& scene, const SceneAssets& assets, Framebuffer& fb,
                raster::DrawStats& stats) {
        render(scene, assets, FrameBuffers{&fb}, stats, settings_.shading);
    }

private:
    RenderSettings settings_;
    std::unique_ptr<const ShaderRegistry> shaders_;
    std::unique_ptr<raster::TiledRasterizer> tiled_;         // null for the reference
    std::unique_ptr<raster::ReferenceRasterizer> reference_; // null for the tiled
};

// One frame with a renderer of its own: SceneRenderer(settings[, shaders]).render(…).
void render_scene(const Scene& scene, const SceneAssets& assets, const RenderSettings& settings,
                  Framebuffer& fb, raster::DrawStats& stats);
void render_scene(const Scene& scene, const SceneAssets& assets, const RenderSettings& settings,
                  const ShaderRegistry& shaders, Framebuffer& fb, raster::DrawStats& stats);

} // namespace brougham
