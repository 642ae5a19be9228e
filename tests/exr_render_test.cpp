// `brougham render -o x.exr` end to end: a world point through the file's own worldToNDC
// (read the Imath, row-vector way) lands on the pixel where it was drawn, and Z there is its
// planar depth (−z in camera space), +inf where nothing was drawn.

#include <cmath>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "support/cli_process.hpp"

using namespace brougham::testing_support;

TEST(ExrRender, AWorldPointThroughWorldToNdcLandsWhereItWasDrawn) {
    TempDir dir;
    const std::string cube = std::string(BROUGHAM_SOURCE_DIR) + "/scenes/meshes/cube.obj";
    // A cube of side 0.2 (cube.obj has side 2) whose front face centre is (0.2, 0.1, 0.15).
    write_file(dir.path / "cube.toml",
               "[image]\nwidth = 160\nheight = 120\n[camera]\nposition = [0.5, 0.4, 3]\n"
               "look_at = [0, 0, 0]\n[[object]]\nmesh = \"" +
                   cube +
                   "\"\nposition = [0.2, 0.1, 0.05]\nscale = 0.1\n"
                   "material = { shading = \"unlit\", color = [1, 0, 0] }\n");
    const ProcessResult run = run_brougham(dir, "render cube.toml -o cube.exr");
    ASSERT_EQ(run.exit_code, 0) << run.err;

    auto in = OIIO::ImageInput::open((dir.path / "cube.exr").string());
    ASSERT_TRUE(in);
    const OIIO::ImageSpec& spec = in->spec();
    float world_to_ndc[4][4], world_to_camera[4][4];
    ASSERT_TRUE(spec.getattribute("worldToNDC", OIIO::TypeMatrix44, world_to_ndc));
    ASSERT_TRUE(spec.getattribute("worldToCamera", OIIO::TypeMatrix44, world_to_camera));
    std::vector<float> pixels(std::size_t(spec.width) * spec.height * spec.nchannels);
    ASSERT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeFloat, pixels.data()));
    const int a = spec.channelindex("A"), z = spec.channelindex("Z");
    ASSERT_GE(a, 0);
    ASSERT_GE(z, 0);

    // Row-vector: p' = p · M, i.e. p'[j] = Σ p[i] M[i][j].
    const float p[4] = {0.2f, 0.1f, 0.15f, 1.0f};
    float clip[4] = {}, eye[4] = {};
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            clip[j] += p[i] * world_to_ndc[i][j];
            eye[j] += p[i] * world_to_camera[i][j];
        }
    const float x = (clip[0] / clip[3] * 0.5f + 0.5f) * float(spec.width);
    const float y = (0.5f - clip[1] / clip[3] * 0.5f) * float(spec.height);
    const int px = int(std::floor(x)), py = int(std::floor(y));
    ASSERT_TRUE(px > 0 && py > 0 && px < spec.width - 1 && py < spec.height - 1) << x << ", " << y;
    const auto at = [&](int ix, int iy, int c) {
        return pixels[(std::size_t(iy) * spec.width + ix) * spec.nchannels + c];
    };
    EXPECT_EQ(at(px, py, a), 1.0f) << "nothing drawn at the projected point " << px << ", " << py;
    // The pixel centre is up to half a pixel from the point; the face is tilted, so its depth
    // changes by about 1e-3 over that.
    EXPECT_NEAR(at(px, py, z), -eye[2], 3e-3f) << "planar depth at the projected point";
    EXPECT_EQ(at(0, 0, a), 0.0f);
    EXPECT_TRUE(std::isinf(at(0, 0, z)) && at(0, 0, z) > 0);
}
