// `brougham check` as a CI tool (golden_check.hpp, check_report.hpp, ci_environment.hpp): the
// golden folder made by --update, sub-folders, scenes that would share a golden, what --update
// says it replaced, --accept-warnings, EXR goldens, CI detection and the JUnit outcomes.
#include <cmath>

#include <gtest/gtest.h>

#include "support/cli_process.hpp"

#include "brougham/core/diagnostics.hpp"
#include "brougham/golden/ci_environment.hpp"
#include "brougham/golden/golden_check.hpp"
#include "brougham/image/image_io.hpp"

using namespace brougham;
using namespace brougham::testing_support;
namespace fs = std::filesystem;

namespace {

const std::string cube = std::string(BROUGHAM_SOURCE_DIR) + "/scenes/meshes/cube.obj";

// A small still scene: a cube in `color`, with `extra` appended (a [test] table, say).
std::string cube_scene(const std::string& color = "[0.8, 0.3, 0.3]",
                       const std::string& extra = "") {
    return "[image]\nwidth = 48\nheight = 32\n[camera]\nposition = [1.5, 1.2, 3]\n"
           "look_at = [0, 0, 0]\n[[light]]\ntype = \"directional\"\ndirection = [-0.4, -1, -0.6]\n"
           "[[object]]\nmesh = \"" +
           cube + "\"\nmaterial = { shading = \"lambert\", color = " + color + " }\n" + extra;
}

// The golden with one 8-bit code of one pixel changed by one: a WARNING, no more.
void nudge_one_code(const fs::path& png) {
    FloatImage image = read_image(png);
    float& v =
        image.values[(std::size_t(10) * std::size_t(image.width) + 20) * image.channel_count()];
    v = v < 0.5f ? v + 1.0f / 255.0f : v - 1.0f / 255.0f;
    write_float_image(image, png);
}

std::size_t occurrences(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

} // namespace

TEST(CheckGoldenFolder, UpdateCreatesAMissingFolderWithItsMarkerAndSaysSo) {
    TempDir dir;
    write_file(dir.path / "cube.toml", cube_scene());
    // Without --update a missing folder is a FILE ERROR that says how to make one.
    ProcessResult run = run_brougham(dir, "check cube.toml --golden golden -q");
    EXPECT_EQ(run.exit_code, 4);
    EXPECT_EQ(run.err, "brougham: error: golden: the golden folder does not exist (check "
                       "--update creates it)\n");
    EXPECT_FALSE(fs::exists(dir.path / "golden"));

    run = run_brougham(dir, "check cube.toml --golden golden --update");
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(count_lines_starting(
                  run.err, "check: created the golden folder golden (with its .brougham-golden "
                           "marker)"),
              1)
        << run.err;
    EXPECT_EQ(count_lines_starting(run.err, "wrote golden/cube.png (new golden)"), 1) << run.err;
    EXPECT_TRUE(fs::exists(dir.path / "golden" / ".brougham-golden"));
    EXPECT_TRUE(fs::exists(dir.path / "golden" / "cube.png"));
    EXPECT_EQ(run.out, "");
    // The marker keeps `render -o` out of it, whatever the folder's name.
    EXPECT_EQ(run_brougham(dir, "render cube.toml -o golden/x.png").exit_code, 1);

    // A typo deeper in the path does not start a second set.
    run = run_brougham(dir, "check cube.toml --golden typo/golden --update");
    EXPECT_EQ(run.exit_code, 4);
    EXPECT_NE(run.err.find("typo/golden: the golden folder does not exist, nor does its parent "
                           "folder '"),
              std::string::npos)
        << run.err;
    EXPECT_FALSE(fs::exists(dir.path / "typo"));
}

TEST(CheckSceneFolders, SubFoldersAreSearchedWithRecursiveAndNamedWithout) {
    TempDir dir;
    fs::create_directories(dir.path / "scenes" / "a");
    fs::create_directories(dir.path / "scenes" / "b" / "deep");
    write_file(dir.path / "scenes" / "a" / "red.toml", cube_scene());
    write_file(dir.path / "scenes" / "b" / "deep" / "green.toml", cube_scene("[0.2, 0.8, 0.3]"));
    fs::create_directories(dir.path / "golden");

    ProcessResult run = run_brougham(dir, "check scenes --golden golden");
    EXPECT_EQ(run.exit_code, 4);
    EXPECT_EQ(run.err, "brougham: error: scenes: no *.toml scenes in this folder (its sub-folders "
                       "hold 2; add --recursive to check them)\n");

    run = run_brougham(dir, "check scenes --golden golden --recursive --update");
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_TRUE(fs::exists(dir.path / "golden" / "red.png"));
    EXPECT_TRUE(fs::exists(dir.path / "golden" / "green.png"));
    run = run_brougham(dir, "check scenes --golden golden -r");
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(count_lines_starting(run.err, "PASS  "), 2) << run.err;
    EXPECT_EQ(count_lines_starting(run.err, "orphan: "), 0) << run.err;

    // An empty folder says only that.
    fs::create_directories(dir.path / "empty");
    run = run_brougham(dir, "check empty --golden golden");
    EXPECT_EQ(run.err, "brougham: error: empty: no *.toml scenes in this folder\n");
}

TEST(CheckSceneFolders, TwoScenesThatWouldShareAGoldenAreRefusedNamingBoth) {
    TempDir dir;
    fs::create_directories(dir.path / "scenes" / "a");
    fs::create_directories(dir.path / "scenes" / "b");
    fs::create_directories(dir.path / "golden");
    write_file(dir.path / "scenes" / "a" / "cube.toml", cube_scene());
    write_file(dir.path / "scenes" / "b" / "cube.toml", cube_scene("[0.2, 0.8, 0.3]"));
    ProcessResult run = run_brougham(dir, "check scenes -r --golden golden --update");
    EXPECT_EQ(run.exit_code, 4);
    EXPECT_EQ(run.err, "brougham: error: scenes/a/cube.toml and scenes/b/cube.toml would share "
                       "the golden 'cube' (rename one, or check them against separate --golden "
                       "folders)\n");
    EXPECT_TRUE(dir.entries() == (std::vector<std::string>{"golden", "scenes"}));
    EXPECT_TRUE(fs::is_empty(dir.path / "golden"));

    // A frame golden can clash too: x.toml checking frame 1 and a scene named x.1.toml.
    TempDir frames;
    write_file(frames.path / "x.toml",
               cube_scene("[0.8, 0.3, 0.3]", "[animation]\nframes = 3\n[test]\nframes = [0, 1]\n"));
    write_file(frames.path / "x.1.toml", cube_scene());
    EXPECT_THROW(
        check_golden_names_are_distinct({frames.path / "x.toml", frames.path / "x.1.toml"}), Error);
    // One scene named twice is no clash.
    EXPECT_NO_THROW(
        check_golden_names_are_distinct({frames.path / "x.toml", frames.path / "x.toml"}));
}

TEST(CheckUpdate, SaysWhatEachGoldenReplacedAndAcceptsWarningsOnlyWhenAsked) {
    TempDir dir;
    fs::create_directories(dir.path / "scenes");
    for (const char* stem : {"kept", "warned", "changed"})
        write_file(dir.path / "scenes" / (std::string(stem) + ".toml"), cube_scene());
    ASSERT_EQ(run_brougham(dir, "check scenes --golden golden --update -q").exit_code, 0);
    nudge_one_code(dir.path / "golden" / "warned.png");
    write_file(dir.path / "scenes" / "changed.toml", cube_scene("[0.2, 0.8, 0.3]"));
    const std::string warned = read_file(dir.path / "golden" / "warned.png");

    ProcessResult run = run_brougham(dir, "check scenes --golden golden --update");
    EXPECT_EQ(run.exit_code, 1) << run.err; // the WARNING stays: it is not accepted by default
    EXPECT_EQ(count_lines_starting(run.err, "WARNING  warned: golden/warned.png: "), 1) << run.err;
    EXPECT_EQ(count_lines_starting(run.err, "wrote golden/changed.png (replacing a FAILURE: max "
                                            "error "),
              1)
        << run.err;
    EXPECT_NE(run.err.find("% of pixels over 0.004)"), std::string::npos) << run.err;
    EXPECT_EQ(count_lines_starting(run.err, "check: 3 scenes: 2 PASS, 1 WARNING; 1 golden "
                                            "written (1 FAILURE); report "),
              1)
        << run.err;
    EXPECT_EQ(read_file(dir.path / "golden" / "warned.png"), warned);

    run = run_brougham(dir, "check scenes --golden golden --update --accept-warnings");
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(count_lines_starting(run.err, "wrote golden/warned.png (replacing a WARNING: max "
                                            "error 0.003922 at (20, 10) R, 0 % of pixels over "
                                            "0.004)"),
              1)
        << run.err;
    EXPECT_NE(read_file(dir.path / "golden" / "warned.png"), warned);

    // --accept-warnings is a flag of its own: it never takes --update's place or an argument.
    run = run_brougham(dir, "check scenes --golden golden --accept-warnings");
    EXPECT_EQ(run.exit_code, 64);
    EXPECT_EQ(run.err, "brougham: error: --accept-warnings: needs --update (it says which goldens "
                       "--update may replace)\n");
}

TEST(CheckUpdate, AnExrSceneGetsAnExrGoldenComparedWithItsOwnZTolerance) {
    TempDir dir;
    write_file(dir.path / "cube.toml", cube_scene("[0.8, 0.3, 0.3]", "[test]\nformat = \"exr\"\n"));
    fs::create_directories(dir.path / "golden");
    ProcessResult run = run_brougham(dir, "check cube.toml --golden golden");
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find("FAILURE  cube: no golden: golden/cube.exr (brougham check --update "
                           "creates it)"),
              std::string::npos)
        << run.err;
    run = run_brougham(dir, "check cube.toml --golden golden --update");
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_TRUE(fs::exists(dir.path / "golden" / "cube.exr"));
    EXPECT_FALSE(fs::exists(dir.path / "golden" / "cube.png"));
    const FloatImage golden = read_image(dir.path / "golden" / "cube.exr");
    EXPECT_EQ(golden.channels, (std::vector<std::string>{"R", "G", "B", "A", "Z"}));
    run = run_brougham(dir, "check cube.toml --golden golden");
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(count_lines_starting(run.err, "PASS  cube: identical to golden/cube.exr"), 1)
        << run.err;

