// `brougham check` on animation frames (`[test] frames`, golden_check.hpp): each listed frame is
// its own case, drawn exactly as `brougham render --frames` draws it (a keyframed slerp and a
// spin that accumulates frame by frame), compared with <stem>.<frame>.png (and .exr); a wrong
// golden for one frame fails naming that frame; bad frame lists are located parse errors; the
// orphan listing knows which frame goldens a scene uses.
#include "brougham/golden/golden_check.hpp"

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/cli_process.hpp"

using namespace brougham;
namespace fs = std::filesystem;
using namespace brougham::testing_support;

namespace {

// Twelve frames at 12 fps: a cube keyframed (slerp and lerp) and a torus spinning about y.
// `animation` and `test` are the first lines, so tests can replace them; meshes by absolute path.
std::string animated_scene(const std::string& animation = "[animation]\nfps = 12\nframes = 12\n",
                           const std::string& test = "[test]\nframes = [0, 5, 11]\n") {
    const std::string meshes = (fs::path(BROUGHAM_SOURCE_DIR) / "scenes" / "meshes").string();
    return animation + test + R"(
[image]
width = 160
height = 90
background = [0.02, 0.02, 0.03]

[camera]
position = [0.0, 0.8, 4.0]
look_at = [0.0, 0.0, 0.0]
fov_y = 40.0

[[light]]
type = "directional"
direction = [-0.5, -1.0, -0.6]

[[object]]
mesh = ")" +
           meshes + R"(/cube.obj"
scale = 0.5
normals = "flat"
material = { shading = "lambert", color = [0.8, 0.3, 0.3] }
[[object.keyframe]]
time = 0.0
position = [-0.9, 0.0, 0.0]
orientation = { axis = [0.0, 1.0, 0.0], angle = 0.0 }
[[object.keyframe]]
time = 0.9
position = [-0.9, 0.5, 0.0]
orientation = { axis = [1.0, 1.0, 0.0], angle = 120.0 }

[[object]]
mesh = ")" +
           meshes + R"(/torus.obj"
position = [0.9, 0.0, 0.0]
scale = 0.5
orientation = { axis = [1.0, 0.0, 0.0], angle = 60.0 }
spin = { axis = [0.0, 1.0, 0.0], degrees_per_second = 200.0 }
material = { shading = "lambert", color = [0.25, 0.55, 0.85] }
)";
}

// scenes/anim.toml and its frame goldens, made by `check --update`.
struct FramesFixture {
    TempDir dir;
    fs::path scenes = dir.path / "scenes", golden = dir.path / "golden",
             report = dir.path / "report", scene = scenes / "anim.toml";
    ProcessResult made;
    FramesFixture() {
        fs::create_directories(scenes);
        fs::create_directories(golden);
        write_file(scene, animated_scene());
        made = run_brougham(dir, "check " + quoted(scene) + " --golden " + quoted(golden) +
                                     " --update --report " + quoted(dir.path / "setup-report"));
    }
    std::string args() const {
        return quoted(scene) + " --golden " + quoted(golden) + " --report " + quoted(report);
    }
    fs::path frame_golden(int frame, const char* extension = ".png") const {
        return golden / ("anim." + std::to_string(frame) + extension);
    }
};

} // namespace

