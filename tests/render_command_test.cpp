// `brougham render` as a process: outputs, frames, shards, resume, errors and exit codes.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_process.hpp"

using namespace brougham::testing_support;
namespace fs = std::filesystem;

namespace {

const std::string cube = std::string(BROUGHAM_SOURCE_DIR) + "/scenes/meshes/cube.obj";

std::string spinning_cube_scene(int frames) {
    return "[image]\nwidth = 96\nheight = 64\n[camera]\nposition = [0, 1, 4]\nlook_at = [0, 0, 0]\n"
           "[animation]\nfps = 12\nframes = " +
           std::to_string(frames) +
           "\n[[light]]\ntype = \"directional\"\ndirection = [-0.3, -1, -0.5]\n"
           "[[object]]\nmesh = \"" +
           cube + "\"\nspin = { axis = [0, 1, 0], degrees_per_second = 120 }\n";
}

} // namespace

TEST(RenderCommand, WritesSceneStemPngInTheCurrentFolderByDefault) {
    TempDir dir;
    write_file(dir.path / "cube.toml", spinning_cube_scene(1));
    const ProcessResult run = run_brougham(dir, "render cube.toml");
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_TRUE(fs::exists(dir.path / "cube.png"));
}

TEST(RenderCommand, ShardsTogetherGiveExactlyTheUnshardedFrames) {
    TempDir dir;
    write_file(dir.path / "spin.toml", spinning_cube_scene(7));
    fs::create_directories(dir.path / "all");
    fs::create_directories(dir.path / "sharded");
    ASSERT_EQ(run_brougham(dir, "render spin.toml --frames 0:6 -o all/f_%02d.png").exit_code, 0);
    for (int i = 0; i < 3; ++i)
        ASSERT_EQ(run_brougham(dir, "render spin.toml --frames 0:6 --shard " + std::to_string(i) +
                                        "/3 -o sharded/f_%02d.png")
                      .exit_code,
                  0);
    int count = 0;
    for (const auto& entry : fs::directory_iterator(dir.path / "all")) {
        const fs::path twin = dir.path / "sharded" / entry.path().filename();
        ASSERT_TRUE(fs::exists(twin)) << twin;
        EXPECT_EQ(read_file(entry.path()), read_file(twin)) << entry.path().filename();
        ++count;
    }
    EXPECT_EQ(count, 7);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path / "sharded"), {}), 7);
}

TEST(RenderCommand, ResumeSkipsFramesAlreadyOnDisk) {
    TempDir dir;
    write_file(dir.path / "spin.toml", spinning_cube_scene(3));
    fs::create_directories(dir.path / "out");
    // A whole frame of the right size is kept, whatever it shows: frame 2's image as f_1 stays.
    ASSERT_EQ(run_brougham(dir, "render spin.toml --frames 1:2 -o out/f_%d.png").exit_code, 0);
    fs::copy_file(dir.path / "out" / "f_2.png", dir.path / "out" / "f_1.png",
                  fs::copy_options::overwrite_existing);
    const std::string kept = read_file(dir.path / "out" / "f_1.png");
    // A 0-byte frame (a run killed while writing it) is rendered again, with a warning.
    write_file(dir.path / "out" / "f_2.png", "");
    const ProcessResult run = run_brougham(dir, "render spin.toml -o out/f_%d.png --resume");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(read_file(dir.path / "out" / "f_1.png"), kept);
    EXPECT_TRUE(fs::exists(dir.path / "out" / "f_0.png"));
    EXPECT_GT(fs::file_size(dir.path / "out" / "f_2.png"), 0u);
    EXPECT_EQ(count_lines_starting(run.err, "brougham: warning: out/f_2.png: --resume: it cannot "
                                            "be decoded"),
              1)
        << run.err;
}

TEST(RenderCommand, AFullSpinReturnsToTheFirstFrame) {
    TempDir dir;
    // 120°/s at 12 fps: frame 36 is one whole turn after frame 0.
    write_file(dir.path / "spin.toml", spinning_cube_scene(37));
    fs::create_directories(dir.path / "out");
    ASSERT_EQ(
        run_brougham(dir, "render spin.toml --frames 0:36 --shard 0/36 -o out/f_%d.png").exit_code,
        0);
    EXPECT_EQ(read_file(dir.path / "out" / "f_0.png"), read_file(dir.path / "out" / "f_36.png"));
}

