// Golden checking (golden_check.hpp): render, write the new image in each golden's format to a
// private scratch folder, compare, and leave files only where the contract says.
#include "brougham/golden/golden_check.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <set>
#include <span>
#include <system_error>

#include "brougham/assets/mesh_cache.hpp"
#include "brougham/core/allocation_budget.hpp"
#include "brougham/core/atomic_file.hpp"
#include "brougham/core/diagnostics.hpp"
#include "brougham/core/stopwatch.hpp"
#include "brougham/frames/frame_render.hpp"
#include "brougham/golden/golden_folder.hpp"
#include "brougham/image/image_io.hpp"
#include "brougham/render/memory_budget.hpp"
#include "brougham/render/scene_renderer.hpp"
#include "brougham/render/shader_registry.hpp"
#include "brougham/scene/scene_assets.hpp"
#include "brougham/scene/scene_parser.hpp"

namespace brougham {

namespace fs = std::filesystem;

namespace {

// A folder of its own under the system's temporary folder, removed with everything in it.
class ScratchFolder {
public:
    ScratchFolder() {
        std::random_device random;
        for (int attempt = 0; attempt < 100; ++attempt) {
            path_ = fs::temp_directory_path() / ("brougham-check-" + std::to_string(random()));
            std::error_code ec;
            if (fs::create_directory(path_, ec)) return;
        }
        throw Error(fs::temp_directory_path().string() + ": cannot create a scratch folder");
    }
    ~ScratchFolder() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    ScratchFolder(const ScratchFolder&) = delete;
    ScratchFolder& operator=(const ScratchFolder&) = delete;
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

std::string file_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path.string() + ": cannot read");
    return {std::istreambuf_iterator<char>(in), {}};
}

void write_bytes(const fs::path& target, const std::string& bytes) {
    write_file_atomically(target, std::as_bytes(std::span(bytes.data(), bytes.size())));
}

constexpr const char* golden_role = "a golden image";

// A report file or a golden, never over an input of the run (a golden may replace itself).
void write_output(FileLedger* ledger, const fs::path& target, const std::string& bytes,
                  const char* role) {
    if (ledger) ledger->check_output(target, target.string(), role == golden_role ? role : "");
    write_bytes(target, bytes);
    if (ledger) ledger->add_output(target, role);
}

void remove_if_present(FileLedger* ledger, const fs::path& path) {
    if (ledger && ledger->input_at(path)) return; // an input of the run is not a stale file
    std::error_code ignored;
    fs::remove(path, ignored);
}

bool is_exr(const fs::path& path) {
    return image_format_of(path) == ImageFormat::exr;
}

// The golden converted for display: its R, G, B through the sRGB table (an EXR), or the file.
std::string golden_display_png(const FloatImage& golden, const fs::path& golden_path,
                               float exposure, const fs::path& scratch_png) {
    if (!is_exr(golden_path)) return file_bytes(golden_path);
    const int r = golden.find_channel("R"), g = golden.find_channel("G"),
              b = golden.find_channel("B");
    if (r < 0 || g < 0 || b < 0) return {};
    std::vector<glm::vec3> pixels(golden.pixel_count());
    for (int y = 0; y < golden.height; ++y)
        for (int x = 0; x < golden.width; ++x)
            pixels[std::size_t(y) * std::size_t(golden.width) + std::size_t(x)] = {
                golden.at(x, y, std::size_t(r)), golden.at(x, y, std::size_t(g)),
                golden.at(x, y, std::size_t(b))};
    write_png_rgb8(pixels, golden.width, golden.height, scratch_png, PixelEncoding::srgb, exposure);
    return file_bytes(scratch_png);
}

// The frame as `brougham render --frames <frame>` draws it (frame_render.hpp), with the
// scene's one renderer.
Image render_frame(const Scene& scene, const SceneAssets& assets, SceneRenderer& renderer,
                   int frame) {
    Image image;
    raster::DrawStats stats;
    draw_frame(View::shaded, scene, assets, renderer, frame, FrameBuffers{nullptr, &image}, stats);
    return image;
}

struct FrameContext {
    const Scene& scene;
    const std::string& scene_hash; // for the new images' metadata, as `render` writes it
    const GoldenCheckOptions& options;
    const CompareThresholds& thresholds;
    const fs::path& scratch;
    GoldenCheckRun& run;
    SceneRenderer& renderer;   // one for all the scene's frames, as `render --frames` keeps
    const Diagnostics& guards; // the scene's memory budget, for reading its goldens
};

// Compares one golden (present or missing) with the render already written to `new_path`.
GoldenComparison compare_with_golden(const FrameContext& c, const fs::path& golden,
                                     const fs::path& new_path, const std::string& new_png,
                                     int frame, bool missing) {
    GoldenComparison comparison;
    comparison.golden = golden;
    comparison.frame = frame;
    comparison.missing = missing;
    comparison.new_png = new_png;
    const FloatImage new_image = read_image(new_path);
    comparison.new_metadata = read_image_metadata(new_path);
    if (missing) {
        comparison.result.verdict = Verdict::failure;
        comparison.result.width = new_image.width;
        comparison.result.height = new_image.height;
        comparison.result.reason =
            is_exr(golden) ? "no golden (" + golden.string() + ", as [test] format = \"exr\" asks)"
                           : "no golden (" + golden.string() + " or .exr)";
    } else {
        FloatImage golden_image;
        try {
            if (c.options.ledger) c.options.ledger->check_input(golden, "the golden");
            golden_image = read_image(golden, c.guards);
            if (c.options.ledger) c.options.ledger->add_input(golden, golden_role);
        } catch (const Error& e) {
            comparison.result.verdict = Verdict::file_error;
            comparison.result.reason = e.what();
        }
        if (comparison.result.verdict != Verdict::file_error) {
            comparison.golden_metadata = read_image_metadata(golden);
            comparison.result = compare_images(new_image, golden_image, c.thresholds);
            const std::string stem = golden.stem().string();
            comparison.golden_png = golden_display_png(golden_image, golden, c.scene.image.exposure,
                                                       c.scratch / (stem + ".golden.png"));
            if (comparison.result.verdict == Verdict::mismatch) {
                comparison.result.reason =
                    "cannot compare with " + golden.string() + ": " + comparison.result.reason;
            } else {
                HeatmapOptions heatmap;
                if (c.thresholds.hard_fail > 0) heatmap.full_scale = c.thresholds.hard_fail;
                heatmap.z_tolerance = c.thresholds.z_tolerance;
                heatmap.z_relative = c.thresholds.z_relative;
                const fs::path diff = c.scratch / (golden.filename().string() + ".diff.png");
                write_heatmap(new_image, golden_image, diff, heatmap);
                comparison.diff_png = file_bytes(diff);
            }
        }
    }
    const bool accept = comparison.failed() || (c.options.accept_warnings &&
                                                comparison.result.verdict == Verdict::warning);
    if (c.options.update && accept) {
        write_output(c.options.ledger, golden, file_bytes(new_path), golden_role);
        comparison.written = true;
        comparison.replaced = comparison.result;
        comparison.result = compare_images(new_image, new_image, c.thresholds);
        comparison.golden_png = new_png;
        comparison.golden_metadata = comparison.new_metadata;
        c.run.written.push_back(golden);
    }
    return comparison;
}

// Leaves the new image and the heatmap of each failing comparison in the report folder and
// removes stale ones of passing comparisons.
void update_report_files(FileLedger* ledger, const fs::path& report, const std::string& base,
                         const fs::path& scratch_png, const fs::path& scratch_exr,
                         std::vector<GoldenComparison>& comparisons) {
    bool any_failed = false;
    for (const GoldenComparison& g : comparisons) any_failed = any_failed || g.failed();
    const fs::path new_png = report / (base + ".new.png");
    if (!any_failed) remove_if_present(ledger, new_png);
    for (GoldenComparison& g : comparisons) {
        const bool exr = is_exr(g.golden);
        const fs::path new_file = exr ? report / (base + ".new.exr") : new_png;
        const fs::path diff_file = report / (base + (exr ? ".exr-diff.png" : ".diff.png"));
        if (!g.failed()) {
            if (exr) remove_if_present(ledger, new_file);
            remove_if_present(ledger, diff_file);
            continue;
        }
        write_output(ledger, new_file, file_bytes(exr ? scratch_exr : scratch_png),
                     "a report file");
        g.new_file = new_file;
        if (g.diff_png.empty()) {
            remove_if_present(ledger, diff_file);
        } else {
            write_output(ledger, diff_file, g.diff_png, "a report file");
            g.diff_file = diff_file;
        }
    }
    if (any_failed) write_output(ledger, new_png, file_bytes(scratch_png), "a report file");
}

void check_frame(const FrameContext& c, const SceneAssets& assets, const std::string& stem,
                 int frame, SceneCheck& check) {
    Image image = render_frame(c.scene, assets, c.renderer, frame);
    image.metadata = frame_metadata(c.renderer.settings(), c.scene_hash);
    check.width = image.width;
    check.height = image.height;
    const std::string base = golden_base_name(c.scene, stem, frame);
    const fs::path scratch_png = c.scratch / (base + ".png");
    const fs::path scratch_exr = c.scratch / (base + ".exr");
    write_image(image, scratch_png);
    const std::string new_png = file_bytes(scratch_png);

    const fs::path golden_png = c.options.golden_dir / (base + ".png");
    const fs::path golden_exr = c.options.golden_dir / (base + ".exr");
    std::vector<GoldenComparison> comparisons;
    const bool has_png = fs::exists(golden_png), has_exr = fs::exists(golden_exr);
    // The golden the scene must have: its [test] format's; a PNG one may be an EXR instead.
    const bool wants_exr = c.scene.test.format == GoldenFormat::exr;
    const bool missing_png = !wants_exr && !has_png && !has_exr;
    if (has_png || missing_png)
        comparisons.push_back(
            compare_with_golden(c, golden_png, scratch_png, new_png, frame, missing_png));
    if (has_exr || wants_exr) {
        write_image(image, scratch_exr);
        comparisons.push_back(
            compare_with_golden(c, golden_exr, scratch_exr, new_png, frame, !has_exr));
    }
    update_report_files(c.options.ledger, c.options.report_dir, base, scratch_png, scratch_exr,
                        comparisons);
    for (GoldenComparison& g : comparisons) check.comparisons.push_back(std::move(g));
}

// Appends the scene's cases to run.scenes: one per checked frame, or one FILE ERROR named
// after the stem when the scene cannot be parsed or loaded. A frame that cannot be rendered
// is that frame's FILE ERROR; the other frames are still checked.
void check_scene(const fs::path& scene_file, const GoldenCheckOptions& options,
                 const ShaderRegistry& shaders, MeshCache& cache, const fs::path& scratch,
                 GoldenCheckRun& run) {
    Stopwatch case_time;
    SceneCheck first;
    first.scene_file = scene_file;
    first.stem = scene_file.stem().string();
    first.name = first.stem;
    try {
        Diagnostics diagnostics;
        AllocationBudget budget(options.memory_limit ? options.memory_limit
                                                     : default_memory_limit());
        diagnostics.set_guards(options.ledger, &budget);
        Scene scene;
        try {
            scene = parse_scene_file(scene_file, diagnostics, {}, shaders.catalog());
        } catch (const Error&) {
            first.scene_error = fs::is_regular_file(scene_file); // read, but does not parse
            throw;
        }
        first.thresholds = thresholds_for(scene.test);
        first.custom_thresholds = scene.test.fail || scene.test.fail_percent ||
                                  scene.test.hard_fail || scene.test.warn ||
                                  scene.test.z_tolerance || scene.test.z_relative;
        check_memory_budget(scene, budget); // before any mesh or framebuffer is allocated
        const SceneAssets assets = load_scene_assets(scene, cache, diagnostics);
        first.warnings = diagnostics.warnings();
        RenderSettings settings;
        settings.threads = options.threads;
        SceneRenderer renderer(settings, shaders);
        const std::string hash = scene_hash(scene, {}, View::shaded);
        Diagnostics golden_guards;
        golden_guards.set_guards(nullptr, &budget);
        const FrameContext context{scene,   hash, options,  first.thresholds,
                                   scratch, run,  renderer, golden_guards};
        bool is_first = true;
        for (int frame : checked_frames(scene)) {
            throw_if_stop_requested(options.stop);
            SceneCheck check = first;
            if (!is_first) check.warnings.clear(); // the scene's warnings, reported once
            is_first = false;
            check.frame = frame;
            check.name = golden_base_name(scene, check.stem, frame);
            try {
                check_frame(context, assets, check.stem, frame, check);
                for (const GoldenComparison& g : check.comparisons)
                    if (int(g.result.verdict) > int(check.verdict))
                        check.verdict = g.result.verdict;
            } catch (const std::exception& e) {
                check.verdict = Verdict::file_error;
                check.error = e.what();
            }
            check.seconds = case_time.lap_ms() / 1000.0;
            run.scenes.push_back(std::move(check));
            if (options.on_case) options.on_case(run.scenes.back());
        }
    } catch (const std::exception& e) {
        first.verdict = Verdict::file_error;
        first.error = e.what();
        first.seconds = case_time.elapsed_seconds();
        run.scenes.push_back(std::move(first));
        if (options.on_case) options.on_case(run.scenes.back());
    }
}

bool all_digits(const std::string& s) {
    return !s.empty() &&
           std::all_of(s.begin(), s.end(), [](unsigned char ch) { return std::isdigit(ch); });
}

} // namespace