    // Every drawn depth of the golden 0.005 deeper: far above any colour threshold, beyond
    // Z's default tolerance (1e-4 + 1e-4·|Z|), within a scene's z_tolerance = 0.01; the
    // background's +inf stays +inf and must still match exactly.
    FloatImage deeper = golden;
    const std::size_t z = std::size_t(deeper.find_channel("Z"));
    std::size_t drawn = 0;
    for (std::size_t p = 0; p < deeper.pixel_count(); ++p) {
        float& depth = deeper.values[p * deeper.channel_count() + z];
        if (std::isfinite(depth)) depth += 0.005f, ++drawn;
    }
    ASSERT_GT(drawn, 0u);
    ASSERT_LT(drawn, deeper.pixel_count());
    write_float_image(deeper, dir.path / "golden" / "cube.exr");
    run = run_brougham(dir, "check cube.toml --golden golden");
    EXPECT_EQ(run.exit_code, 2) << run.err;
    EXPECT_EQ(count_lines_starting(run.err, "FAILURE  cube: golden/cube.exr: "), 1) << run.err;
    write_file(dir.path / "cube.toml",
               cube_scene("[0.8, 0.3, 0.3]", "[test]\nformat = \"exr\"\nz_tolerance = 0.01\n"));
    run = run_brougham(dir, "check cube.toml --golden golden");
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(count_lines_starting(run.err, "PASS  cube: golden/cube.exr"), 1) << run.err;
}

