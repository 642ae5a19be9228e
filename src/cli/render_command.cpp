// `brougham render SCENE.toml [-o OUT] ...`: parse, load, draw, resolve, write.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <CLI/CLI.hpp>

#include "brougham/assets/mesh_cache.hpp"
#include "brougham/core/allocation_budget.hpp"
#include "brougham/core/file_ledger.hpp"
#include "brougham/core/stop_request.hpp"
#include "brougham/core/stopwatch.hpp"
#include "brougham/frames/frame_render.hpp"
#include "brougham/frames/frame_sequence.hpp"
#include "brougham/golden/golden_folder.hpp"
#include "brougham/image/image_io.hpp"
#include "brougham/raster/simd_target.hpp"
#include "brougham/render/empty_frame.hpp"
#include "brougham/render/memory_budget.hpp"
#include "brougham/render/scene_renderer.hpp"
#include "brougham/render/shader_registry.hpp"
#include "brougham/scene/animation.hpp"
#include "brougham/scene/scene.hpp"
#include "brougham/scene/scene_assets.hpp"
#include "brougham/scene/scene_parser.hpp"
#include "brougham/views/view.hpp"
#include "cli/command.hpp"
#include "cli/console.hpp"
#include "cli/render_options.hpp"
#include "cli/stdout_output.hpp"
#include "cli/stop_signals.hpp"
#include "cli/usage_error.hpp"

