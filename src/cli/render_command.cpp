// `brougham render SCENE.toml [-o OUT] ...`: parse, load, draw, resolve, write.

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include "brougham/assets/mesh_cache.hpp"
#include "brougham/core/allocation_budget.hpp"
#include "brougham/core/file_ledger.hpp"
#include "brougham/core/stop_request.hpp"
#include "brougham/core/stopwatch.hpp"
#include "brougham/frames/frame_render.hpp"
#include "brougham/frames/frame_sequence.hpp"
#include "brougham/golden/golden_folder.hpp"
#include "brougham/image/image_io.hpp"
#include "brougham/render/memory_budget.hpp"
#include "brougham/render/scene_renderer.hpp"
#include "brougham/render/shader_registry.hpp"
#include "brougham/scene/animation.hpp"
#include "brougham/scene/scene.hpp"
#include "brougham/scene/scene_assets.hpp"
#include "brougham/scene/scene_parser.hpp"
#include "brougham/views/view.hpp"
#include "cli/command.hpp"
#include "cli/render_options.hpp"
#include "cli/stop_signals.hpp"

namespace brougham::cli {

namespace {

struct RenderOptions {
    std::filesystem::path scene;
    std::filesystem::path output;
    int width = 0, height = 0; // 0: the scene's
    int threads = 0;
    View view = View::shaded;
    RasterizerKind rasterizer = RasterizerKind::tiled;
    std::vector<std::string> overrides;
    std::string frames; // "A:B", empty: all of the scene's frames
    std::string shard;  // "i/n", empty: every frame
    bool resume = false;
    bool strict = false;
    bool stats = false;
    std::uint64_t memory_limit = 0; // 0: default_memory_limit()
};

void flush_warnings(Diagnostics& diagnostics) {
    for (const std::string& w : diagnostics.take_warnings()) print_warning(w);
}

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
    std::error_code ec;
    return std::filesystem::exists(a, ec) && std::filesystem::equivalent(a, b, ec);
}

// Refuses, before anything is loaded, an output that would overwrite the scene, a mesh or a
// texture the scene names itself. (After loading, the ledger of every file read, MTL files and
// their textures among them, is checked again: check_outputs_against.)
void check_output_is_not_an_input(const std::filesystem::path& output, const Scene& scene) {
    if (same_file(output, scene.file))
        throw Error("-o " + output.string() + ": refusing to overwrite the scene file");
    for (const SceneObject& object : scene.objects) {
        if (same_file(output, object.mesh))
            throw Error("-o " + output.string() + ": refusing to overwrite a mesh the scene uses");
        if (object.material.texture && same_file(output, *object.material.texture))
            throw Error("-o " + output.string() +
                        ": refusing to overwrite a texture the scene uses");
    }
}

// Refuses an output inside a golden-image folder or below one (golden/golden_folder.hpp):
// goldens change only through `brougham check --update` (docs/design.md §5), never as a side
// effect of `render -o`.
void check_output_is_not_a_golden(const std::filesystem::path& output) {
    if (const auto folder = golden_folder_containing(output))
        throw Error("-o " + output.string() + ": refusing to write into the golden-image folder '" +
                    folder->string() + "' (update goldens with `brougham check --update`)");
}

void print_stats_json(const RenderOptions& options, const Scene& scene, int threads,
                      const raster::DrawStats& s, std::size_t nan_components,
                      const std::map<std::string, double>& ms) {
    nlohmann::ordered_json j;
    j["rasterizer"] = options.rasterizer == RasterizerKind::tiled ? "tiled" : "reference";
    j["threads"] = threads;
    j["width"] = scene.image.width;
    j["height"] = scene.image.height;
    j["samples"] = scene.image.samples;
    j["objects"] = scene.objects.size();
    j["triangles_in"] = s.triangles_in;
    j["culled"] = s.culled;
    j["clipped"] = s.clipped;
    j["rejected"] = s.rejected;
    j["dropped_degenerate"] = s.degenerate;
    j["dropped_nonfinite"] = s.nonfinite;
    j["fragments"] = s.fragments;
    j["nan_components"] = nan_components;
    nlohmann::ordered_json& stages = j["ms"];
    for (const auto& [name, value] : ms) stages[name] = value;
    const std::map<std::string, double> draw_stages{{"vertex", s.ms_vertex},
                                                    {"clip_setup", s.ms_clip_setup},
                                                    {"binning", s.ms_binning},
                                                    {"raster", s.ms_raster},
                                                    {"shadow", s.ms_shadow}};
    for (const auto& [name, value] : draw_stages) stages[name] = value;
    std::cout << j.dump() << std::endl;
}

// "frame 12/60 [#####     ]" on a terminal; nothing when stderr is not one.
class ProgressBar {
public:
    explicit ProgressBar(std::size_t total)
        : total_(total)
        , enabled_(total > 1 && isatty(2)) {}
    void update(std::size_t done) const {
        if (!enabled_) return;
        const std::size_t width = 30, filled = done * width / total_;
        std::fprintf(stderr, "\rframe %zu/%zu [%s%s]", done, total_,
                     std::string(filled, '#').c_str(), std::string(width - filled, ' ').c_str());
        if (done == total_) std::fputc('\n', stderr);
    }

private:
    std::size_t total_;
    bool enabled_;
};

// Which frames a render draws and where each goes.
struct FramePlan {
    std::vector<int> frames;            // in order
    bool sequence = false;              // a frame range (or a shard): -o is a pattern
    std::string pattern;                // -o, or the default name
    std::filesystem::path first_output; // the output of the range's first frame