TEST(CheckFrames, EachListedFrameIsTheSequenceRenderersFrameByteForByte) {
    FramesFixture f;
    ASSERT_EQ(f.made.exit_code, 0) << f.made.err;
    EXPECT_EQ(count_lines_starting(f.made.err, "wrote "), 3) << f.made.err;
    EXPECT_FALSE(fs::exists(f.golden / "anim.png")) << "a framed scene has no <stem> golden";

    const fs::path sequence = f.dir.path / "sequence";
    fs::create_directories(sequence);
    const ProcessResult rendered =
        run_brougham(f.dir, "render " + quoted(f.scene) + " --frames 0:11 -o " +
                                quoted(sequence / "frame_%02d.png"));
    ASSERT_EQ(rendered.exit_code, 0) << rendered.err;
    for (int frame : {0, 5, 11}) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%02d.png", frame);
        EXPECT_TRUE(read_file(f.frame_golden(frame)) == read_file(sequence / name))
            << "golden of frame " << frame << " differs from `render --frames`' " << name;
    }
    // The frames differ: the keyframes and the spin really moved things.
    EXPECT_NE(read_file(f.frame_golden(0)), read_file(f.frame_golden(5)));
    EXPECT_NE(read_file(f.frame_golden(5)), read_file(f.frame_golden(11)));

    // An EXR golden of a frame is compared too (rendered beside the golden folder, which
    // --update marked and `render` therefore refuses, then copied in).
    ASSERT_EQ(run_brougham(f.dir, "render " + quoted(f.scene) + " --frames 5:5 -o " +
                                      quoted(f.dir.path / "anim.5.exr"))
                  .exit_code,
              0);
    fs::copy_file(f.dir.path / "anim.5.exr", f.frame_golden(5, ".exr"));
    const ProcessResult run = run_brougham(f.dir, "check " + f.args());
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(count_lines_starting(run.err, "PASS  anim.0: identical to "), 1) << run.err;
    EXPECT_EQ(count_lines_starting(run.err, "PASS  anim.5: identical to "), 2) << run.err;
    EXPECT_EQ(count_lines_starting(run.err, "PASS  anim.11: identical to "), 1) << run.err;
    EXPECT_NE(run.err.find("check: 1 scene (3 cases): 3 PASS;"), std::string::npos) << run.err;
    EXPECT_EQ(count_lines_starting(run.err, "orphan: "), 0) << run.err;
}

TEST(CheckFrames, AWrongGoldenForOneFrameFailsNamingThatFrame) {
    FramesFixture f;
    ASSERT_EQ(f.made.exit_code, 0) << f.made.err;
    const std::string right = read_file(f.frame_golden(5));
    fs::copy_file(f.frame_golden(0), f.frame_golden(5), fs::copy_options::overwrite_existing);

    const ProcessResult run = run_brougham(f.dir, "check " + f.args());
    EXPECT_EQ(run.exit_code, 2) << run.err;
    EXPECT_EQ(count_lines_starting(run.err, "FAILURE  anim.5: " + f.frame_golden(5).string()), 1)
        << run.err;
    EXPECT_EQ(count_lines_starting(run.err, "PASS  anim.0: identical"), 1) << run.err;
    EXPECT_EQ(count_lines_starting(run.err, "PASS  anim.11: identical"), 1) << run.err;
    EXPECT_NE(run.err.find("check: 1 scene (3 cases): 2 PASS, 1 FAILURE;"), std::string::npos)
        << run.err;
    EXPECT_TRUE(read_file(f.report / "anim.5.new.png") == right) << "the new image is frame 5";
    EXPECT_TRUE(fs::exists(f.report / "anim.5.diff.png"));
    for (const char* passing : {"anim.0.new.png", "anim.11.new.png", "anim.new.png"})
        EXPECT_FALSE(fs::exists(f.report / passing)) << passing;

    // Each frame is its own case in the JUnit XML and the page; the failing one first.
    const std::string junit = read_file(f.report / "junit.xml");
    EXPECT_NE(junit.find("tests=\"3\" failures=\"1\" errors=\"0\""), std::string::npos) << junit;
    const std::size_t case5 = junit.find("<testcase classname=\"golden\" name=\"anim.5\"");
    ASSERT_NE(case5, std::string::npos) << junit;
    EXPECT_EQ(junit.find("<failure"), junit.find("<failure", case5)) << "only anim.5 fails";
    EXPECT_LT(junit.find("<failure", case5), junit.find("</testcase>", case5)) << junit;
    EXPECT_NE(junit.find("name=\"anim.0\""), std::string::npos);
    EXPECT_NE(junit.find("name=\"anim.11\""), std::string::npos);
    const std::string html = read_file(f.report / "index.html");
    const std::size_t failing = html.find("data-name=\"anim.5\"");
    ASSERT_NE(failing, std::string::npos);
    EXPECT_LT(failing, html.find("data-name=\"anim.0\""));
    EXPECT_LT(failing, html.find("data-name=\"anim.11\""));
    EXPECT_NE(html.find("1 failing of 3 cases"), std::string::npos);

    // --update rewrites that frame's golden only.
    const ProcessResult update = run_brougham(f.dir, "check " + f.args() + " --update");
    EXPECT_EQ(update.exit_code, 0) << update.err;
    EXPECT_EQ(count_lines_starting(update.err, "wrote "), 1) << update.err;
    EXPECT_EQ(count_lines_starting(update.err, "wrote " + f.frame_golden(5).string()), 1);
    EXPECT_TRUE(read_file(f.frame_golden(5)) == right);
}

