// `brougham check SCENES... --golden DIR [--update] [--report DIR] [--threads N]`: render each
// scene, compare with its goldens, write the HTML and JUnit report; exit code = worst verdict.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "brougham/core/atomic_file.hpp"
#include "brougham/core/diagnostics.hpp"
#include "brougham/core/file_ledger.hpp"
#include "brougham/core/stopwatch.hpp"
#include "brougham/golden/check_report.hpp"
#include "brougham/golden/ci_environment.hpp"
#include "brougham/golden/golden_check.hpp"
#include "brougham/golden/golden_folder.hpp"
#include "cli/command.hpp"
#include "cli/console.hpp"
#include "cli/render_options.hpp"
#include "cli/stop_signals.hpp"
#include "cli/usage_error.hpp"

namespace brougham::cli {

namespace {

namespace fs = std::filesystem;

constexpr int exit_file_error = int(Verdict::file_error);

struct CheckOptions {
    std::vector<fs::path> scenes;
    fs::path golden_dir;
    fs::path report_dir = "check-report";
    bool update = false;
    bool accept_warnings = false;
    bool allow_update_in_ci = false;
    bool recursive = false;
    int threads = 0;
    Verbosity verbosity = Verbosity::normal;
    std::uint64_t memory_limit = 0; // 0: default_memory_limit()
};

constexpr const char* footer =
    R"(Exit code: the worst scene's verdict, as `brougham compare` gives it:
  0 PASS, 1 WARNING, 2 FAILURE (a missing golden too), 3 size/channel MISMATCH,
  4 FILE ERROR (a scene that cannot be rendered, an unreadable golden, a golden
  folder that does not exist, a report folder that cannot be written, two scenes
  that would share a golden), 64 usage error (and --update on a CI server),
  128+N stopped by signal N (130 Ctrl-C, 143 SIGTERM; no report written).
Goldens: DIR/<stem>.png and DIR/<stem>.exr; a scene with [test] frames = [...] is
checked at each listed frame as `render --frames` draws it, against DIR/<stem>.<frame>.png
(and .exr), each frame its own case in the report. [test] format = "exr" makes the EXR
golden the one the scene must have (and the one --update writes).
Per-scene tolerances: [test] fail, fail_percent, hard_fail, warn (and z_tolerance,
z_relative for an EXR's Z) in the scene file.
The report folder gets index.html (self-contained) and junit.xml; failing cases
leave <stem>.new.png and <stem>.diff.png there for review (<stem>.<frame>.new.png ...).
Messages go to stderr, one line per case as it finishes (a progress line on a
terminal), then a summary line; -q prints errors only, -v adds timings.
--update rewrites only failing and missing goldens (--accept-warnings: WARNING ones
too), one line each with what it replaced, and creates DIR (with its .brougham-golden
marker) when only DIR itself is missing. It is refused on a CI server (CI, or
GITHUB_ACTIONS, GITLAB_CI, BUILDKITE, JENKINS_URL set, non-empty and not false/0)
unless --allow-update-in-ci asks for it.)";

// Creates the report folder if needed and proves it writable, before anything is rendered.
void prepare_report_folder(const fs::path& report) {
    std::error_code ec;
    if (fs::exists(report, ec) && !fs::is_directory(report, ec))
        throw Error(report.string() + ": the report folder is not a folder");
    fs::create_directories(report, ec);
    if (ec) throw Error(report.string() + ": cannot create the report folder: " + ec.message());
    AtomicFile probe(report / "index.html"); // removed unless committed
}

bool same_folder(const fs::path& a, const fs::path& b) {
    std::error_code ec;
    return fs::equivalent(a, b, ec);
}

std::string number(double v, const char* format = "%.4g") {
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, format, v);
    return buffer;
}

// What a written golden replaced: "(new golden)" or "(replacing a FAILURE: max error 0.31 at
// (12, 40) G, 0.53 % of pixels over 0.004)".
std::string replaced_text(const GoldenComparison& g, const CompareThresholds& t) {
    if (g.missing) return "(new golden)";
    const CompareResult& r = g.replaced;
    std::string text = std::string("(replacing a ") + verdict_name(r.verdict);
    if (r.verdict == Verdict::file_error || r.verdict == Verdict::mismatch)
        return text + ": " + r.reason + ")";
    text += ": max error " + number(r.max_error) + " at (" + std::to_string(r.max_x) + ", " +
            std::to_string(r.max_y) + ") " + r.max_channel + ", " +
            number(r.failing_percent(), "%.3g") + " % of pixels over " + number(t.fail);
    if (r.has_z && r.z_failing_pixels)
        text += ", " + std::to_string(r.z_failing_pixels) + " Z beyond tolerance (max " +
                number(r.z_max_error) + ")";
    return text + ")";
}

void print_case_lines(const SceneCheck& s, Console& console) {
    for (const std::string& w : s.warnings) console.warning(w);
    if (!s.error.empty()) {
        console.line(std::string(verdict_name(s.verdict)) + "  " + s.name + ": " + s.error);
        return;
    }
    for (const GoldenComparison& g : s.comparisons) {
        if (g.written)
            console.line("wrote " + g.golden.string() + " " + replaced_text(g, s.thresholds));
        else
            console.line(std::string(verdict_name(g.result.verdict)) + "  " + s.name + ": " +
                         describe_comparison(g, s.thresholds));
    }
    console.detail(s.name + ": " + std::to_string(s.width) + "x" + std::to_string(s.height) + ", " +
                   seconds_text(s.seconds) + " (parse, load, render, compare)");
}

std::string summary(const GoldenCheckRun& run) {
    int counts[5] = {};
    for (const SceneCheck& s : run.scenes) ++counts[int(s.verdict)];
    const std::size_t scenes = run.scene_count();
    std::string text = std::to_string(scenes) + " scene" + (scenes == 1 ? "" : "s");
    if (scenes != run.scenes.size()) // a scene checked at several frames: one case per frame
        text += " (" + std::to_string(run.scenes.size()) + " cases)";
    text += ":";
    bool first = true;
    for (Verdict v : {Verdict::pass, Verdict::warning, Verdict::failure, Verdict::mismatch,
                      Verdict::file_error})
        if (counts[int(v)]) {
            text += std::string(first ? " " : ", ") + std::to_string(counts[int(v)]) + " " +
                    verdict_name(v);
            first = false;
        }
    if (!run.written.empty()) {
        // What the written goldens replaced, by verdict.
        int replaced[5] = {}, missing = 0;
        for (const SceneCheck& s : run.scenes)
            for (const GoldenComparison& g : s.comparisons)
                if (g.written) g.missing ? ++missing : ++replaced[int(g.replaced.verdict)];
        std::string what;
        for (Verdict v :
             {Verdict::warning, Verdict::failure, Verdict::mismatch, Verdict::file_error})
            if (replaced[int(v)])
                what += (what.empty() ? "" : ", ") + std::to_string(replaced[int(v)]) + " " +
                        verdict_name(v);
        if (missing) what += (what.empty() ? "" : ", ") + std::to_string(missing) + " new";
        text += "; " + std::to_string(run.written.size()) + " golden" +
                (run.written.size() == 1 ? "" : "s") + " written (" + what + ")";
    }
    if (!run.orphans.empty()) text += "; " + std::to_string(run.orphans.size()) + " orphan(s)";
    return text;
}

int run_check(const CheckOptions& o, const ShaderRegistry& shaders) {
    const Stopwatch start;
    Console console(o.verbosity);
    const int threads = threads_to_use(o.threads);
    if (o.accept_warnings && !o.update)
        throw UsageError("--accept-warnings: needs --update (it says which goldens --update may "
                         "replace)");
    if (o.allow_update_in_ci && !o.update) throw UsageError("--allow-update-in-ci: needs --update");
    if (o.update && !o.allow_update_in_ci) {
        const std::string ci = ci_server_variable();
        if (!ci.empty())
            throw UsageError("--update refused: this looks like a CI server (" + ci +
                             "); make goldens on a workstation and commit them, or pass "
                             "--allow-update-in-ci to make them here on purpose");
    }
    std::error_code ec;
    if (fs::exists(o.report_dir, ec) && same_folder(o.report_dir, o.golden_dir))
        throw UsageError("--report " + o.report_dir.string() + ": must not be the golden folder");
    // Nor inside it or any other golden folder (golden/golden_folder.hpp).
    if (const auto golden = golden_folder_containing(o.report_dir / "index.html", o.golden_dir))
        throw UsageError("--report " + o.report_dir.string() +
                         ": refusing to write into the golden-image folder '" + golden->string() +
                         "'");
    std::vector<fs::path> scenes;
    bool created = false;
    try {
        scenes = expand_scene_arguments(o.scenes, o.recursive);
        check_golden_names_are_distinct(scenes);
        created = prepare_golden_folder(o.golden_dir, o.update);
        prepare_report_folder(o.report_dir);
        // --update marks the folder it writes goldens to, so every command knows it for one.
        if (o.update) mark_golden_folder(o.golden_dir);
    } catch (const Error& e) {
        console.error(e.what());
        return exit_file_error;
    }
    if (created)
        console.line("check: created the golden folder " + o.golden_dir.string() + " (with its " +
                     golden_marker_name + " marker)");
    FileLedger ledger;
    const StopSignals signals;

    GoldenCheckOptions options;
    options.golden_dir = o.golden_dir;
    options.report_dir = o.report_dir;
    options.threads = threads;
    options.update = o.update;
    options.accept_warnings = o.accept_warnings;
    options.shaders = &shaders;
    options.ledger = &ledger;
    options.memory_limit = o.memory_limit;
    options.stop = &stop_flag();
    options.progress = [&console](std::size_t i, std::size_t total, const std::string& stem) {
        if (i < total)
            console.progress("[" + std::to_string(i + 1) + "/" + std::to_string(total) + "] " +
                             stem);
        else
            console.end_progress();
    };
    options.on_case = [&console](const SceneCheck& s) { print_case_lines(s, console); };
    GoldenCheckRun run;
    try {
        run = run_golden_check(scenes, options);
    } catch (const StopRequested& stop) {
        console.end_progress();
        die_by_signal(stop.signal, "stopped by " + signal_name(stop.signal) +
                                       "; no report written (the previous one, if any, is kept)");
    }

    for (const fs::path& orphan : run.orphans)
        console.line("orphan: " + orphan.string() +
                     " (no scene beside the checked scenes compares a golden of that name)");

    ReportContext context;
    context.golden_dir = o.golden_dir;
    context.threads = options.threads;
    context.update = o.update;
    try {
        for (const char* name : {"index.html", "junit.xml"})
            ledger.check_output(o.report_dir / name, (o.report_dir / name).string());
        const fs::path page = write_check_report(run, context, o.report_dir);
        console.line("check: " + summary(run) + "; report " + page.string() + " (" +
                     seconds_text(start.elapsed_seconds()) + ")");
    } catch (const Error& e) {
        console.line("check: " + summary(run));
        console.error(e.what());
        return exit_file_error;
    }
    return int(run.worst());
}

} // namespace