    std::filesystem::path output_of(int frame) const {
        return sequence ? frame_path(pattern, frame) : first_output;
    }
};

FramePlan plan_frames(const RenderOptions& options, const Scene& scene) {
    const FrameRange range = options.frames.empty()
                                 ? FrameRange{0, scene.animation ? frame_count(scene) - 1 : 0}
                                 : parse_frame_range(options.frames, frame_count(scene));
    FramePlan plan;
    plan.frames =
        frames_to_render(range, options.shard.empty() ? Shard{} : parse_shard(options.shard));
    plan.sequence = range.last > range.first || !options.shard.empty();
    const std::string stem = options.scene.stem().string();
    plan.pattern = !options.output.empty() ? options.output.string()
                   : plan.sequence         ? stem + ".%04d.png"
                                           : stem + ".png";
    if (plan.sequence && !is_frame_pattern(plan.pattern))
        throw Error("-o " + plan.pattern + ": " + std::to_string(range.last - range.first + 1) +
                    " frames need a frame-number pattern, e.g. out/frame_%04d.png");
    plan.first_output =
        plan.sequence ? frame_path(plan.pattern, range.first) : std::filesystem::path(plan.pattern);
    return plan;
}

// Refuses, before anything is loaded, every output that cannot be written or must not be:
// an unknown format, a missing folder, an input of the render, a golden.
void check_outputs(const FramePlan& plan, const Scene& scene) {
    if (image_format_of(plan.first_output) == ImageFormat::unknown)
        throw Error(
            "-o " + plan.pattern +
            ": unknown image format (use .png, .exr, .tif, .hdr, .jpg, .bmp, .tga or .ppm)");
    const std::filesystem::path folder = plan.first_output.parent_path();
    std::error_code folder_error;
    if (!folder.empty() && std::filesystem::exists(folder, folder_error) &&
        !std::filesystem::is_directory(folder, folder_error))
        throw Error("-o " + plan.pattern + ": '" + folder.string() +
                    "' is a file, not a folder (choose another output folder)");
    if (!folder.empty() && !std::filesystem::is_directory(folder, folder_error))
        throw Error("-o " + plan.pattern + ": the folder '" + folder.string() +
                    "' does not exist (create it first)");
    for (const int frame : plan.frames) check_output_is_not_an_input(plan.output_of(frame), scene);
    check_output_is_not_a_golden(plan.first_output);
}

// Every output against every file the render has read (core/file_ledger.hpp): by identity, so a
// hard link or another spelling of an input is refused too.
void check_outputs_against(const FileLedger& ledger, const FramePlan& plan) {
    for (const int frame : plan.frames) {
        const std::filesystem::path output = plan.output_of(frame);
        ledger.check_output(output, "-o " + output.string());
    }
}

// With --resume, an existing frame is kept only when it decodes in full at the render's size;
// a truncated, empty or wrong-sized file (a run killed mid-copy, another scene's frame) is
// rendered again.
bool frame_is_complete(const std::filesystem::path& output, const Scene& scene,
                       Diagnostics& diagnostics) {
    std::error_code ec;
    if (!std::filesystem::exists(output, ec)) return false;
    std::string why;
    try {
        const FloatImage image = read_image(output);
        if (image.width == scene.image.width && image.height == scene.image.height) return true;
        why = "it is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
              ", not " + std::to_string(scene.image.width) + "x" +
              std::to_string(scene.image.height);
    } catch (const Error& e) {
        why = "it cannot be decoded (" + e.message() + ")";
    }
    diagnostics.warn(FileLoc{output.string()}, "--resume: " + why + "; rendering it again");
    return false;
}

struct FramesWritten {
    std::size_t done = 0, skipped = 0; // done includes the skipped ones
    WriteSummary written;
};

// Draws, resolves and writes each planned frame with one renderer; phase times accumulate into
// `ms`. A stop signal (stop_signals.hpp) is honoured between frames and between a frame's
// stages by throwing StopRequested: the frame being drawn is abandoned, and every frame on disk
// is whole. `done` counts the frames finished so far, for the message.
void render_frames(const RenderOptions& options, const FramePlan& plan, const Scene& scene,
                   const SceneAssets& assets, raster::DrawStats& stats,
                   std::map<std::string, double>& ms, Diagnostics& diagnostics,
                   FramesWritten& result, const ShaderRegistry& shaders) {
    RenderSettings settings;
    settings.rasterizer = options.rasterizer;
    settings.threads = options.threads;
    SceneRenderer renderer(settings, shaders); // its threads and working memory serve every frame
    Framebuffer fb = make_framebuffer(scene);
    Image image; // reused by every frame
    ms["draw"] = ms["resolve"] = ms["write"] = 0;

    const StopFlag* stop = &stop_flag();
    const ProgressBar progress(plan.frames.size());
    for (const int frame : plan.frames) {
        throw_if_stop_requested(stop);
        const std::filesystem::path output = plan.output_of(frame);
        if (options.resume && frame_is_complete(output, scene, diagnostics)) {
            ++result.skipped;
            progress.update(++result.done);
            continue;
        }
        flush_warnings(diagnostics);
        Stopwatch phase;
        const Scene posed = draw_frame(options.view, scene, assets, renderer, frame, fb, stats);
        ms["draw"] += phase.lap_ms();
        throw_if_stop_requested(stop); // the frame in progress is abandoned, nothing written
        resolve_frame(fb, posed, image, settings.threads);
        ms["resolve"] += phase.lap_ms();
        throw_if_stop_requested(stop);
        const WriteSummary frame_written =
            write_view(options.view, posed, assets, fb, image, output);
        result.written.nan_components += frame_written.nan_components;
        ms["write"] += phase.lap_ms();
        progress.update(++result.done);
    }
}

int run_render(const RenderOptions& options, const ShaderRegistry& shaders) {
    const Stopwatch start;
    std::map<std::string, double> ms;
    Diagnostics diagnostics(options.strict);
    FileLedger ledger;
    AllocationBudget budget(options.memory_limit ? options.memory_limit : default_memory_limit());
    diagnostics.set_guards(&ledger, &budget);
    const StopSignals signals;

    Scene scene =
        parse_scene_file(options.scene, diagnostics, options.overrides, shaders.catalog());
    flush_warnings(diagnostics);
    if (options.width) scene.image.width = options.width;
    if (options.height) scene.image.height = options.height;

    const FramePlan plan = plan_frames(options, scene);
    check_outputs(plan, scene);
    // Before any mesh or framebuffer is allocated (docs/robustness.md).
    check_memory_budget(scene, budget);

    FramesWritten result;
    try {
        MeshCache cache;
        const SceneAssets assets = load_scene_assets(scene, cache, diagnostics);
        check_view_attributes(options.view, scene, assets, diagnostics);
        flush_warnings(diagnostics);
        check_outputs_against(ledger, plan);
        ms["parse_load"] = start.elapsed_ms();

        raster::DrawStats stats;
        render_frames(options, plan, scene, assets, stats, ms, diagnostics, result, shaders);
        flush_warnings(diagnostics);
        ms["total"] = start.elapsed_ms();
        if (options.stats) {
            const int threads = options.rasterizer == RasterizerKind::reference
                                    ? 1
                                    : rasterizer_thread_count(options.threads);
            print_stats_json(options, scene, threads, stats, result.written.nan_components, ms);
        }
    } catch (const StopRequested& stop) {
        flush_warnings(diagnostics);
        die_by_signal(stop.signal, "stopped by " + signal_name(stop.signal) + " after " +
                                       std::to_string(result.done - result.skipped) +
                                       " frame(s); every frame written is complete");
    }
    return 0;
}

} // namespace