TEST(CiEnvironment, CountsANonEmptyValueThatIsNotFalseOrZero) {
    EXPECT_FALSE(ci_value_counts(nullptr));
    EXPECT_FALSE(ci_value_counts(""));
    EXPECT_FALSE(ci_value_counts("false"));
    EXPECT_FALSE(ci_value_counts("FALSE"));
    EXPECT_FALSE(ci_value_counts("0"));
    EXPECT_TRUE(ci_value_counts("true"));
    EXPECT_TRUE(ci_value_counts("1"));
    EXPECT_TRUE(ci_value_counts("yes"));
    const auto only = [](const char* name, const char* value) -> EnvironmentLookup {
        return [name, value](const char* asked) {
            return std::string(asked) == name ? value : nullptr;
        };
    };
    EXPECT_EQ(ci_server_variable(only("CI", "false")), "");
    EXPECT_EQ(ci_server_variable(only("CI", "")), "");
    EXPECT_EQ(ci_server_variable(only("CI", "true")), "CI=true");
    EXPECT_EQ(ci_server_variable(only("GITHUB_ACTIONS", "true")), "GITHUB_ACTIONS=true");
    EXPECT_EQ(ci_server_variable(only("GITLAB_CI", "true")), "GITLAB_CI=true");
    EXPECT_EQ(ci_server_variable(only("BUILDKITE", "true")), "BUILDKITE=true");
    EXPECT_EQ(ci_server_variable(only("JENKINS_URL", "http://ci:8080/")),
              "JENKINS_URL=http://ci:8080/");
    EXPECT_EQ(ci_server_variable(only("TRAVIS", "true")), "");
}

