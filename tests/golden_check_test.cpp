// `brougham check` (golden_check.hpp, check_report.hpp, the CLI): a changed scene fails and
// leaves what a reviewer needs; --update is refused under CI and otherwise touches only failing
// and new goldens; orphans are listed; renders do not depend on the thread count; bad folders
// give one line and the documented exit code.
#include "brougham/golden/golden_check.hpp"

#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <sys/wait.h>

#include <gtest/gtest.h>

#include "support/cli_process.hpp"

#include "brougham/golden/check_report.hpp"
#include "brougham/image/image_io.hpp"

using namespace brougham;
namespace fs = std::filesystem;
using namespace brougham::testing_support;

namespace {

// The showcase scene at 160×90, meshes by absolute path, optionally with the cube recoloured.
void write_scene(const fs::path& file, bool recolour = false) {
    std::string text = read_file(fs::path(BROUGHAM_SOURCE_DIR) / "scenes" / "showcase.toml");
    auto replace = [&](const std::string& from, const std::string& to) {
        const std::size_t at = text.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        text.replace(at, from.size(), to);
    };
    replace("width = 640", "width = 160");
    replace("height = 360", "height = 90");
    const std::string meshes = (fs::path(BROUGHAM_SOURCE_DIR) / "scenes" / "meshes").string();
    for (std::size_t at; (at = text.find("mesh = \"meshes/")) != std::string::npos;)
        text.replace(at, 15, "mesh = \"" + meshes + "/");
    if (recolour) replace("color = [0.8, 0.3, 0.3]", "color = [0.3, 0.8, 0.3]");
    write_file(file, text);
}

// scenes/ with the given stems and golden/ with a golden made by today's renderer for each of
// `with_golden`.
struct CheckFixture {
    TempDir dir;
    fs::path scenes = dir.path / "scenes", golden = dir.path / "golden",
             report = dir.path / "report";
    CheckFixture(const std::vector<std::string>& stems,
                 const std::vector<std::string>& with_golden) {
        fs::create_directories(scenes);
        fs::create_directories(golden);
        for (const std::string& stem : with_golden) write_scene(scenes / (stem + ".toml"));
        if (!with_golden.empty()) {
            const ProcessResult made =
                run_brougham(dir, "check " + quoted(scenes) + " --golden " + quoted(golden) +
                                      " --update --report " + quoted(dir.path / "setup-report"));
            EXPECT_EQ(made.exit_code, 0) << made.err;
        }
        for (const std::string& stem : stems)
            if (!fs::exists(scenes / (stem + ".toml"))) write_scene(scenes / (stem + ".toml"));
    }
    std::string args() const {
        return quoted(scenes) + " --golden " + quoted(golden) + " --report " + quoted(report);
    }
};

std::vector<std::string> folder_listing(const fs::path& folder) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(folder))
        names.push_back(e.path().filename().string() + ":" + read_file(e.path()));
    std::sort(names.begin(), names.end());
    return names;
}

} // namespace

