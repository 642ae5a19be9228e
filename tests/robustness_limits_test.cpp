// Resource limits (docs/robustness.md): image size and samples, the memory budget
// checked before allocating, extreme coordinates that must not hang, and one load per file.

#include <gtest/gtest.h>

#include "brougham/assets/mesh_cache.hpp"
#include "brougham/raster/framebuffer.hpp"
#include "brougham/render/memory_budget.hpp"
#include "brougham/scene/scene.hpp"
#include "brougham/scene/scene_assets.hpp"
#include "brougham/scene/scene_parser.hpp"
#include "support/cli_process.hpp"

using namespace brougham::testing_support;
namespace fs = std::filesystem;

namespace {

const std::string cube = std::string(BROUGHAM_SOURCE_DIR) + "/scenes/meshes/cube.obj";

std::string scene_text(const std::string& mesh, const std::string& image, bool fit) {
    return "[image]\n" + image + "\n[camera]\nposition = [0, 1, 4]\nlook_at = [0, 0, 0]\n" +
           "[[light]]\ntype = \"directional\"\ndirection = [-0.3, -1, -0.5]\n" +
           "[[object]]\nmesh = '" + mesh + "'\ncull = \"none\"\nfit = " + (fit ? "true" : "false") +
           "\n";
}

} // namespace

TEST(MemoryBudget, FramebufferByteCountIsWhatItsBuffersHold) {
    for (const int samples : {1, 4}) {
        const brougham::Framebuffer fb(10, 20, samples);
        const std::uint64_t held = fb.colors().size() * sizeof(fb.colors()[0]) +
                                   fb.depths().size() * sizeof(fb.depths()[0]) +
                                   fb.object_ids().size() * sizeof(fb.object_ids()[0]) +
                                   fb.overdraw().size() * sizeof(fb.overdraw()[0]);
        EXPECT_EQ(brougham::Framebuffer::byte_count(10, 20, samples), held) << samples;
    }
}

TEST(MemoryBudget, FramebufferEstimateCountsEverySample) {
    EXPECT_EQ(brougham::estimate_framebuffer_bytes(10, 20, 1), 200u * (28 + 24));
    // Per sample colour 16, depth 4, id 4; per pixel overdraw 4, resolved image 20, output 4.
    EXPECT_EQ(brougham::estimate_framebuffer_bytes(10, 20, 4), 200u * (4 * 24 + 4 + 24));
    // The largest accepted image at 4x: far beyond the budget, and no 32-bit overflow.
    EXPECT_GT(brougham::estimate_framebuffer_bytes(16384, 16384, 4), brougham::memory_budget_bytes);
    // A 4K frame at 4x fits easily.
    EXPECT_LT(brougham::estimate_framebuffer_bytes(3840, 2160, 4),
              brougham::memory_budget_bytes / 4);
}

TEST(MemoryBudget, RenderBeyondTheBudgetIsAClearErrorBeforeAllocating) {
    TempDir dir;
    write_file(dir.path / "huge.toml",
               scene_text(cube, "width = 16384\nheight = 16384\nsamples = 4", false));
    const ProcessResult run = run_brougham(dir, "render huge.toml -o out.png", "timeout 20");
    EXPECT_EQ(run.exit_code, 1) << run.err;
    // The scene is named as given on the command line; 16384² pixels × (4 × 24 + 4 + 24) bytes
    // = 31.0 GiB, and the tiled rasterizer's frame arena, 64 MiB.
    EXPECT_EQ(run.err, "brougham: error: huge.toml: the render needs about 31.1 GiB (framebuffer "
                       "16384x16384 at 4 sample(s): 31.0 GiB, meshes: 0.0 GiB, frame arena: "
                       "0.1 GiB), more than "
                       "brougham's 8.0 GiB budget; lower [image] width/height or samples, or use "
                       "smaller meshes\n");
    EXPECT_FALSE(fs::exists(dir.path / "out.png"));
}

