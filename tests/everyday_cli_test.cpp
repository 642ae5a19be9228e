// The command line as a user meets it every day, as a process: messages that stream on stderr
// (one line per frame off a terminal, a progress bar that ends cleanly on one, a summary),
// -q and -v, frame patterns, usage and suggestions, views that write the format their
// extension names, the empty-frame warning, --resume against another scene's frame, -o - and
// the provenance every output carries.

#include <gtest/gtest.h>

#include "brougham/image/image_io.hpp"
#include "support/cli_process.hpp"

using namespace brougham::testing_support;
namespace fs = std::filesystem;

namespace {

const std::string cube = std::string(BROUGHAM_SOURCE_DIR) + "/scenes/meshes/cube.obj";

std::string scene(int frames,
                  const std::string& camera = "position = [0, 1, 4]\nlook_at = [0, 0, 0]",
                  const std::string& background = "[0, 0, 0]") {
    std::string text = "[image]\nwidth = 32\nheight = 24\nbackground = " + background +
                       "\n[camera]\n" + camera + "\n";
    if (frames > 1) text += "[animation]\nframes = " + std::to_string(frames) + "\n";
    return text +
           "[[light]]\ntype = \"directional\"\ndirection = [-0.3, -1, -0.5]\n[[object]]\n"
           "mesh = \"" +
           cube + "\"\n" +
           (frames > 1 ? "spin = { axis = [0, 1, 0], degrees_per_second = 90 }\n" : "");
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

std::string head(const fs::path& file, std::size_t n) {
    return read_file(file).substr(0, n);
}

} // namespace

TEST(EverydayOutput, OffATerminalEachFrameIsALineThenTheSummaryAndStdoutStaysEmpty) {
    TempDir dir;
    write_file(dir.path / "spin.toml", scene(3));
    const ProcessResult run = run_brougham(dir, "render spin.toml -o f_%04d.png");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(run.out, "");
    const auto lines = lines_of(run.err);
    ASSERT_EQ(lines.size(), 4u) << run.err;
    EXPECT_TRUE(lines[0].starts_with("wrote f_0000.png (frame 0, 1/3, ")) << lines[0];
    EXPECT_TRUE(lines[2].starts_with("wrote f_0002.png (frame 2, 3/3, ")) << lines[2];
    EXPECT_TRUE(lines[3].starts_with("render: 3 frames written to ./ in ")) << lines[3];
    EXPECT_EQ(run.err.find('\r'), std::string::npos); // no progress bar in a log
}

TEST(EverydayOutput, QuietPrintsNothingAndVerboseSaysWhatWasLoadedAndEachStage) {
    TempDir dir;
    write_file(dir.path / "spin.toml", scene(2));
    const ProcessResult quiet = run_brougham(dir, "render spin.toml -o f_#.png -q");
    EXPECT_EQ(quiet.exit_code, 0) << quiet.err;
    EXPECT_EQ(quiet.err, "");
    const ProcessResult verbose = run_brougham(dir, "render spin.toml -o f_#.png -v");
    EXPECT_EQ(verbose.exit_code, 0) << verbose.err;
    EXPECT_EQ(count_lines_starting(verbose.err, "loaded "), 1) << verbose.err;
    EXPECT_NE(verbose.err.find("1 object(s)"), std::string::npos) << verbose.err;
    EXPECT_EQ(count_lines_starting(verbose.err, "frame 1: draw "), 1) << verbose.err;
    EXPECT_EQ(count_lines_starting(verbose.err, "render: 2 frames written"), 1) << verbose.err;
    EXPECT_EQ(run_brougham(dir, "render spin.toml -q -v").exit_code, 64); // they exclude each other
    // check and compare take them too.
    fs::create_directory(dir.path / "goldens");
    const ProcessResult check =
        run_brougham(dir, "check spin.toml --golden goldens --update -q --report report");
    EXPECT_EQ(check.exit_code, 0) << check.err;
    EXPECT_EQ(check.err, "");
    const ProcessResult compare = run_brougham(dir, "compare f_0.png f_0.png -q");
    EXPECT_EQ(compare.exit_code, 0) << compare.err;
    EXPECT_EQ(compare.err, "");
}

TEST(EverydayOutput, OnATerminalTheProgressBarIsClearedAndTheLastLineEnds) {
    if (std::system("command -v script >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "util-linux `script` (a pseudo-terminal) is not installed";
    TempDir dir;
    write_file(dir.path / "spin.toml", scene(3));
    // script gives brougham a terminal for stdin, stdout and stderr; its log is what the
    // terminal received.
    const std::string command = std::string("cd ") + quoted(dir.path) + " && " + clean_environment +
                                " script -qec \"'" + BROUGHAM_EXECUTABLE +
                                "' render spin.toml -o f_%04d.png\" typescript >/dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0);
    const std::string terminal = read_file(dir.path / "typescript");
    EXPECT_NE(terminal.find("frame 3/3 ["), std::string::npos) << terminal;
    EXPECT_EQ(terminal.find("wrote f_0000.png"), std::string::npos) << terminal; // bar, not lines
    const std::size_t summary = terminal.find("render: 3 frames written to ./ in ");
    ASSERT_NE(summary, std::string::npos) << terminal;
    // The bar is erased just before the summary, and the summary ends its line.
    EXPECT_EQ(terminal.substr(summary - 4, 4), "\r\033[K") << terminal;
    EXPECT_NE(terminal.find('\n', summary), std::string::npos) << terminal;
}

TEST(EverydayFramePatterns, HashesAndPercentExpandForAnyRangeASingleFrameIncluded) {
    TempDir dir;
    write_file(dir.path / "spin.toml", scene(8));
    EXPECT_EQ(run_brougham(dir, "render spin.toml --frames 5:5 -o f_####.png").exit_code, 0);
    EXPECT_EQ(run_brougham(dir, "render spin.toml --frames 6 -o g_%03d.png").exit_code, 0);
    EXPECT_EQ(run_brougham(dir, "render spin.toml --frames 7 -o 'h_100%%_#.png'").exit_code, 0);
    EXPECT_TRUE(fs::exists(dir.path / "f_0005.png"));
    EXPECT_TRUE(fs::exists(dir.path / "g_006.png"));
    EXPECT_TRUE(fs::exists(dir.path / "h_100%_7.png"));
    EXPECT_FALSE(fs::exists(dir.path / "f_####.png"));
}

TEST(EverydayFramePatterns, AnAnimatedSceneWithoutOutputWritesStemDotFrameNumbers) {
    TempDir dir;
    write_file(dir.path / "spin.toml", scene(3));
    const ProcessResult run = run_brougham(dir, "render spin.toml --frames 1:2");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(dir.entries(),
              (std::vector<std::string>{"spin.0001.png", "spin.0002.png", "spin.toml"}));
}

TEST(EverydayUsage, NoCommandAndAnUnknownOneAreUsageErrorsWithHelp) {
    TempDir dir;
    const ProcessResult none = run_brougham(dir, "");
    EXPECT_EQ(none.exit_code, 64);
    EXPECT_NE(none.err.find("Usage"), std::string::npos) << none.err;
    EXPECT_EQ(count_lines_starting(none.err, "brougham: error: no command given"), 1) << none.err;
    const ProcessResult typo = run_brougham(dir, "rendr scene.toml");
    EXPECT_EQ(typo.exit_code, 64);
    EXPECT_EQ(count_lines_starting(typo.err, "brougham: error: unknown command 'rendr' (did you "
                                             "mean 'render'?"),
              1)
        << typo.err;
    const ProcessResult help = run_brougham(dir, "render --help");
    EXPECT_EQ(help.exit_code, 0);
    EXPECT_NE(help.out.find("Exit code:"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("64 a usage error"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("--view shaded|depth|normals|overdraw"), std::string::npos) << help.out;
    EXPECT_EQ(help.out.find("ENUM"), std::string::npos) << help.out;
}

TEST(EverydayViews, EveryViewWritesTheFormatItsExtensionNames) {
    TempDir dir;
    write_file(dir.path / "s.toml", scene(1));
    for (const std::string view : {"overdraw", "wireframe", "depth", "normals"}) {
        ASSERT_EQ(
            run_brougham(dir, "render s.toml --view " + view + " -o v_" + view + ".exr").exit_code,
            0)
            << view;
        EXPECT_EQ(head(dir.path / ("v_" + view + ".exr"), 4), std::string("\x76\x2f\x31\x01", 4))
            << view << " is not an OpenEXR file";
        ASSERT_EQ(
            run_brougham(dir, "render s.toml --view " + view + " -o v_" + view + ".tif").exit_code,
            0)
            << view;
        const std::string tiff = head(dir.path / ("v_" + view + ".tif"), 4);
        EXPECT_TRUE(tiff == std::string("II*\0", 4) || tiff == std::string("MM\0*", 4))
            << view << " is not a TIFF file";
    }
}

TEST(EverydayViews, TheDepthViewsExrCarriesPlanarZInfOnTheBackgroundAndCoverage) {
    TempDir dir;
    write_file(dir.path / "s.toml", scene(1));
    ASSERT_EQ(run_brougham(dir, "render s.toml -o shaded.exr").exit_code, 0);
    ASSERT_EQ(run_brougham(dir, "render s.toml --view depth -o depth.exr").exit_code, 0);
    const brougham::FloatImage shaded = brougham::read_image(dir.path / "shaded.exr");
    const brougham::FloatImage depth = brougham::read_image(dir.path / "depth.exr");
    const int sz = shaded.find_channel("Z"), dz = depth.find_channel("Z");
    const int sa = shaded.find_channel("A"), da = depth.find_channel("A");
    ASSERT_GE(dz, 0);
    ASSERT_GE(da, 0);
    ASSERT_GE(sz, 0);
    ASSERT_GE(sa, 0);
    int background = 0, covered = 0;
    for (int y = 0; y < depth.height; ++y)
        for (int x = 0; x < depth.width; ++x) {
            EXPECT_EQ(depth.at(x, y, std::size_t(dz)), shaded.at(x, y, std::size_t(sz)));
            EXPECT_EQ(depth.at(x, y, std::size_t(da)), shaded.at(x, y, std::size_t(sa)));
            if (std::isinf(depth.at(x, y, std::size_t(dz)))) {
                ++background;
                EXPECT_GT(depth.at(x, y, std::size_t(dz)), 0.0f);
                EXPECT_EQ(depth.at(x, y, std::size_t(da)), 0.0f);
            } else {
                ++covered;
            }
        }
    EXPECT_GT(background, 0);
    EXPECT_GT(covered, 0);
}

TEST(EverydayEmptyFrame, ACameraLookingAwayWarnsWithTheCauseAndFailsUnderStrict) {
    TempDir dir;
    write_file(dir.path / "away.toml", scene(1, "position = [0, 0, 4]\nlook_at = [0, 0, 8]"));
    const ProcessResult run = run_brougham(dir, "render away.toml");
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(count_lines_starting(run.err, "brougham: warning: away.toml: nothing was drawn: "), 1)
        << run.err;
    EXPECT_NE(run.err.find("behind the camera"), std::string::npos) << run.err;
    const ProcessResult strict = run_brougham(dir, "render away.toml --strict -o strict.png");
    EXPECT_EQ(strict.exit_code, 1) << strict.err;
    EXPECT_FALSE(fs::exists(dir.path / "strict.png"));
    // Inside the cube every face is culled from within.
    write_file(dir.path / "inside.toml", scene(1, "position = [0, 0, 0.2]\nlook_at = [0, 0, -1]"));
    const ProcessResult inside = run_brougham(dir, "render inside.toml");
    EXPECT_NE(inside.err.find("inside the bounds of object.0"), std::string::npos) << inside.err;
}

TEST(EverydayResume, AFrameAnotherSceneDrewIsRenderedAgainAndTheSameSceneIsKept) {
    TempDir dir;
    write_file(dir.path / "spin.toml", scene(2));
    ASSERT_EQ(run_brougham(dir, "render spin.toml -o f_#.png").exit_code, 0);
    const ProcessResult same = run_brougham(dir, "render spin.toml -o f_#.png --resume");
    EXPECT_EQ(same.exit_code, 0) << same.err;
    EXPECT_EQ(count_lines_starting(same.err, "kept f_0.png"), 1) << same.err;
    EXPECT_EQ(count_lines_starting(same.err, "render: 0 frames written"), 1) << same.err;

    const std::string before = read_file(dir.path / "f_1.png");
    write_file(dir.path / "spin.toml",
               scene(2, "position = [0, 1, 4]\nlook_at = [0, 0, 0]", "[0.2, 0.2, 0.2]"));
    const ProcessResult other = run_brougham(dir, "render spin.toml -o f_#.png --resume");
    EXPECT_EQ(other.exit_code, 0) << other.err;
    EXPECT_EQ(count_lines_starting(other.err, "rendering f_1.png again: it was rendered from "
                                              "another scene"),
              1)
        << other.err;
    EXPECT_NE(read_file(dir.path / "f_1.png"), before);
}

TEST(EverydayOutputs, DashWritesThePngToStdoutAndEveryOutputCarriesItsProvenance) {
    TempDir dir;
    write_file(dir.path / "s.toml", scene(1));
    const ProcessResult piped = run_brougham(dir, "render s.toml -o -");
    ASSERT_EQ(piped.exit_code, 0) << piped.err;
    EXPECT_EQ(piped.out.substr(0, 8), "\x89PNG\r\n\x1a\n");
    EXPECT_EQ(count_lines_starting(piped.err, "render: 1 frame written to stdout"), 1) << piped.err;
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"s.toml"}));

    for (const std::string name : {"p.png", "p.exr"}) {
        ASSERT_EQ(run_brougham(dir, "render s.toml -o " + name).exit_code, 0);
        const brougham::ImageMetadata metadata = brougham::read_image_metadata(dir.path / name);
        EXPECT_TRUE(brougham::metadata_value(metadata, "Software").starts_with("brougham "))
            << name;
        EXPECT_EQ(brougham::metadata_value(metadata, "brougham:rasterizer"), "tiled") << name;
        EXPECT_FALSE(brougham::metadata_value(metadata, "brougham:simd").empty()) << name;
        EXPECT_TRUE(
            brougham::metadata_value(metadata, "brougham:scene-hash").starts_with("fnv1a64:"))
            << name;
    }
}

TEST(EverydayOutputs, CheckReportShowsWhatMadeTheGoldenAndTheNewImage) {
    TempDir dir;
    write_file(dir.path / "s.toml", scene(1));
    ASSERT_EQ(run_brougham(dir, "check s.toml --golden goldens --update --report r").exit_code, 0);
    // Another scene of the same name: the golden's hash is not the new image's.
    write_file(dir.path / "s.toml",
               scene(1, "position = [0, 1, 4]\nlook_at = [0, 0, 0]", "[0.5, 0.5, 0.5]"));
    EXPECT_EQ(run_brougham(dir, "check s.toml --golden goldens --report r").exit_code, 2);
    const std::string page = read_file(dir.path / "r" / "index.html");
    EXPECT_NE(page.find("golden made by"), std::string::npos);
    EXPECT_NE(page.find("new made by"), std::string::npos);
    EXPECT_NE(page.find(" · tiled rasterizer · "), std::string::npos);
    EXPECT_NE(page.find("the golden was drawn from another version of the scene"),
              std::string::npos);
}