Subcommand add_check_command(CLI::App& app, const ShaderRegistry& shaders) {
    auto options = std::make_shared<CheckOptions>();
    CLI::App* sub = app.add_subcommand(
        "check", "Render scenes and compare them with golden images; the exit code is the worst "
                 "verdict");
    sub->add_option("SCENES", options->scenes,
                    "Scene files, or folders (every *.toml in them, sorted)")
        ->required();
    sub->add_option("--golden", options->golden_dir,
                    "The golden image folder (must exist; --update creates it)")
        ->type_name("DIR")
        ->required();
    sub->add_flag("--update", options->update,
                  "Rewrite failing and missing goldens (refused on a CI server)");
    sub->add_flag("--accept-warnings", options->accept_warnings,
                  "With --update: rewrite WARNING goldens too");
    sub->add_flag("--allow-update-in-ci", options->allow_update_in_ci,
                  "With --update: make goldens on a CI server on purpose (e.g. in the CI "
                  "container, for bit-identical goldens)");
    sub->add_flag("-r,--recursive", options->recursive, "Search scene folders' sub-folders too");
    sub->add_option("--report", options->report_dir,
                    "Report folder: index.html, junit.xml, new images of failing scenes")
        ->type_name("DIR")
        ->capture_default_str();
    add_threads_option(sub, options->threads);
    add_verbosity_flags(sub, options->verbosity);
    add_memory_limit_option(sub, options->memory_limit);
    sub->footer(footer);
    return {sub, [options, &shaders] { return run_check(*options, shaders); }};
}

} // namespace brougham::cli