Verdict GoldenCheckRun::worst() const {
    Verdict worst = Verdict::pass;
    for (const SceneCheck& s : scenes)
        if (int(s.verdict) > int(worst)) worst = s.verdict;
    return worst;
}

std::size_t GoldenCheckRun::scene_count() const {
    std::size_t count = 0;
    for (std::size_t i = 0; i < scenes.size(); ++i)
        count += i == 0 || scenes[i].scene_file != scenes[i - 1].scene_file;
    return count;
}

std::vector<fs::path> expand_scene_arguments(const std::vector<fs::path>& arguments,
                                             bool recursive) {
    std::vector<fs::path> scenes;
    const auto is_scene = [](const fs::directory_entry& entry, std::error_code& ec) {
        return entry.path().extension() == ".toml" && entry.is_regular_file(ec);
    };
    for (const fs::path& argument : arguments) {
        std::error_code ec;
        if (fs::is_directory(argument, ec)) {
            std::vector<fs::path> found;
            std::size_t below = 0; // scenes in sub-folders, when not searched
            if (recursive) {
                for (const fs::directory_entry& entry : fs::recursive_directory_iterator(
                         argument, fs::directory_options::skip_permission_denied, ec))
                    if (is_scene(entry, ec)) found.push_back(entry.path());
            } else {
                for (const fs::directory_entry& entry : fs::directory_iterator(argument, ec)) {
                    if (is_scene(entry, ec)) found.push_back(entry.path());
                    if (entry.is_directory(ec))
                        for (const fs::directory_entry& inner : fs::recursive_directory_iterator(
                                 entry.path(), fs::directory_options::skip_permission_denied, ec))
                            below += is_scene(inner, ec);
                }
            }
            if (ec) throw Error(argument.string() + ": cannot list the folder: " + ec.message());
            if (found.empty())
                throw Error(argument.string() + ": no *.toml scenes in this folder" +
                            (below ? " (its sub-folders hold " + std::to_string(below) +
                                         "; add --recursive to check them)"
                                   : std::string()));
            std::sort(found.begin(), found.end());
            scenes.insert(scenes.end(), found.begin(), found.end());
        } else if (fs::exists(argument, ec)) {
            scenes.push_back(argument);
        } else {
            throw Error(argument.string() + ": no such scene file or folder");
        }
    }
    return scenes;
}

