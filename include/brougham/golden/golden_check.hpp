#pragma once
// Golden-image checking: render scenes and compare them with their goldens (docs/design.md §5,
// the library behind `brougham check`; docs in tests/README.md).
//
// Each scene is checked at frame 0, or at each frame its `[test] frames` lists; every checked
// frame is one *case* (a SceneCheck), drawn exactly as `brougham render --frames <frame>`
// draws it (frame_render.hpp: the scene posed at that frame, a spin advanced from frame 0).
// A case's goldens are the files present among
//     <golden>/<stem>.png  and  <golden>/<stem>.exr          (no `[test] frames`)
//     <golden>/<stem>.<frame>.png  and  .exr                 (with `[test] frames`)
// Each present golden is compared with a fresh render written in the same format (PNG: sRGB
// 8-bit; EXR: linear R,G,B,A,Z) under the scene's `[test]` tolerances (else the compare
// defaults). A scene's `[test] format` ("png", the default, or "exr") names the golden it
// must have: when that file is absent (for "png": when neither file exists) it is reported
// *missing*, a FAILURE.
// A case's verdict is the worst of its comparisons; a frame that cannot be rendered is that
// case's FILE ERROR, and a scene that cannot be parsed or loaded is one FILE ERROR case named
// <stem> (`scene_error` tells a scene that does not parse, whose located message the report
// shows as a failure of the scene). `[test] frames` outside `[animation] frames`, or without
// `[animation]`, is a parse error located at the key (scene-format.md).
//
// What is written, and where:
//   - in the report folder, for each failing comparison (verdict ≥ FAILURE): the new image
//     `<base>.new.png` (and `<base>.new.exr` for an EXR golden) and, when the images could be
//     compared, the heatmap `<base>.diff.png` (`<base>.exr-diff.png` for the EXR), where
//     <base> is the golden's name without its extension. Stale files of those names from an
//     earlier run are removed for comparisons that now pass.
//   - in the golden folder, only under `update`: each failing or missing golden (and, with
//     `accept_warnings`, each WARNING one) is rewritten with the new render, in its format (its
//     comparison then counts as PASS, `written` is set and `replaced` keeps what it replaced).
// Every write is atomic (atomic_file.hpp). Nothing else is created or removed, and nothing
// that is an input of the run (options.ledger) is written over or removed.
//
// An *orphan* is a .png/.exr file in the golden folder that no check of a scene file (*.toml)
// in any folder the checked scenes come from would compare: for a scene without `[test]
// frames` anything but <stem>, for one with it anything but <stem>.<frame> of a listed frame
// (so `spin.png` beside a scene checking frames 0 and 12 is an orphan, and so is `spin.5.png`).
// A scene file that does not parse keeps every <stem> and <stem>.<digits>.
//
// Deterministic: the renders are bit-identical for every thread count (docs/design.md §3), so
// the verdicts and the new images do not depend on `threads`.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "brougham/assets/shader_schema.hpp"
#include "brougham/core/file_ledger.hpp"
#include "brougham/core/stop_request.hpp"
#include "brougham/golden/image_compare.hpp"
#include "brougham/scene/scene.hpp"

namespace brougham {

// One golden file compared with its render.
struct GoldenComparison {
    std::filesystem::path golden; // <golden>/<base>.png or .exr (may not exist: `missing`)
    int frame = 0;
    bool missing = false;   // no golden at all for this frame: FAILURE
    CompareResult result;   // for a missing golden: verdict failure, reason says so
    bool written = false;   // rewritten (or created) by `update`; result is then PASS
    CompareResult replaced; // when written: the comparison the old golden gave (or missing)

    // For the report: display PNGs (sRGB 8-bit) as file bytes; empty when not available.
    std::string new_png;    // the new render
    std::string golden_png; // the golden (an EXR golden converted for display)
    std::string diff_png;   // the heatmap (all black when identical)

    // What the files say about how they were made (frame_render.hpp's frame_metadata): the
    // golden's (empty for a missing one, or one made before brougham recorded it) and the new
    // render's.
    ImageMetadata golden_metadata, new_metadata;

    // Files left in the report folder (empty when none).
    std::filesystem::path new_file;  // <base>.new.png (.new.exr for an EXR golden)
    std::filesystem::path diff_file; // <base>.diff.png / <base>.exr-diff.png

