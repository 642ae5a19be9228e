// `brougham check SCENES... --golden DIR [--update] [--report DIR] [--threads N]`: render each
// scene, compare with its goldens, write the HTML and JUnit report; exit code = worst verdict.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

#include "brougham/core/atomic_file.hpp"
#include "brougham/core/diagnostics.hpp"
#include "brougham/core/file_ledger.hpp"
#include "brougham/golden/check_report.hpp"
#include "brougham/golden/golden_check.hpp"
#include "brougham/golden/golden_folder.hpp"
#include "cli/command.hpp"
#include "cli/render_options.hpp"
#include "cli/stop_signals.hpp"

namespace brougham::cli {

namespace {

namespace fs = std::filesystem;

constexpr int exit_usage = 64;
constexpr int exit_file_error = int(Verdict::file_error);

struct CheckOptions {
    std::vector<fs::path> scenes;
    fs::path golden_dir;
    fs::path report_dir = "check-report";
    bool update = false;
    int threads = 0;
    std::uint64_t memory_limit = 0; // 0: default_memory_limit()
};

constexpr const char* footer =
    R"(Exit code: the worst scene's verdict, as `brougham compare` gives it:
  0 PASS, 1 WARNING, 2 FAILURE (a missing golden too), 3 size/channel MISMATCH,
  4 FILE ERROR (a scene that cannot be rendered, an unreadable golden, a golden
  folder that does not exist, a report folder that cannot be written),
  64 usage error (and --update when the CI environment variable is set).
Goldens: DIR/<stem>.png and DIR/<stem>.exr; a scene with [test] frames = [...] is
checked at each listed frame as `render --frames` draws it, against DIR/<stem>.<frame>.png
(and .exr), each frame its own case in the report.
Per-scene tolerances: [test] fail, fail_percent, hard_fail, warn in the scene file.
The report folder gets index.html (self-contained) and junit.xml; failing cases
leave <stem>.new.png and <stem>.diff.png there for review (<stem>.<frame>.new.png ...).
--update rewrites only failing and missing goldens, one line per golden written.)";

bool stderr_is_terminal() {
    return isatty(STDERR_FILENO) == 1;
}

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

void print_scene_lines(const SceneCheck& s) {
    for (const std::string& w : s.warnings) print_warning(w);
    if (!s.error.empty()) {
        std::cout << verdict_name(s.verdict) << "  " << s.name << ": " << s.error << '\n';
        return;
    }
    for (const GoldenComparison& g : s.comparisons) {
        if (g.written)
            std::cout << "wrote " << g.golden.string() << '\n';
        else
            std::cout << verdict_name(g.result.verdict) << "  " << s.name << ": "
                      << describe_comparison(g, s.thresholds) << '\n';
    }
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
    if (!run.written.empty())
        text += "; " + std::to_string(run.written.size()) + " golden(s) written";
    if (!run.orphans.empty()) text += "; " + std::to_string(run.orphans.size()) + " orphan(s)";
    return text;
}

int run_check(const CheckOptions& o, const ShaderRegistry& shaders) {
    if (o.update) {
        const char* ci = std::getenv("CI");
        if (ci && *ci) {
            print_error("--update refused: the CI environment variable is set (CI=" +
                        std::string(ci) + "); update goldens on a workstation and commit them");
            return exit_usage;
        }
    }
    std::error_code ec;
    if (!fs::is_directory(o.golden_dir, ec)) {
        print_error(o.golden_dir.string() + ": the golden folder does not exist" +
                    (fs::exists(o.golden_dir, ec) ? " (it is not a folder)" : ""));
        return exit_file_error;
    }
    if (fs::exists(o.report_dir, ec) && same_folder(o.report_dir, o.golden_dir)) {
        print_error("--report " + o.report_dir.string() + ": must not be the golden folder");
        return exit_usage;
    }
    // Nor inside it or any other golden folder (golden/golden_folder.hpp).
    if (const auto golden = golden_folder_containing(o.report_dir / "index.html", o.golden_dir)) {
        print_error("--report " + o.report_dir.string() +
                    ": refusing to write into the golden-image folder '" + golden->string() + "'");
        return exit_usage;
    }
    std::vector<fs::path> scenes;
    try {
        scenes = expand_scene_arguments(o.scenes);
        prepare_report_folder(o.report_dir);
        // --update marks the folder it writes goldens to, so every command knows it for one.
        if (o.update) mark_golden_folder(o.golden_dir);
    } catch (const Error& e) {
        print_error(e.what());
        return exit_file_error;
    }
    FileLedger ledger;
    const StopSignals signals;

    GoldenCheckOptions options;
    options.golden_dir = o.golden_dir;
    options.report_dir = o.report_dir;
    options.threads = o.threads;
    options.update = o.update;
    options.shaders = &shaders;
    options.ledger = &ledger;
    options.memory_limit = o.memory_limit;
    options.stop = &stop_flag();
    if (stderr_is_terminal())
        options.progress = [](std::size_t i, std::size_t total, const std::string& stem) {
            if (i < total)
                std::cerr << "\r\033[K[" << i + 1 << "/" << total << "] " << stem << std::flush;
            else
                std::cerr << "\r\033[K" << std::flush;
        };
    GoldenCheckRun run;
    try {
        run = run_golden_check(scenes, options);
    } catch (const StopRequested& stop) {
        if (stderr_is_terminal()) std::cerr << "\r\033[K" << std::flush;
        die_by_signal(stop.signal, "stopped by " + signal_name(stop.signal) +
                                       "; no report written (the previous one, if any, is kept)");
    }

    for (const SceneCheck& s : run.scenes) print_scene_lines(s);
    for (const fs::path& orphan : run.orphans)
        std::cout << "orphan: " << orphan.string()
                  << " (no scene beside the checked scenes compares a golden of that name)\n";

    ReportContext context;
    context.golden_dir = o.golden_dir;
    context.threads = o.threads;
    context.update = o.update;
    try {
        for (const char* name : {"index.html", "junit.xml"})
            ledger.check_output(o.report_dir / name, (o.report_dir / name).string());
        const fs::path page = write_check_report(run, context, o.report_dir);
        std::cout << "check: " << summary(run) << "; report " << page.string() << std::endl;
    } catch (const Error& e) {
        std::cout << "check: " << summary(run) << std::endl;
        print_error(e.what());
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
    sub->add_option("scenes", options->scenes,
                    "Scene files, or folders (every *.toml in them, sorted)")
        ->required();
    sub->add_option("--golden", options->golden_dir, "The golden image folder (must exist)")
        ->required();
    sub->add_flag("--update", options->update,
                  "Rewrite failing and missing goldens (refused when CI is set)");
    sub->add_option("--report", options->report_dir,
                    "Report folder: index.html, junit.xml, new images of failing scenes")
        ->capture_default_str();
    add_threads_option(sub, options->threads);
    add_memory_limit_option(sub, options->memory_limit);
    sub->footer(footer);
    return {sub, [options, &shaders] { return run_check(*options, shaders); }};
}

} // namespace brougham::cli