TEST(RenderCommand, BadArgumentsAreErrorsThatWriteNothing) {
    TempDir dir;
    write_file(dir.path / "spin.toml", spinning_cube_scene(5));
    write_file(dir.path / "scene.png", spinning_cube_scene(5)); // a scene with an image's name
    struct Case {
        std::string arguments, message;
        int exit_code;
    };
    const Case cases[] = {
        // Usage errors (64): the arguments themselves are wrong.
        {"render spin.toml -o one.png",
         "-o one.png: 5 frames need a frame number in the name, e.g. -o one_%04d.png (or a run "
         "of #: four # are four digits)",
         64},
        {"render spin.toml --frames 0:9 -o f_%d.png", "--frames 0:9: the scene has 5 frames", 64},
        {"render spin.toml --frames 3:x -o f_%d.png", "--frames 3:x: expected A:B", 64},
        {"render spin.toml --shard 2/2 -o f_%d.png", "--shard 2/2: needs 0 <= i < n", 64},
        {"render spin.toml --shard 1 -o f_%d.png", "--shard 1: expected i/n, e.g. 0/4", 64},
        {"render spin.toml -o f_%d.gif",
         "-o f_%d.gif: unknown image format (use .png, .exr, .tif, .hdr, .jpg, .bmp, .tga or "
         ".ppm)",
         64},
        {"render spin.toml -o f_%d_%d.png", "-o f_%d_%d.png: more than one frame-number field", 64},
        {"render spin.toml -o f_%d_##.png", "-o f_%d_##.png: more than one frame-number field", 64},
        {"render spin.toml -o f_%s.png", "-o f_%s.png: only %d, %Nd or %0Nd (or a run of #)", 64},
        {"render spin.toml --width 0", "--width: must be an integer from 1 to 16384 (got '0')", 64},
        {"render spin.toml --view sideways",
         "--view: unknown view 'sideways' (known: shaded, depth, normals, overdraw, "
         "overdraw-heat, uv, barycentric, wireframe, tiles)",
         64},
        {"render", "render: SCENE is required (see brougham render --help)", 64},
        // Bad input (1): the files.
        {"render spin.toml -o missing/f_%d.png", "the folder 'missing' does not exist", 1},
        {"render scene.png -o scene.png --frames 0", "refusing to overwrite the scene file", 1},
        {"render nope.toml", "nope.toml", 1},
    };
    for (const Case& c : cases) {
        const ProcessResult run = run_brougham(dir, c.arguments);
        EXPECT_EQ(run.exit_code, c.exit_code) << c.arguments << "\n" << run.err;
        EXPECT_NE(run.err.find(c.message), std::string::npos) << c.arguments << "\n" << run.err;
        // One line, with the prefix.
        EXPECT_EQ(run.err.rfind("brougham: error: ", 0), 0u) << run.err;
        EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
        EXPECT_EQ(run.out, "") << c.arguments;
    }
    // Nothing but the two scenes in the folder, unchanged.
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), {}), 2);
    EXPECT_EQ(read_file(dir.path / "scene.png"), spinning_cube_scene(5));
}

TEST(RenderCommand, StatsIsOneJsonLineNamingTheRasterizer) {
    TempDir dir;
    write_file(dir.path / "cube.toml", spinning_cube_scene(1));
    for (const std::string rasterizer : {"tiled", "reference"}) {
        const ProcessResult run =
            run_brougham(dir, "render cube.toml --stats --rasterizer " + rasterizer);
        ASSERT_EQ(run.exit_code, 0) << run.err;
        EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1);
        auto j = nlohmann::ordered_json::parse(run.out);
        EXPECT_EQ(j.begin().key(), "rasterizer") << run.out;
        EXPECT_EQ(j["rasterizer"], rasterizer);
        EXPECT_EQ(j["triangles_in"], 12);
        for (const char* stage :
             {"draw", "parse_load", "resolve", "total", "write", "binning", "clip_setup", "raster",
              "shadow", "vertex", "mesh_read", "mesh_prepare", "obj_parse", "mesh_post"})
            EXPECT_TRUE(j["ms"][stage].is_number()) << stage << "\n" << run.out;
        // The mesh's steps are parts of the load phase.
        const double mesh_steps =
            j["ms"]["mesh_read"].get<double>() + j["ms"]["mesh_prepare"].get<double>() +
            j["ms"]["obj_parse"].get<double>() + j["ms"]["mesh_post"].get<double>();
        EXPECT_GT(j["ms"]["obj_parse"].get<double>(), 0.0) << run.out;
        EXPECT_LE(mesh_steps, j["ms"]["parse_load"].get<double>()) << run.out;
    }
}