void check_golden_names_are_distinct(const std::vector<fs::path>& scene_files) {
    std::map<std::string, fs::path> owner; // golden base name → the scene that compares it
    for (const fs::path& scene_file : scene_files) {
        const std::string stem = scene_file.stem().string();
        std::vector<std::string> names{stem};
        try {
            Diagnostics ignored;
            const Scene scene = parse_scene_file(scene_file, ignored);
            names.clear();
            for (int frame : checked_frames(scene))
                names.push_back(golden_base_name(scene, stem, frame));
        } catch (const std::exception&) {
        }
        for (const std::string& name : names) {
            const auto [at, inserted] = owner.emplace(name, scene_file);
            if (inserted) continue;
            std::error_code ec;
            if (fs::equivalent(at->second, scene_file, ec)) break; // one scene named twice
            throw Error(at->second.string() + " and " + scene_file.string() +
                        " would share the golden '" + name +
                        "' (rename one, or check them against separate --golden folders)");
        }
    }
}

bool prepare_golden_folder(const fs::path& golden_dir, bool create) {
    std::error_code ec;
    if (fs::is_directory(golden_dir, ec)) return false;
    if (fs::exists(golden_dir, ec))
        throw Error(golden_dir.string() + ": the golden folder is not a folder");
    if (!create)
        throw Error(golden_dir.string() +
                    ": the golden folder does not exist (check --update creates it)");
    const fs::path parent = fs::absolute(golden_dir, ec).lexically_normal().parent_path();
    if (!fs::is_directory(parent, ec))
        throw Error(golden_dir.string() +
                    ": the golden folder does not exist, nor does its "
                    "parent folder '" +
                    parent.string() + "' (check the path; --update creates only the last folder)");
    if (!fs::create_directory(golden_dir, ec) && ec)
        throw Error(golden_dir.string() + ": cannot create the golden folder: " + ec.message());
    mark_golden_folder(golden_dir);
    return true;
}