TEST(ImageLimits, SideBeyondTheMaximumIsRefused) {
    TempDir dir;
    write_file(dir.path / "wide.toml", scene_text(cube, "width = 16385", false));
    const ProcessResult run = run_brougham(dir, "render wide.toml -o out.png");
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.err.find("wide.toml:2:9: image.width: must be between 1 and 16384 (got 16385)"),
              std::string::npos)
        << run.err;
    EXPECT_EQ(run_brougham(dir, "render wide.toml -o out.png --width 16385").exit_code, 64);
    EXPECT_FALSE(fs::exists(dir.path / "out.png"));
}

TEST(ImageLimits, SamplesOtherThanOneOrFourAreRefused) {
    TempDir dir;
    write_file(dir.path / "s.toml", scene_text(cube, "samples = 16", false));
    const ProcessResult run = run_brougham(dir, "render s.toml -o out.png");
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.err.find("image.samples: must be 1 or 4 (got 16)"), std::string::npos) << run.err;
}

// Huge, tiny and denormal coordinates, with and without `fit`: each render finishes within
// 10 s with exit 0 (degenerate triangles are dropped) or one clear error line.
class ExtremeCoordinates : public ::testing::TestWithParam<const char*> {};

TEST_P(ExtremeCoordinates, RenderWithoutHangOrCrash) {
    const std::string scale = GetParam();
    TempDir dir;
    std::string obj;
    for (const char* v : {"-1 -1 0", "1 -1 0", "1 1 0", "-1 1 0", "0 0 1"}) {
        obj += "v";
        std::string number;
        for (const char* c = v;; ++c) {
            if (*c == ' ' || *c == '\0') {
                obj += " " + (number == "0" ? std::string("0") : number + scale);
                number.clear();
                if (!*c) break;
            } else {
                number += *c;
            }
        }
        obj += "\n";
    }
    obj += "f 1 2 3\nf 1 3 4\nf 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\n";
    write_file(dir.path / "m.obj", obj);
    for (const bool fit : {false, true}) {
        SCOPED_TRACE(std::string("fit = ") + (fit ? "true" : "false"));
        write_file(dir.path / "s.toml",
                   scene_text((dir.path / "m.obj").string(), "width = 64\nheight = 48", fit));
        const ProcessResult run = run_brougham(dir, "render s.toml -o out.png", "timeout 10");
        if (run.exit_code == 0) {
            EXPECT_TRUE(fs::exists(dir.path / "out.png"));
        } else {
            EXPECT_EQ(run.exit_code, 1) << "crash or timeout (124): " << run.err;
            EXPECT_EQ(run.err.rfind("brougham: error: ", 0), 0u) << run.err;
        }
        fs::remove(dir.path / "out.png");
    }
}

INSTANTIATE_TEST_SUITE_P(Scales, ExtremeCoordinates,
                         ::testing::Values("e30", "e-30", "e-40", "e-44", "e37"));

TEST(MeshCache, ASceneReferencingOneFileThousandsOfTimesLoadsItOnce) {
    std::string text = "[camera]\nposition = [0, 1, 4]\nlook_at = [0, 0, 0]\n";
    for (int i = 0; i < 3000; ++i)
        text += "[[object]]\nmesh = '" +
                (i % 2 ? cube
                       : std::string(BROUGHAM_SOURCE_DIR) + "/scenes/meshes/../meshes/cube.obj") +
                "'\nposition = [" + std::to_string(i % 50) + ", 0, 0]\n";
    brougham::Diagnostics diagnostics;
    const brougham::Scene scene = brougham::parse_scene_text(text, "many.toml", diagnostics);
    ASSERT_EQ(scene.objects.size(), 3000u);
    brougham::MeshCache cache;
    brougham::load_scene_assets(scene, cache, diagnostics);
    EXPECT_EQ(cache.files_loaded(), 1u);
    // The memory estimate counts the file once too.
    EXPECT_EQ(brougham::estimate_render_memory(scene).meshes,
              fs::file_size(cube) * brougham::mesh_bytes_per_file_byte);
}