TEST(CheckCommand, AChangedSceneFailsAndLeavesTheNewImageADiffAndAReportNamingIt) {
    CheckFixture f({}, {"kept", "recoloured"});
    write_scene(f.scenes / "recoloured.toml", true);
    const ProcessResult run = run_brougham(f.dir, "check " + f.args());
    EXPECT_EQ(run.exit_code, 2) << run.err;
    EXPECT_NE(run.err.find("FAILURE  recoloured:"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("PASS  kept: identical"), std::string::npos) << run.err;
    EXPECT_TRUE(fs::exists(f.report / "recoloured.new.png"));
    EXPECT_TRUE(fs::exists(f.report / "recoloured.diff.png"));
    EXPECT_FALSE(fs::exists(f.report / "kept.new.png")) << "passing scenes leave nothing";

    const std::string html = read_file(f.report / "index.html");
    const std::size_t failing = html.find("data-name=\"recoloured\"");
    const std::size_t passing = html.find("data-name=\"kept\"");
    ASSERT_NE(failing, std::string::npos);
    ASSERT_NE(passing, std::string::npos);
    EXPECT_LT(failing, passing) << "failures come first although 'kept' sorts first";
    EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
    EXPECT_EQ(html.find("src=\"http"), std::string::npos) << "the page fetches nothing";

    const std::string junit = read_file(f.report / "junit.xml");
    EXPECT_NE(junit.find("name=\"recoloured\""), std::string::npos);
    EXPECT_NE(junit.find("<failure type=\"FAILURE\""), std::string::npos);
    EXPECT_NE(junit.find("tests=\"2\" failures=\"1\" errors=\"0\""), std::string::npos) << junit;

    // Fixed again: the stale .new.png and diff go away.
    write_scene(f.scenes / "recoloured.toml");
    EXPECT_EQ(run_brougham(f.dir, "check " + f.args()).exit_code, 0);
    EXPECT_FALSE(fs::exists(f.report / "recoloured.new.png"));
    EXPECT_FALSE(fs::exists(f.report / "recoloured.diff.png"));
}

TEST(CheckCommand, AnExrGoldenIsComparedToo) {
    CheckFixture f({}, {"kept"});
    // `render` refuses the golden folder (--update marked it): render beside it, then copy.
    ProcessResult run = run_brougham(f.dir, "render " + quoted(f.scenes / "kept.toml") + " -o " +
                                                quoted(f.dir.path / "kept.exr"));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    fs::copy_file(f.dir.path / "kept.exr", f.golden / "kept.exr");
    run = run_brougham(f.dir, "check " + f.args());
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(count_lines_starting(run.err, "PASS  kept: identical"), 2) << run.err;
    write_scene(f.scenes / "kept.toml", true);
    run = run_brougham(f.dir, "check " + f.args());
    EXPECT_EQ(run.exit_code, 2) << run.err;
    EXPECT_EQ(count_lines_starting(run.err, "FAILURE  kept:"), 2) << run.err;
    for (const char* left : {"kept.new.png", "kept.diff.png", "kept.new.exr", "kept.exr-diff.png"})
        EXPECT_TRUE(fs::exists(f.report / left)) << left;
    EXPECT_EQ(read_image(f.report / "kept.new.exr").find_channel("Z") >= 0, true);
}

TEST(CheckCommand, AMissingGoldenIsAFailure) {
    CheckFixture f({"fresh"}, {});
    const ProcessResult run = run_brougham(f.dir, "check " + f.args());
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find("no golden"), std::string::npos) << run.err;
    EXPECT_TRUE(fs::exists(f.report / "fresh.new.png"));
}

TEST(CheckCommand, UpdateIsRefusedUnderCiAndWritesNothing) {
    CheckFixture f({"fresh"}, {"kept", "recoloured"});
    write_scene(f.scenes / "recoloured.toml", true);
    const auto before = folder_listing(f.golden);
    const ProcessResult run =
        run_brougham(f.dir, "check " + f.args() + " --update", clean_environment + " CI=true");
    EXPECT_EQ(run.exit_code, 64);
    EXPECT_EQ(count_lines_starting(run.err, "brougham: error: --update refused"), 1) << run.err;
    EXPECT_EQ(run.out, "");
    EXPECT_EQ(folder_listing(f.golden), before);
    EXPECT_FALSE(fs::exists(f.report)) << "not even the report is written";

    // An empty CI is not CI.
    EXPECT_EQ(run_brougham(f.dir, "check " + f.args() + " --update", clean_environment + " CI=")
                  .exit_code,
              0);
}