namespace brougham::cli {

namespace {

struct RenderOptions {
    std::filesystem::path scene;
    std::string output;        // empty: the default name; "-": stdout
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
    Verbosity verbosity = Verbosity::normal;
    std::uint64_t memory_limit = 0; // 0: default_memory_limit()
};

constexpr const char* render_footer = R"(Output names:
  Without -o a scene of one frame writes <scene-stem>.png and an animation of several
  frames writes each frame it renders as <scene-stem>.####.png (spin.0000.png, ...), in
  the current folder. -o names the file; its extension picks the format (.png, .exr, .tif,
  .hdr, .jpg, .bmp, .tga, .ppm), and -o - writes a PNG to stdout. For frames, -o holds one
  frame-number field, %04d or a run of # (four # are four zero-padded digits), filled in
  for every frame, a single one included; %% is a literal %.
Messages go to stderr: on a terminal a progress bar, otherwise one line per frame written;
then one summary line. -q prints errors only, -v adds what was loaded and stage timings.
Exit code:
  0 the frames were written; 1 bad input (a scene, mesh or texture that cannot be used,
  an output that cannot be written, a warning under --strict); 64 a usage error (an
  unknown option, a bad --frames, --shard or -o pattern); 128+N stopped by signal N
  (130 Ctrl-C, 143 SIGTERM, 129 SIGHUP): the frame in progress is abandoned, every frame
  on disk is whole.)";

void flush_warnings(Diagnostics& diagnostics, Console& console) {
    for (const std::string& w : diagnostics.take_warnings()) console.warning(w);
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

// One JSON line: the frame's settings and DrawStats counts, then "ms": parse_load (everything
// before the first frame: the scene, its meshes and textures) with the meshes' own steps in it
// (mesh_read, mesh_prepare, obj_parse: tinyobjloader's parse, mesh_post: validation, welding and
// normals; assets/mesh.hpp, MeshLoadTimes), the frames' draw, resolve and write, the draw's
// stages (vertex, clip_setup, binning, raster, shadow) and the total.
void print_stats_json(const RenderOptions& options, const Scene& scene, int threads,
                      const raster::DrawStats& s, std::size_t nan_components,
                      const std::map<std::string, double>& ms) {
    nlohmann::ordered_json j;
    j["rasterizer"] = options.rasterizer == RasterizerKind::tiled ? "tiled" : "reference";
    j["threads"] = threads;
    j["simd"] = raster::simd_target_in_use();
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

// Which frames a render draws and where each goes.
struct FramePlan {
    std::vector<int> frames; // in order
    FrameRange range;        // the frames asked for (before the shard)
    std::string pattern;     // -o, or the default name; a frame-number field or a plain name
    bool to_stdout = false;  // -o -

    std::filesystem::path output_of(int frame) const {
        return to_stdout ? std::filesystem::path("-") : frame_path(pattern, frame);
    }
    // The format every frame is written in: stdout takes a PNG.
    ImageFormat format() const {
        return to_stdout ? ImageFormat::png : image_format_of(frame_path(pattern, range.first));
    }
    // The folder the frames go to, for the summary: "out/", or "./" for the current one.
    std::string folder() const {
        const std::string parent = std::filesystem::path(pattern).parent_path().string();
        return parent.empty() ? "./" : parent + "/";
    }
};

// The default output name: <stem>.png for a scene of one frame, <stem>.####.png for an
// animation of several (each frame, whatever the range, carries its number, so a render of one
// frame and of all of them name it alike).
std::string default_output(const RenderOptions& options, const Scene& scene) {
    const std::string stem = options.scene.stem().string();
    return frame_count(scene) > 1 ? stem + ".####.png" : stem + ".png";
}

FramePlan plan_frames(const RenderOptions& options, const Scene& scene) {
    FramePlan plan;
    Shard shard;
    try {
        plan.range = options.frames.empty() ? FrameRange{0, frame_count(scene) - 1}
                                            : parse_frame_range(options.frames, frame_count(scene));
        if (!options.shard.empty()) shard = parse_shard(options.shard);
    } catch (const Error& e) {
        throw UsageError(e.what());
    }
    plan.frames = frames_to_render(plan.range, shard);
    const std::size_t asked = std::size_t(plan.range.last - plan.range.first + 1);
    const bool several = asked > 1 || !options.shard.empty(); // other files exist or will
    plan.to_stdout = options.output == "-";
    plan.pattern = options.output.empty() ? default_output(options, scene) : options.output;
    if (plan.to_stdout) {
        if (several)
            throw UsageError("-o -: stdout takes one image; " + std::to_string(asked) +
                             " frames need a frame-number pattern, e.g. -o frame_%04d.png");
        if (options.stats)
            throw UsageError("--stats: prints to stdout, which -o - fills with the image");
        return plan;
    }
    try {
        check_frame_pattern(plan.pattern);
    } catch (const Error& e) {
        throw UsageError(e.what());
    }
    if (several && !is_frame_pattern(plan.pattern)) {
        const std::string suggestion = suggested_frame_pattern(plan.pattern);
        throw UsageError("-o " + plan.pattern + ": " + std::to_string(asked) +
                         " frames need a frame number in the name, e.g. -o " + suggestion +
                         " (or a run of #: four # are four digits)");
    }
    return plan;
}

// Refuses, before anything is loaded, every output that cannot be written or must not be:
// an unknown format, a missing folder, an input of the render, a golden.
void check_outputs(const FramePlan& plan, const Scene& scene) {
    if (plan.to_stdout) {
        check_stdout_takes_an_image();
        return;
    }
    const std::filesystem::path first = plan.output_of(plan.range.first);
    if (plan.format() == ImageFormat::unknown)
        throw UsageError(
            "-o " + plan.pattern +
            ": unknown image format (use .png, .exr, .tif, .hdr, .jpg, .bmp, .tga or .ppm)");
    const std::filesystem::path folder = first.parent_path();
    std::error_code folder_error;
    if (!folder.empty() && std::filesystem::exists(folder, folder_error) &&
        !std::filesystem::is_directory(folder, folder_error))
        throw Error("-o " + plan.pattern + ": '" + folder.string() +
                    "' is a file, not a folder (choose another output folder)");
    if (!folder.empty() && !std::filesystem::is_directory(folder, folder_error))
        throw Error("-o " + plan.pattern + ": the folder '" + folder.string() +
                    "' does not exist (create it first)");
    for (const int frame : plan.frames) check_output_is_not_an_input(plan.output_of(frame), scene);
    check_output_is_not_a_golden(first);
}

// Every output against every file the render has read (core/file_ledger.hpp): by identity, so a
// hard link or another spelling of an input is refused too.
void check_outputs_against(const FileLedger& ledger, const FramePlan& plan) {
    if (plan.to_stdout) return;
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
    std::size_t redone = 0;            // on disk from another scene, rendered again (--resume)
    WriteSummary written;
};

// Why --resume must not keep an output already on disk: its metadata names another scene hash
// (frame_render.hpp). Empty when it may be kept, which includes a file that records no hash
// (written by another tool, or a format without text metadata).
std::string stale_output_reason(const std::filesystem::path& output, const std::string& hash) {
    ImageMetadata metadata;
    try {
        metadata = read_image_metadata(output);
    } catch (const Error&) {
        return {};
    }
    const std::string theirs = metadata_value(metadata, "brougham:scene-hash");
    if (!theirs.empty() && theirs != hash)
        return "it was rendered from another scene or other options (scene hash " + theirs +
               ", this render's " + hash + ")";
    return {};
}

// Warns about a frame with no fragments, naming the likely cause (render/empty_frame.hpp);
// under --strict the warning is an error.
void warn_if_empty(const raster::DrawStats& frame_stats, const Scene& posed,
                   const SceneAssets& assets, int frame, bool sequence, Diagnostics& diagnostics) {
    if (!frame_is_empty(frame_stats)) return;
    diagnostics.warn(FileLoc{posed.file.string()},
                     (sequence ? "frame " + std::to_string(frame) + ": " : std::string()) +
                         "nothing was drawn: " + empty_frame_cause(posed, assets, frame_stats));
}

// Draws, resolves and writes each planned frame with one renderer; phase times accumulate into
// `ms`. A stop signal (stop_signals.hpp) is honoured between frames and between a frame's
// stages by throwing StopRequested: the frame being drawn is abandoned, and every frame on disk
// is whole. `result` counts the frames finished so far, for the message. Says what it does on
// `console`: the progress bar on a terminal, one line per frame off one (for a sequence).
void render_frames(const RenderOptions& options, const FramePlan& plan, const Scene& scene,
                   const SceneAssets& assets, const std::string& hash, raster::DrawStats& stats,
                   std::map<std::string, double>& ms, Diagnostics& diagnostics, Console& console,
                   FramesWritten& result, const ShaderRegistry& shaders) {
    RenderSettings requested;
    requested.rasterizer = options.rasterizer;
    requested.threads = threads_to_use(options.threads);
    SceneRenderer renderer(requested, shaders); // its threads and working memory serve every frame
    const RenderSettings& settings = renderer.settings();
    // Only the buffers the view and the format need, reused by every frame: a PNG of the
    // image is resolved straight into its bytes.
    const ViewNeeds needs = view_needs(options.view, plan.format());
    std::optional<Framebuffer> fb;
    if (needs.framebuffer) fb.emplace(make_framebuffer(scene));
    Image image;
    Rgb8Image rgb8;
    const FrameBuffers buffers{fb ? &*fb : nullptr, needs.image ? &image : nullptr,
                               needs.rgb8 ? &rgb8 : nullptr};
    // The same for every frame (frame_render.hpp), and no resolve touches it.
    image.metadata = rgb8.metadata = frame_metadata(settings, hash);
    ms["draw"] = ms["resolve"] = ms["write"] = 0;
    const std::size_t total = plan.frames.size();
    const bool per_frame_lines = total > 1 && !console.terminal();
    const auto counted = [&](int frame) {
        return "frame " + std::to_string(frame) + ", " + std::to_string(result.done) + "/" +
               std::to_string(total);
    };

    const StopFlag* stop = &stop_flag();
    if (total > 1) console.progress(progress_bar("frame", 0, total));
    for (const int frame : plan.frames) {
        throw_if_stop_requested(stop);
        const std::filesystem::path output = plan.output_of(frame);
        // --resume keeps a frame only when it decodes in full at the render's size and was
        // drawn from this scene (its scene hash); anything else is rendered again.
        if (options.resume && !plan.to_stdout && frame_is_complete(output, scene, diagnostics)) {
            const std::string stale = stale_output_reason(output, hash);
            if (stale.empty()) {
                ++result.skipped;
                ++result.done;
                if (per_frame_lines)
                    console.line("kept " + output.string() + " (" + counted(frame) +
                                 ": already there, --resume)");
                if (total > 1) console.progress(progress_bar("frame", result.done, total));
                continue;
            }
            ++result.redone;
            console.line("rendering " + output.string() + " again: " + stale);
        }
        flush_warnings(diagnostics, console);
        Stopwatch phase, whole;
        raster::DrawStats frame_stats;
        const Scene posed =
            draw_frame(options.view, scene, assets, renderer, frame, buffers, frame_stats);
        stats += frame_stats;
        // The tiles resolve as they are drawn: the draw's time less the resolve's share.
        const double resolve_ms = frame_stats.ms_resolve;
        const double draw_ms = phase.lap_ms() - resolve_ms;
        throw_if_stop_requested(stop); // the frame in progress is abandoned, nothing written
        warn_if_empty(frame_stats, posed, assets, frame, total > 1, diagnostics);
        flush_warnings(diagnostics, console);
        const WriteSummary frame_written =
            plan.to_stdout ? write_to_stdout([&](const std::filesystem::path& file) {
                return write_view(options.view, posed, assets, buffers, file);
            })
                           : write_view(options.view, posed, assets, buffers, output);
        result.written.nan_components += frame_written.nan_components;
        const double write_ms = phase.lap_ms();
        ms["draw"] += draw_ms;
        ms["resolve"] += resolve_ms;
        ms["write"] += write_ms;
        ++result.done;
        if (per_frame_lines)
            console.line("wrote " + output.string() + " (" + counted(frame) + ", " +
                         seconds_text(whole.elapsed_seconds()) + ")");
        console.detail("frame " + std::to_string(frame) + ": draw " + ms_text(draw_ms) +
                       ", resolve " + ms_text(resolve_ms) + ", write " + ms_text(write_ms));
        if (total > 1) console.progress(progress_bar("frame", result.done, total));
    }
    console.end_progress();
}

// "render: 60 frames written to out/ in 3.2 s", with the frames --resume kept.
std::string render_summary(const FramePlan& plan, const FramesWritten& result, double seconds) {
    const std::size_t written = result.done - result.skipped;
    std::string text = "render: " + std::to_string(written) + " frame" + (written == 1 ? "" : "s") +
                       " written to ";
    if (plan.to_stdout)
        text += "stdout";
    else if (plan.frames.size() == 1)
        text += plan.output_of(plan.frames.front()).string();
    else
        text += plan.folder();
    if (result.skipped)
        text += " (" + std::to_string(result.skipped) + " already there, kept by --resume)";
    if (result.redone)
        text += " (" + std::to_string(result.redone) + " of them from another scene, replaced)";
    return text + " in " + seconds_text(seconds);
}

// The arguments' own syntax, before the scene is read: a bad --frames, --shard or -o pattern is
// a usage error whatever the scene says.
void check_arguments(const RenderOptions& options) {
    try {
        if (!options.frames.empty()) parse_frame_range(options.frames, 0);
        if (!options.shard.empty()) parse_shard(options.shard);
        if (!options.output.empty() && options.output != "-") check_frame_pattern(options.output);
        (void)threads_to_use(options.threads); // BROUGHAM_THREADS, when set, must be valid
    } catch (const Error& e) {
        throw UsageError(e.what());
    }
}

int run_render(const RenderOptions& options, const ShaderRegistry& shaders) {
    const Stopwatch start;
    check_arguments(options);
    Console console(options.verbosity);
    std::map<std::string, double> ms;
    Diagnostics diagnostics(options.strict);
    FileLedger ledger;
    AllocationBudget budget(options.memory_limit ? options.memory_limit : default_memory_limit());
    diagnostics.set_guards(&ledger, &budget);
    const StopSignals signals;

    Scene scene =
        parse_scene_file(options.scene, diagnostics, options.overrides, shaders.catalog());
    flush_warnings(diagnostics, console);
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
        flush_warnings(diagnostics, console);
        check_outputs_against(ledger, plan);
        ms["parse_load"] = start.elapsed_ms();
        const MeshLoadTimes load = cache.load_times();
        ms["mesh_read"] = load.read;
        ms["mesh_prepare"] = load.prepare;
        ms["obj_parse"] = load.parse;
        ms["mesh_post"] = load.post;
        const int threads = options.rasterizer == RasterizerKind::reference
                                ? 1
                                : rasterizer_thread_count(threads_to_use(options.threads));
        console.detail(loaded_text(scene, assets));
        console.detail("parse and load " + ms_text(ms["parse_load"]) + "; " +
                       (options.rasterizer == RasterizerKind::tiled ? "tiled" : "reference") +
                       " rasterizer, " + std::to_string(threads) + " thread(s)");

        const std::string hash = scene_hash(scene, options.overrides, options.view);
        raster::DrawStats stats;
        render_frames(options, plan, scene, assets, hash, stats, ms, diagnostics, console, result,
                      shaders);
        flush_warnings(diagnostics, console);
        ms["total"] = start.elapsed_ms();
        if (options.stats)
            print_stats_json(options, scene, threads, stats, result.written.nan_components, ms);
    } catch (const StopRequested& stop) {
        console.end_progress();
        flush_warnings(diagnostics, console);
        die_by_signal(stop.signal, "stopped by " + signal_name(stop.signal) + " after " +
                                       std::to_string(result.done - result.skipped) +
                                       " frame(s); every frame written is complete");
    }
    console.line(render_summary(plan, result, start.elapsed_seconds()));
    return 0;
}

} // namespace

Subcommand add_render_command(CLI::App& app, const ShaderRegistry& shaders) {
    auto options = std::make_shared<RenderOptions>();
    CLI::App* sub =
        app.add_subcommand("render", "Render a scene to PNG, EXR or another image format");
    sub->add_option("SCENE", options->scene, "Scene file (TOML)")->required();
    sub->add_option("-o,--output", options->output,
                    "Output image, its extension the format; - for a PNG on stdout (default: "
                    "<scene-stem>.png, <scene-stem>.####.png for an animation)")
        ->type_name("FILE");
    add_size_options(sub, options->width, options->height);
    add_threads_option(sub, options->threads);
    add_choice_option(sub, "--view", options->view,
                      {{"shaded", View::shaded},
                       {"depth", View::depth},
                       {"normals", View::normals},
                       {"overdraw", View::overdraw},
                       {"overdraw-heat", View::overdraw_heat},
                       {"uv", View::uv},
                       {"barycentric", View::barycentric},
                       {"wireframe", View::wireframe},
                       {"tiles", View::tiles}},
                      "view", "What to write (default shaded; docs/views.md)");
    add_rasterizer_option(sub, options->rasterizer);
    add_set_option(sub, options->overrides);
    sub->add_option("--frames", options->frames,
                    "Inclusive range of animation frames A:B, or one frame A (default: all); "
                    "-o then needs a frame-number pattern such as out/frame_%04d.png")
        ->type_name("A:B");
    sub->add_option("--shard", options->shard,
                    "Render every n-th frame of the range starting at the i-th: i/n")
        ->type_name("i/n");
    sub->add_flag("--resume", options->resume,
                  "Skip frames already written in full from this scene; a truncated or "
                  "wrong-sized one, or one another scene drew (its scene hash differs), is "
                  "rendered again");
    add_memory_limit_option(sub, options->memory_limit);
    sub->add_flag("--strict", options->strict, "Treat warnings as errors");
    sub->add_flag("--stats", options->stats, "Print one JSON line of counts and timings");
    add_verbosity_flags(sub, options->verbosity);
    sub->footer(render_footer);
    return {sub, [options, &shaders] { return run_render(*options, shaders); }};
}

} // namespace brougham::cli