Subcommand add_render_command(CLI::App& app, const ShaderRegistry& shaders) {
    auto options = std::make_shared<RenderOptions>();
    CLI::App* sub =
        app.add_subcommand("render", "Render a scene to PNG, EXR or another image format");
    sub->add_option("scene", options->scene, "Scene file (TOML)")->required();
    sub->add_option("-o,--output", options->output,
                    "Output image; the format follows the extension (default: <scene-stem>.png)");
    add_size_options(sub, options->width, options->height);
    add_threads_option(sub, options->threads);
    const std::map<std::string, View> views{{"shaded", View::shaded},
                                            {"depth", View::depth},
                                            {"normals", View::normals},
                                            {"overdraw", View::overdraw},
                                            {"overdraw-heat", View::overdraw_heat},
                                            {"uv", View::uv},
                                            {"barycentric", View::barycentric},
                                            {"wireframe", View::wireframe},
                                            {"tiles", View::tiles}};
    sub->add_option("--view", options->view,
                    "What to write: shaded, depth, normals, overdraw, overdraw-heat, uv, "
                    "barycentric, wireframe, tiles (docs/views.md)")
        ->transform(CLI::CheckedTransformer(views, CLI::ignore_case));
    add_rasterizer_option(sub, options->rasterizer);
    add_set_option(sub, options->overrides);
    sub->add_option("--frames", options->frames,
                    "Inclusive range of animation frames A:B (default: all); -o then needs a "
                    "pattern such as out/frame_%04d.png");
    sub->add_option("--shard", options->shard,
                    "Render every n-th frame of the range starting at the i-th: i/n");
    sub->add_flag("--resume", options->resume,
                  "Skip frames already written in full (a truncated or wrong-sized one is "
                  "rendered again)");
    add_memory_limit_option(sub, options->memory_limit);
    sub->add_flag("--strict", options->strict, "Treat warnings as errors");
    sub->add_flag("--stats", options->stats, "Print one JSON line of counts and timings");
    return {sub, [options, &shaders] { return run_render(*options, shaders); }};
}

} // namespace brougham::cli