TEST(CheckCommand, UpdateRewritesOnlyFailingAndNewGoldensOneLineEach) {
    CheckFixture f({"fresh"}, {"kept", "recoloured"});
    write_scene(f.scenes / "recoloured.toml", true);
    const std::string kept_before = read_file(f.golden / "kept.png");
    const auto kept_time = fs::last_write_time(f.golden / "kept.png");
    const std::string recoloured_before = read_file(f.golden / "recoloured.png");

    const ProcessResult run = run_brougham(f.dir, "check " + f.args() + " --update");
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(count_lines_starting(run.err, "wrote "), 2) << run.err;
    EXPECT_EQ(count_lines_starting(run.err, "wrote " + (f.golden / "fresh.png").string()), 1);
    EXPECT_EQ(count_lines_starting(run.err, "wrote " + (f.golden / "recoloured.png").string()), 1);
    EXPECT_EQ(read_file(f.golden / "kept.png"), kept_before);
    EXPECT_EQ(fs::last_write_time(f.golden / "kept.png"), kept_time) << "kept.png was rewritten";
    EXPECT_NE(read_file(f.golden / "recoloured.png"), recoloured_before);

    const ProcessResult again = run_brougham(f.dir, "check " + f.args());
    EXPECT_EQ(again.exit_code, 0) << again.err;
    EXPECT_EQ(count_lines_starting(again.err, "wrote "), 0);
}

TEST(CheckCommand, OrphanGoldensAreListedWithoutChangingTheVerdict) {
    CheckFixture f({}, {"kept"});
    fs::copy_file(f.golden / "kept.png", f.golden / "retired.png");
    // `kept` has no [test] frames: a frame golden of it would never be compared.
    fs::copy_file(f.golden / "kept.png", f.golden / "kept.3.png");
    const ProcessResult run = run_brougham(f.dir, "check " + f.args());
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(count_lines_starting(run.err, "orphan: "), 2) << run.err;
    EXPECT_NE(run.err.find("orphan: " + (f.golden / "retired.png").string() +
                           " (no scene beside the checked scenes compares a golden of that name)"),
              std::string::npos)
        << run.err;
    EXPECT_NE(run.err.find("orphan: " + (f.golden / "kept.3.png").string()), std::string::npos);
    EXPECT_NE(read_file(f.report / "index.html").find("retired.png"), std::string::npos);
    EXPECT_NE(read_file(f.report / "junit.xml").find("retired.png"), std::string::npos);
}

TEST(CheckCommand, BadFoldersGiveOneLineAndTheDocumentedExitCode) {
    CheckFixture f({}, {"kept"});
    // A golden folder that does not exist: 4, nothing written.
    ProcessResult run =
        run_brougham(f.dir, "check " + quoted(f.scenes) + " --golden " +
                                quoted(f.dir.path / "nope") + " --report " + quoted(f.report));
    EXPECT_EQ(run.exit_code, 4);
    EXPECT_EQ(run.err, "brougham: error: " + (f.dir.path / "nope").string() +
                           ": the golden folder does not exist (check --update creates it)\n");
    EXPECT_FALSE(fs::exists(f.report));
    // A report folder that cannot be written (a file is in the way): 4, goldens untouched.
    write_file(f.dir.path / "blocker", "x");
    const auto before = folder_listing(f.golden);
    run = run_brougham(f.dir, "check " + quoted(f.scenes) + " --golden " + quoted(f.golden) +
                                  " --update --report " + quoted(f.dir.path / "blocker" / "r"));
    EXPECT_EQ(run.exit_code, 4);
    EXPECT_EQ(count_lines_starting(run.err, "brougham: error: "), 1) << run.err;
    EXPECT_EQ(folder_listing(f.golden), before);
    EXPECT_EQ(read_file(f.dir.path / "blocker"), "x");
    // A scene that does not exist: 4.
    EXPECT_EQ(run_brougham(f.dir, "check " + quoted(f.dir.path / "none.toml") + " --golden " +
                                      quoted(f.golden) + " --report " + quoted(f.report))
                  .exit_code,
              4);
    // Usage errors: 64.
    EXPECT_EQ(run_brougham(f.dir, "check " + quoted(f.scenes)).exit_code, 64);
}