TEST(RenderCommand, BroughamThreadsSetsTheDefaultThreadCountAndIsChecked) {
    TempDir dir;
    write_file(dir.path / "cube.toml", spinning_cube_scene(1));
    const ProcessResult set =
        run_brougham(dir, "render cube.toml --stats", clean_environment + " BROUGHAM_THREADS=3");
    ASSERT_EQ(set.exit_code, 0) << set.err;
    EXPECT_EQ(nlohmann::json::parse(set.out)["threads"], 3) << set.out;
    // --threads wins over the variable.
    const ProcessResult option = run_brougham(dir, "render cube.toml --stats --threads 2",
                                              clean_environment + " BROUGHAM_THREADS=3");
    ASSERT_EQ(option.exit_code, 0) << option.err;
    EXPECT_EQ(nlohmann::json::parse(option.out)["threads"], 2) << option.out;
    // A value that is not a thread count is a usage error naming the variable.
    const ProcessResult bad =
        run_brougham(dir, "render cube.toml", clean_environment + " BROUGHAM_THREADS=lots");
    EXPECT_EQ(bad.exit_code, 64);
    EXPECT_EQ(bad.err, "brougham: error: BROUGHAM_THREADS=lots: must be an integer from 1 to "
                       "1024\n");
}

TEST(RenderCommand, AMissingMeshIsNamedByItsObjectIndex) {
    TempDir dir;
    write_file(dir.path / "two.toml",
               "[camera]\nposition = [0, 0, 4]\nlook_at = [0, 0, 0]\n[[object]]\nmesh = \"" + cube +
                   "\"\n[[object]]\nmesh = \"gone.obj\"\n");
    const ProcessResult run = run_brougham(dir, "render two.toml");
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.err.find("two.toml:7:8: object.1.mesh: cannot open"), std::string::npos)
        << run.err;
}

TEST(RenderCommand, UndefinedUsemtlWarnsWithItsLineAndIsAnErrorUnderStrict) {
    TempDir dir;
    write_file(dir.path / "m.obj", "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nvt 0 0\nvt 1 1\n"
                                   "usemtl nope\nf 1/1 2/2 3/2\n");
    write_file(dir.path / "m.toml", "[camera]\nposition = [0, 0, 3]\nlook_at = [0, 0, 0]\n"
                                    "[[object]]\nmesh = \"m.obj\"\n");
    const std::string where = "m.obj:6: usemtl 'nope': "; // the path as the scene gives it
    const ProcessResult run = run_brougham(dir, "render m.toml -o out.png");
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(run.err.substr(0, run.err.find("render: ")),
              "brougham: warning: " + where +
                  "no such material (no MTL file was read); its faces are drawn as a "
                  "magenta/black checker\n");
    EXPECT_EQ(count_lines_starting(run.err, "render: 1 frame written to out.png in "), 1)
        << run.err;
    EXPECT_TRUE(fs::exists(dir.path / "out.png"));

    fs::remove(dir.path / "out.png");
    const ProcessResult strict = run_brougham(dir, "render m.toml -o out.png --strict");
    EXPECT_EQ(strict.exit_code, 1);
    EXPECT_EQ(strict.err,
              "brougham: error: " + where +
                  "no such material (no MTL file was read) (an error under --strict); named by "
                  "object.0.mesh at m.toml:5:8\n");
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"m.obj", "m.toml"}));
}