TEST(CiEnvironment, UpdateIsRefusedOnACiServerUnlessAllowedOnPurpose) {
    TempDir dir;
    write_file(dir.path / "cube.toml", cube_scene());
    fs::create_directories(dir.path / "golden");
    for (const char* variable : {"CI=true", "GITHUB_ACTIONS=true", "GITLAB_CI=true",
                                 "BUILDKITE=true", "JENKINS_URL=http://ci/"}) {
        const ProcessResult run = run_brougham(dir, "check cube.toml --golden golden --update",
                                               clean_environment + " " + variable);
        EXPECT_EQ(run.exit_code, 64) << variable;
        EXPECT_EQ(run.err, "brougham: error: --update refused: this looks like a CI server (" +
                               std::string(variable) +
                               "); make goldens on a workstation and commit them, or pass "
                               "--allow-update-in-ci to make them here on purpose\n");
        EXPECT_TRUE(fs::is_empty(dir.path / "golden")) << variable;
    }
    for (const char* variable : {"CI=false", "CI=0", "CI="})
        EXPECT_EQ(run_brougham(dir, "check cube.toml --golden golden --update -q",
                               clean_environment + " " + variable)
                      .exit_code,
                  0)
            << variable;
    fs::remove(dir.path / "golden" / "cube.png");
    const ProcessResult allowed =
        run_brougham(dir, "check cube.toml --golden golden --update --allow-update-in-ci",
                     clean_environment + " CI=true GITLAB_CI=true");
    EXPECT_EQ(allowed.exit_code, 0) << allowed.err;
    EXPECT_TRUE(fs::exists(dir.path / "golden" / "cube.png"));
    EXPECT_EQ(run_brougham(dir, "check cube.toml --golden golden --allow-update-in-ci").exit_code,
              64);
}

TEST(CheckJunit, WarningsAreVisibleSkipsAndABrokenSceneFailsWithItsLocatedMessage) {
    TempDir dir;
    fs::create_directories(dir.path / "scenes");
    for (const char* stem : {"good", "warned"})
        write_file(dir.path / "scenes" / (std::string(stem) + ".toml"), cube_scene());
    ASSERT_EQ(run_brougham(dir, "check scenes --golden golden --update -q").exit_code, 0);
    nudge_one_code(dir.path / "golden" / "warned.png");
    write_file(dir.path / "scenes" / "broken.toml",
               "[camera]\nposition = [0, 0, 3]\nlook_at = [0, 0, 0]\nnear = 0\n[[object]]\n"
               "mesh = \"" +
                   cube + "\"\n");
    write_file(dir.path / "scenes" / "meshless.toml",
               "[camera]\nposition = [0, 0, 3]\nlook_at = [0, 0, 0]\n[[object]]\n"
               "mesh = \"nowhere.obj\"\n");
    const ProcessResult run = run_brougham(dir, "check scenes --golden golden --report report");
    EXPECT_EQ(run.exit_code, 4) << run.err;
    const std::string junit = read_file(dir.path / "report" / "junit.xml");
    EXPECT_NE(junit.find("tests=\"4\" failures=\"1\" errors=\"1\" skipped=\"1\""),
              std::string::npos)
        << junit;
    // The names are the scenes', never their verdicts (CI history keys on them).
    for (const char* name : {"good", "warned", "broken", "meshless"})
        EXPECT_EQ(occurrences(junit, "name=\"" + std::string(name) + "\""), 1u) << name;
    const auto element_of = [&](const std::string& name) {
        const std::size_t start = junit.find("name=\"" + name + "\"");
        const std::size_t end = junit.find("</testcase>", start);
        return junit.substr(start, end - start);
    };
    EXPECT_EQ(element_of("good").find("<skipped"), std::string::npos);
    EXPECT_EQ(element_of("good").find("<failure"), std::string::npos);
    EXPECT_NE(element_of("warned").find("<skipped type=\"WARNING\" message=\"WARNING (passes): "
                                        "golden/warned.png: "),
              std::string::npos)
        << element_of("warned");
    EXPECT_NE(element_of("broken").find("<failure type=\"SCENE ERROR\" message=\"scenes/"
                                        "broken.toml:4:8: camera.near: must be &gt; 0 and &lt; "
                                        "far (got 0)\""),
              std::string::npos)
        << element_of("broken");
    EXPECT_NE(element_of("meshless").find("<error type=\"FILE ERROR\" message=\""),
              std::string::npos)
        << element_of("meshless");
}