TEST(GoldenCheck, TheProjectsScenesRenderTheSameBytesAtOneAndTwoThreads) {
    TempDir dir;
    const auto scenes = expand_scene_arguments({fs::path(BROUGHAM_SOURCE_DIR) / "scenes"});
    ASSERT_FALSE(scenes.empty());
    GoldenCheckRun runs[2];
    for (int threads : {1, 2}) {
        GoldenCheckOptions options;
        options.golden_dir = fs::path(BROUGHAM_SOURCE_DIR) / "golden_images";
        options.report_dir = dir.path / ("report" + std::to_string(threads));
        fs::create_directories(options.report_dir);
        options.threads = threads;
        runs[threads - 1] = run_golden_check(scenes, options);
    }
    ASSERT_EQ(runs[0].scenes.size(), runs[1].scenes.size());
    for (std::size_t i = 0; i < runs[0].scenes.size(); ++i) {
        const SceneCheck &a = runs[0].scenes[i], &b = runs[1].scenes[i];
        ASSERT_TRUE(a.error.empty()) << a.error;
        ASSERT_EQ(a.comparisons.size(), b.comparisons.size());
        EXPECT_EQ(a.verdict, b.verdict) << a.stem;
        for (std::size_t c = 0; c < a.comparisons.size(); ++c) {
            EXPECT_FALSE(a.comparisons[c].new_png.empty());
            EXPECT_TRUE(a.comparisons[c].new_png == b.comparisons[c].new_png)
                << a.stem << ": the PNG differs between 1 and 2 threads";
        }
    }
}

TEST(GoldenCheck, SceneArgumentsAndOrphanNames) {
    TempDir dir;
    for (const char* name : {"b.toml", "a.toml", "notes.txt", "c.d.toml"})
        write_file(dir.path / name, "");
    const auto scenes = expand_scene_arguments({dir.path});
    ASSERT_EQ(scenes.size(), 3u);
    EXPECT_EQ(scenes[0].filename(), "a.toml");
    EXPECT_EQ(scenes[1].filename(), "b.toml");
    EXPECT_EQ(scenes[2].filename(), "c.d.toml");
    EXPECT_THROW(expand_scene_arguments({dir.path / "missing"}), Error);

    const fs::path golden = dir.path / "golden";
    fs::create_directories(golden);
    for (const char* name : {"a.png", "a.exr", "a.12.png", "c.d.png", "z.png", "z.1.exr",
                             ".a.tmp.png", "readme.md", "a.x.png"})
        write_file(golden / name, "");
    const auto orphans = find_orphan_goldens(golden, {dir.path / "a.toml"}); // b, c.d beside it
    std::vector<std::string> names;
    for (const auto& o : orphans) names.push_back(o.filename().string());
    EXPECT_EQ(names, (std::vector<std::string>{"a.x.png", "z.1.exr", "z.png"}));
}

TEST(GoldenCheck, TestTableTolerancesOverrideTheDefaults) {
    GoldenTolerances test;
    test.fail = 0.01;
    test.warn = 0.005;
    const CompareThresholds t = thresholds_for(test);
    EXPECT_EQ(t.fail, 0.01);
    EXPECT_EQ(t.warn, 0.005);
    EXPECT_EQ(t.fail_percent, CompareThresholds{}.fail_percent);
    EXPECT_EQ(t.hard_fail, CompareThresholds{}.hard_fail);

    Scene still, framed;
    framed.test.frames = {0, 12};
    EXPECT_EQ(checked_frames(still), std::vector<int>{0});
    EXPECT_EQ(golden_base_name(still, "spin", 0), "spin");
    EXPECT_EQ(checked_frames(framed), (std::vector<int>{0, 12}));
    EXPECT_EQ(golden_base_name(framed, "spin", 12), "spin.12");
}