TEST(CheckFrames, BadFrameListsAreLocatedErrorsNamingTheSceneAndKey) {
    TempDir dir;
    fs::create_directories(dir.path / "golden");
    const fs::path scene = dir.path / "anim.toml";
    const auto check = [&](const std::string& text) {
        write_file(scene, text);
        return run_brougham(dir, "check " + quoted(scene) + " --golden " +
                                     quoted(dir.path / "golden") + " --report " +
                                     quoted(dir.path / "report"));
    };
    ProcessResult run =
        check(animated_scene("[animation]\nfps = 12\nframes = 12\n", "[test]\nframes = [0, 12]\n"));
    EXPECT_EQ(run.exit_code, 4);
    EXPECT_EQ(count_lines_starting(run.err, "FILE ERROR  anim: " + scene.string() +
                                                ":5:14: test.frames: frame 12 is outside the "
                                                "animation (0 to 11)"),
              1)
        << run.err;

    run = check(animated_scene("", "[test]\nframes = [0]\n"));
    EXPECT_EQ(run.exit_code, 4);
    EXPECT_EQ(count_lines_starting(run.err, "FILE ERROR  anim: " + scene.string() +
                                                ":2:10: test.frames: the scene has no [animation] "
                                                "table (a still scene is checked at frame 0; "
                                                "leave out frames)"),
              1)
        << run.err;
    const std::string junit = read_file(dir.path / "report" / "junit.xml");
    EXPECT_NE(junit.find("name=\"anim\""), std::string::npos) << "one case, named after the stem";
    // In the JUnit XML the scene is what is wrong: a failure whose message is the located error.
    EXPECT_NE(junit.find("<failure type=\"SCENE ERROR\" message=\"" + scene.string() +
                         ":2:10: test.frames: "),
              std::string::npos)
        << junit;
    EXPECT_TRUE(fs::is_empty(dir.path / "golden"));
}

TEST(CheckFrames, OrphansAreTheGoldensNoCheckedFrameUses) {
    TempDir dir;
    write_file(dir.path / "anim.toml", animated_scene()); // frames 0, 5, 11
    write_file(dir.path / "still.toml", "[camera]\nposition = [0, 0, 3]\nlook_at = [0, 0, 0]\n"
                                        "[[object]]\nmesh = \"cube.obj\"\n");
    write_file(dir.path / "broken.toml", "[camera\n"); // its frames cannot be known
    const fs::path golden = dir.path / "golden";
    fs::create_directories(golden);
    for (const char* name :
         {"anim.0.png", "anim.5.exr", "anim.11.png", "anim.png", "anim.3.png", "still.png",
          "still.exr", "still.0.png", "broken.png", "broken.7.png", "gone.png", "gone.2.png"})
        write_file(golden / name, "");
    std::vector<std::string> names;
    for (const fs::path& o : find_orphan_goldens(golden, {dir.path / "anim.toml"}))
        names.push_back(o.filename().string());
    EXPECT_EQ(names, (std::vector<std::string>{"anim.3.png", "anim.png", "gone.2.png", "gone.png",
                                               "still.0.png"}));
}
