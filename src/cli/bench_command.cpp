// `brougham bench SCENE.toml [--repeat N] [--threads N] [--width W --height H]
//  [--rasterizer tiled|reference]`: load once, one warm-up frame, N timed frames
// (clear + draw + resolve), one JSON line of timings on stdout.

#include <iostream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include <CLI/CLI.hpp>

#include "brougham/assets/mesh_cache.hpp"
#include "brougham/core/stopwatch.hpp"
#include "brougham/frames/frame_benchmark.hpp"
#include "brougham/raster/framebuffer.hpp"
#include "brougham/raster/simd_target.hpp"
#include "brougham/render/scene_renderer.hpp"
#include "brougham/render/shader_registry.hpp"
#include "brougham/scene/scene.hpp"
#include "brougham/scene/scene_assets.hpp"
#include "brougham/scene/scene_parser.hpp"
#include "cli/command.hpp"
#include "cli/console.hpp"
#include "cli/render_options.hpp"

namespace brougham::cli {

namespace {

struct BenchOptions {
    std::filesystem::path scene;
    int repeat = 20;
    int threads = 0;
    int width = 0, height = 0; // 0: the scene's
    RasterizerKind rasterizer = RasterizerKind::tiled;
    std::vector<std::string> overrides;
    Verbosity verbosity = Verbosity::normal;
};

// Bytes the loaded meshes hold (each shared mesh once): the "mesh data" of the peak-memory
// target, peak ≤ 2 × (mesh + framebuffers) (bench/RESULTS.md).
std::size_t mesh_bytes(const SceneAssets& assets) {
    std::set<const Mesh*> seen;
    std::size_t bytes = 0;
    for (const ObjectAssets& object : assets.objects) {
        const Mesh* m = object.mesh.get();
        if (!seen.insert(m).second) continue;
        bytes += m->positions.size() * sizeof(glm::vec3) + m->normals.size() * sizeof(glm::vec3) +
                 m->uvs.size() * sizeof(glm::vec2) + m->colors.size() * sizeof(glm::vec3) +
                 m->indices.size() * sizeof(std::uint32_t) +
                 m->position_ids.size() * sizeof(std::uint32_t);
    }
    return bytes;
}

int run_bench(const BenchOptions& options, const ShaderRegistry& shaders) {
    const Stopwatch start;
    Console console(options.verbosity);
    Diagnostics diagnostics;
    Scene scene =
        parse_scene_file(options.scene, diagnostics, options.overrides, shaders.catalog());
    if (options.width) scene.image.width = options.width;
    if (options.height) scene.image.height = options.height;
    MeshCache cache;
    const SceneAssets assets = load_scene_assets(scene, cache, diagnostics);
    for (const std::string& w : diagnostics.take_warnings()) console.warning(w);
    console.detail(loaded_text(scene, assets) + " (" + ms_text(start.elapsed_ms()) + ")");

    RenderSettings settings;
    settings.rasterizer = options.rasterizer;
    settings.threads = threads_to_use(options.threads);
    SceneRenderer renderer(settings, shaders);
    const FrameBenchmarkResult result =
        run_frame_benchmark(scene, assets, renderer, options.repeat);
    const int threads = options.rasterizer == RasterizerKind::reference
                            ? 1
                            : rasterizer_thread_count(settings.threads);

    const raster::DrawStats& s = result.last_stats;
    nlohmann::ordered_json j;
    j["scene"] = options.scene.generic_string();
    j["rasterizer"] = options.rasterizer == RasterizerKind::tiled ? "tiled" : "reference";
    j["ms_median"] = median_ms(result.frames, &FrameTiming::total);
    j["ms_min"] = min_ms(result.frames, &FrameTiming::total);
    j["repeat"] = result.frames.size();
    j["triangles"] = s.triangles_in;
    j["threads"] = threads;
    j["simd"] = raster::simd_target_in_use();
    j["width"] = scene.image.width;
    j["height"] = scene.image.height;
    j["samples"] = scene.image.samples;
    j["fragments"] = s.fragments;
    j["culled"] = s.culled;
    j["mesh_bytes"] = mesh_bytes(assets);
    j["framebuffer_bytes"] =
        Framebuffer::byte_count(scene.image.width, scene.image.height, scene.image.samples);
    const std::pair<const char*, double FrameTiming::*> stages[] = {
        {"clear", &FrameTiming::clear},           {"vertex", &FrameTiming::vertex},
        {"clip_setup", &FrameTiming::clip_setup}, {"binning", &FrameTiming::binning},
        {"raster", &FrameTiming::raster},         {"shadow", &FrameTiming::shadow},
        {"resolve", &FrameTiming::resolve}};
    nlohmann::ordered_json& medians = j["stages_ms_median"];
    for (const auto& [name, member] : stages) medians[name] = median_ms(result.frames, member);
    // A path that is not UTF-8 is replaced in the output, never thrown.
    std::cout << j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace)
              << std::endl;
    for (const auto& [name, member] : stages)
        console.detail("median " + std::string(name) + " " +
                       ms_text(median_ms(result.frames, member)));
    console.line(
        "bench: " + std::to_string(result.frames.size()) + " frames of " + options.scene.string() +
        " after one warm-up, median " + ms_text(median_ms(result.frames, &FrameTiming::total)) +
        ", " + std::to_string(threads) + " thread(s), in " + seconds_text(start.elapsed_seconds()));
    return 0;
}

} // namespace

Subcommand add_bench_command(CLI::App& app, const ShaderRegistry& shaders) {
    auto options = std::make_shared<BenchOptions>();
    CLI::App* sub = app.add_subcommand(
        "bench", "Time steady-state frames (clear + draw + resolve); one JSON line on stdout");
    sub->add_option("SCENE", options->scene, "Scene file (TOML)")->required();
    sub->add_option("--repeat", options->repeat,
                    "Timed frames after one warm-up, 1 to 100000 (default 20)")
        ->type_name("N")
        ->check(integer_from(1, 100000));
    add_threads_option(sub, options->threads);
    add_size_options(sub, options->width, options->height);
    add_rasterizer_option(sub, options->rasterizer);
    add_set_option(sub, options->overrides);
    add_verbosity_flags(sub, options->verbosity);
    sub->footer("The JSON line goes to stdout; a summary line (-v: what was loaded and each\n"
                "stage's median) to stderr. Exit code: 0 done, 1 bad input, 64 a usage error.");
    return {sub, [options, &shaders] { return run_bench(*options, shaders); }};
}

} // namespace brougham::cli