CompareThresholds thresholds_for(const GoldenTolerances& test) {
    CompareThresholds t;
    if (test.fail) t.fail = *test.fail;
    if (test.fail_percent) t.fail_percent = *test.fail_percent;
    if (test.hard_fail) t.hard_fail = *test.hard_fail;
    if (test.warn) t.warn = *test.warn;
    if (test.z_tolerance) t.z_tolerance = *test.z_tolerance;
    if (test.z_relative) t.z_relative = *test.z_relative;
    return t;
}

std::vector<int> checked_frames(const Scene& scene) {
    if (scene.test.frames.empty()) return {0};
    return scene.test.frames;
}

std::string golden_base_name(const Scene& scene, const std::string& stem, int frame) {
    if (scene.test.frames.empty()) return stem;
    return stem + "." + std::to_string(frame);
}

std::vector<fs::path> find_orphan_goldens(const fs::path& golden_dir,
                                          const std::vector<fs::path>& scene_files,
                                          const ShaderCatalog& shaders) {
    std::set<fs::path> scenes(scene_files.begin(), scene_files.end());
    std::set<fs::path> folders;
    for (const fs::path& scene : scene_files)
        folders.insert(scene.parent_path().empty() ? fs::path(".") : scene.parent_path());
    std::error_code ec;
    for (const fs::path& folder : folders)
        for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec))
            if (entry.path().extension() == ".toml") scenes.insert(entry.path());

    // The golden names each scene's checks use; a scene that does not parse (its frames are
    // unknown) keeps every <stem> and <stem>.<frame>.
    std::set<std::string> names, unparsed_stems;
    for (const fs::path& scene_file : scenes) {
        const std::string stem = scene_file.stem().string();
        try {
            Diagnostics ignored;
            const Scene scene = parse_scene_file(scene_file, ignored, {}, shaders);
            for (int frame : checked_frames(scene))
                names.insert(golden_base_name(scene, stem, frame));
        } catch (const std::exception&) {
            unparsed_stems.insert(stem);
        }
    }

    std::vector<fs::path> orphans;
    for (const fs::directory_entry& entry : fs::directory_iterator(golden_dir, ec)) {
        const fs::path& p = entry.path();
        const std::string name = p.filename().string();
        if (name.starts_with('.') || (p.extension() != ".png" && p.extension() != ".exr") ||
            !entry.is_regular_file(ec))
            continue;
        const std::string base = p.stem().string();
        const std::size_t dot = base.rfind('.');
        const bool unparsed_frame = dot != std::string::npos && all_digits(base.substr(dot + 1)) &&
                                    unparsed_stems.contains(base.substr(0, dot));
        if (!names.contains(base) && !unparsed_stems.contains(base) && !unparsed_frame)
            orphans.push_back(p);
    }
    std::sort(orphans.begin(), orphans.end());
    return orphans;
}

GoldenCheckRun run_golden_check(const std::vector<fs::path>& scene_files,
                                const GoldenCheckOptions& options) {
    std::error_code ec;
    if (!fs::is_directory(options.golden_dir, ec))
        throw Error(options.golden_dir.string() + ": the golden folder does not exist");
    GoldenCheckRun run;
    ScratchFolder scratch;
    MeshCache cache;
    const ShaderRegistry builtin;
    const ShaderRegistry& shaders = options.shaders ? *options.shaders : builtin;
    // Every comparison reads images through the OpenImageIO module: load it now, so the first
    // case's time is its own work, not the process's start-up.
    load_image_plugin();
    for (std::size_t i = 0; i < scene_files.size(); ++i) {
        throw_if_stop_requested(options.stop);
        if (options.progress) options.progress(i, scene_files.size(), scene_files[i].stem());
        check_scene(scene_files[i], options, shaders, cache, scratch.path(), run);
    }
    if (options.progress) options.progress(scene_files.size(), scene_files.size(), "");
    run.orphans = find_orphan_goldens(options.golden_dir, scene_files, shaders.catalog());
    return run;
}

} // namespace brougham