    bool failed() const { return int(result.verdict) >= int(Verdict::failure); }
};

// One case: a scene at one checked frame (see above).
struct SceneCheck {
    std::filesystem::path scene_file;
    std::string stem;               // the scene file's stem
    std::string name;               // the case's name, its goldens' base name: <stem>, or
                                    // <stem>.<frame> with `[test] frames`
    int frame = 0;                  // the frame drawn
    CompareThresholds thresholds;   // the compare defaults with `[test]` applied
    bool custom_thresholds = false; // `[test]` set some tolerance
    std::vector<GoldenComparison> comparisons;
    Verdict verdict = Verdict::pass;   // worst comparison, or file_error
    std::string error;                 // why the scene could not be rendered (file_error)
    bool scene_error = false;          // the scene file does not parse (`error` is located)
    std::vector<std::string> warnings; // from parsing and loading (on the scene's first case)
    double seconds = 0; // parse, load, render and compare (the scene's first case loads it);
                        // never the process's one-time start-up (run_golden_check loads the
                        // OpenImageIO module before the first case is timed)
    int width = 0, height = 0;
};

class ShaderRegistry;

struct GoldenCheckOptions {
    std::filesystem::path golden_dir; // must exist and be a folder
    std::filesystem::path report_dir; // must exist and be writable (the caller creates it)
    int threads = 0;                  // rasterizer threads, 0 = all cores
    bool update = false;              // rewrite failing and missing goldens
    bool accept_warnings = false;     // with update: WARNING goldens too
    // The shaders scenes may name, parsed against its catalog and drawn with it (not owned; it
    // must outlive the run). Null: the built-in shaders.
    const ShaderRegistry* shaders = nullptr;
    // The command's ledger (core/file_ledger.hpp; may be null): every file a scene reads and
    // every golden is recorded in it, and no report file or golden is written over an input
    // (a golden only over itself, under `update`), nor read back as another scene's input.
    FileLedger* ledger = nullptr;
    std::uint64_t memory_limit = 0; // per scene (core/allocation_budget.hpp); 0: the default
    const StopFlag* stop = nullptr; // polled between cases: StopRequested ends the run
    // Called before each scene (index in [0, total)) and once more with index == total.
    std::function<void(std::size_t index, std::size_t total, const std::string& stem)> progress;
    // Called with each case as soon as it is done (before the next scene starts).
    std::function<void(const SceneCheck&)> on_case;
};

struct GoldenCheckRun {
    std::vector<SceneCheck> scenes;             // the cases: scenes in the order given, each
                                                // scene's frames in its `[test] frames` order
    std::vector<std::filesystem::path> orphans; // sorted
    std::vector<std::filesystem::path> written; // goldens written by `update`, in order

    Verdict worst() const;           // pass when there are no scenes
    std::size_t scene_count() const; // scene files checked (≤ scenes.size(), the cases)
};

// The scene files named by `arguments`: a file as given, a folder as every *.toml directly in
// it (`recursive`: in it and every folder below it), sorted by path. Throws Error("<arg>:
// ...") for a path that does not exist or a folder without scenes (saying how many its
// sub-folders hold, when they do and `recursive` is off).
std::vector<std::filesystem::path>
expand_scene_arguments(const std::vector<std::filesystem::path>& arguments, bool recursive = false);

// Throws Error naming both files when two of the scene files would compare the same golden
// name (two scenes with the same stem in different folders; a scene x.1.toml beside an x.toml
// that checks frame 1): they would overwrite each other's goldens. A scene that does not parse
// claims its stem.
void check_golden_names_are_distinct(const std::vector<std::filesystem::path>& scene_files);

// Makes sure the golden folder is there before a check. An existing folder is used as it is.
// A missing one is an Error unless `create` (check --update), and then only when its parent
// folder exists (so a typo deep in --golden does not silently start a second set): the folder
// is created with its `.brougham-golden` marker, which makes `render -o` refuse to write into
// it. Returns true when it created the folder.
bool prepare_golden_folder(const std::filesystem::path& golden_dir, bool create);

// The tolerances a scene's `[test]` table asks for, on top of the compare defaults.
CompareThresholds thresholds_for(const GoldenTolerances& test);

// The frames `check` compares, and the golden base name of one: <stem> when the scene has no
// `[test] frames`, else <stem>.<frame>.
std::vector<int> checked_frames(const Scene& scene);
std::string golden_base_name(const Scene& scene, const std::string& stem, int frame);

// Checks every scene (see above). Throws Error only when the golden folder is not a folder;
// a per-scene problem becomes that scene's FILE ERROR.
GoldenCheckRun run_golden_check(const std::vector<std::filesystem::path>& scene_files,
                                const GoldenCheckOptions& options);

// The orphans of `golden_dir` given the scene files checked (see above), sorted; the scenes are
// parsed against `shaders`.
std::vector<std::filesystem::path>
find_orphan_goldens(const std::filesystem::path& golden_dir,
                    const std::vector<std::filesystem::path>& scene_files,
                    const ShaderCatalog& shaders = builtin_shader_catalog());

} // namespace brougham
