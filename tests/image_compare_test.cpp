// The decision table of `compare`, row by row, on float image pairs written with OIIO.
#include "brougham/golden/image_compare.hpp"

#include <fstream>
#include <limits>
#include <random>
#include <string>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "support/cli_process.hpp"

#include "brougham/core/diagnostics.hpp"
#include "brougham/image/image_io.hpp"

using namespace brougham;
namespace fs = std::filesystem;
using namespace brougham::testing_support;

namespace {

const float inf = std::numeric_limits<float>::infinity();
const float quiet_nan = std::numeric_limits<float>::quiet_NaN();

// A 100×100 (10 000 pixels) RGB image of smooth, distinct values in [0.2, 0.8].
FloatImage ramp(int width = 100, int height = 100,
                std::vector<std::string> channels = {"R", "G", "B"}) {
    FloatImage image;
    image.width = width;
    image.height = height;
    image.channels = std::move(channels);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (std::size_t c = 0; c < image.channel_count(); ++c)
                image.values.push_back(0.2f + 0.6f * float((x + 2 * y + 7 * int(c)) % 97) / 96.0f);
    return image;
}

float& value(FloatImage& image, int x, int y, std::size_t c) {
    return image.values[(std::size_t(y) * std::size_t(image.width) + std::size_t(x)) *
                            image.channel_count() +
                        c];
}

// Written with OIIO directly (float EXR), independent of brougham's writers.
fs::path write_with_oiio(const TempDir& dir, const std::string& name, const FloatImage& image) {
    const fs::path path = dir.path / name;
    auto out = OIIO::ImageOutput::create(path.string());
    OIIO::ImageSpec spec(image.width, image.height, int(image.channel_count()),
                         OIIO::TypeDesc::FLOAT);
    spec.channelnames = image.channels;
    EXPECT_TRUE(out && out->open(path.string(), spec)) << OIIO::geterror();
    EXPECT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, image.values.data())) << out->geterror();
    out->close();
    return path;
}

CompareResult compare_pair(const FloatImage& new_image, const FloatImage& reference) {
    TempDir dir;
    return compare_files(write_with_oiio(dir, "new.exr", new_image),
                         write_with_oiio(dir, "ref.exr", reference));
}

FloatImage offset_all(FloatImage image, float by) {
    for (float& v : image.values) v += by;
    return image;
}

} // namespace

TEST(CompareDecision, IdenticalPasses) {
    const CompareResult r = compare_pair(ramp(), ramp());
    EXPECT_EQ(r.verdict, Verdict::pass);
    EXPECT_TRUE(r.identical);
    EXPECT_EQ(r.max_error, 0.0);
    EXPECT_EQ(r.failing_pixels, 0u);
}

TEST(CompareDecision, OnePixelOffByHalfFailsHard) {
    FloatImage changed = ramp();
    value(changed, 17, 42, 1) += 0.5f;
    const CompareResult r = compare_pair(changed, ramp());
    EXPECT_EQ(r.verdict, Verdict::failure); // 1 pixel is within 0.02 %, but 0.5 > hard_fail
    EXPECT_EQ(r.failing_pixels, 1u);
    EXPECT_NEAR(r.max_error, 0.5, 1e-6);
    EXPECT_EQ(r.max_x, 17);
    EXPECT_EQ(r.max_y, 42);
    EXPECT_EQ(r.max_channel, "G");
    EXPECT_FALSE(r.identical);
}

TEST(CompareDecision, EverythingOffByOneThousandthPasses) {
    const CompareResult r = compare_pair(offset_all(ramp(), 0.001f), ramp());
    EXPECT_EQ(r.verdict, Verdict::pass);
    EXPECT_FALSE(r.identical);
    EXPECT_NEAR(r.mean_error, 0.001, 1e-5);
    EXPECT_EQ(r.warning_pixels, 0u);
}

// OIIO 2.4's idiff would pass this (no pixel fails); the table says WARNING.
TEST(CompareDecision, EverythingOffByThreeThousandthsWarns) {
    const CompareResult r = compare_pair(offset_all(ramp(), 0.003f), ramp());
    EXPECT_EQ(r.verdict, Verdict::warning);
    EXPECT_EQ(r.failing_pixels, 0u);
    EXPECT_EQ(r.warning_pixels, 10000u);
}

TEST(CompareDecision, FewFailingPixelsWithinLimitsWarn) {
    FloatImage changed = ramp();
    value(changed, 3, 3, 0) += 0.01f; // 1 of 10 000 pixels = 0.01 % ≤ 0.02 %, 0.01 ≤ 0.012
    const CompareResult r = compare_pair(changed, ramp());
    EXPECT_EQ(r.verdict, Verdict::warning);
    EXPECT_EQ(r.failing_pixels, 1u);
}

TEST(CompareDecision, HalfAPercentOfPixelsOffByOneHundredthFails) {
    FloatImage changed = ramp();
    for (int i = 0; i < 50; ++i) value(changed, (i * 37) % 100, (i * 11) % 100, 2) += 0.01f;
    const CompareResult r = compare_pair(changed, ramp());
    EXPECT_EQ(r.verdict, Verdict::failure);
    EXPECT_EQ(r.failing_pixels, 50u);
    EXPECT_NEAR(r.failing_percent(), 0.5, 1e-9);
    EXPECT_LT(r.max_error, 0.012); // failed on the count, not the hard limit
}

// OIIO 2.4's idiff returns 2 here; the table says 3.
TEST(CompareDecision, DifferentSizesAreAMismatch) {
    const CompareResult r = compare_pair(ramp(100, 100), ramp(100, 99));
    EXPECT_EQ(r.verdict, Verdict::mismatch);
    EXPECT_NE(r.reason.find("sizes differ"), std::string::npos) << r.reason;
}

TEST(CompareDecision, DifferentChannelSetsAreAMismatch) {
    const CompareResult r = compare_pair(ramp(10, 10, {"R", "G", "B", "A"}), ramp(10, 10));
    EXPECT_EQ(r.verdict, Verdict::mismatch);
    EXPECT_NE(r.reason.find("channels differ"), std::string::npos) << r.reason;
}

TEST(CompareDecision, SameChannelsInAnotherOrderAreMatchedByName) {
    FloatImage a = ramp(4, 4, {"R", "G"}), b = a;
    b.channels = {"G", "R"};
    for (std::size_t p = 0; p < b.pixel_count(); ++p)
        std::swap(b.values[2 * p], b.values[2 * p + 1]);
    const CompareResult r = compare_images(a, b);
    EXPECT_EQ(r.verdict, Verdict::pass);
    EXPECT_TRUE(r.identical);
}

TEST(CompareDecision, MissingOrCorruptFilesAreFileErrors) {
    TempDir dir;
    const fs::path good = write_with_oiio(dir, "good.exr", ramp(8, 8));
    const fs::path corrupt = dir.path / "corrupt.png";
    std::ofstream(corrupt, std::ios::binary) << "\x89PNG\r\n\x1a\n but then garbage";
    const fs::path missing = dir.path / "missing.exr";
    for (const auto& [a, b, bad] :
         {std::tuple{missing, good, missing}, std::tuple{good, corrupt, corrupt},
          std::tuple{corrupt, missing, corrupt}}) {
        const CompareResult r = compare_files(a, b);
        EXPECT_EQ(r.verdict, Verdict::file_error);
        EXPECT_EQ(r.reason.rfind(bad.string() + ": ", 0), 0u) << r.reason;
    }
}

TEST(CompareDecision, EightBitFilesCompareAsDecodedCodes) {
    TempDir dir;
    Image a;
    a.width = a.height = 8;
    a.color.assign(64, glm::vec3(0.5f));
    Image b = a;
    b.color[5] = glm::vec3(decode_srgb(189)); // one code up from 188: 1/255 = 0.0039 → warns
    write_image(a, dir.path / "a.png");
    write_image(b, dir.path / "b.png");
    const CompareResult r = compare_files(dir.path / "b.png", dir.path / "a.png");
    EXPECT_EQ(r.verdict, Verdict::warning);
    EXPECT_NEAR(r.max_error, 1.0 / 255.0, 1e-6);
    EXPECT_EQ(r.warning_pixels, 1u);
}

TEST(CompareNonFinite, ExrPairsWithInfiniteDepthAreEqual) {
    TempDir dir;
    Image image;
    image.width = 4;
    image.height = 4;
    image.color.assign(16, glm::vec3(0.25f));
    image.coverage.assign(16, 0.0f);
    image.depth.assign(16, inf);
    image.depth[5] = 3.5f;
    image.coverage[5] = 1.0f;
    write_image(image, dir.path / "a.exr");
    write_image(image, dir.path / "b.exr");
    const CompareResult r = compare_files(dir.path / "a.exr", dir.path / "b.exr");
    EXPECT_EQ(r.verdict, Verdict::pass);
    EXPECT_TRUE(r.identical);
}

TEST(CompareNonFinite, SameInfinityAndNaNAreEqualOthersFail) {
    FloatImage a = ramp(10, 10, {"Y"}), b = a;
    value(a, 1, 1, 0) = value(b, 1, 1, 0) = inf;
    value(a, 2, 2, 0) = value(b, 2, 2, 0) = -inf;
    value(a, 3, 3, 0) = value(b, 3, 3, 0) = quiet_nan;
    EXPECT_EQ(compare_images(a, b).verdict, Verdict::pass);
    EXPECT_TRUE(compare_images(a, b).identical);

    FloatImage c = b;
    value(c, 1, 1, 0) = -inf; // +inf vs −inf
    CompareResult r = compare_images(a, c);
    EXPECT_EQ(r.verdict, Verdict::failure);
    EXPECT_EQ(r.failing_pixels, 1u);
    EXPECT_TRUE(std::isinf(r.max_error));
    EXPECT_EQ(r.max_x, 1);
    EXPECT_EQ(r.max_y, 1);

    FloatImage d = b;
    value(d, 3, 3, 0) = 0.5f; // NaN vs finite
    r = compare_images(a, d);
    EXPECT_EQ(r.verdict, Verdict::failure);
    EXPECT_EQ(r.max_x, 3);
}

// Z (an EXR's planar depth) has its own tolerance, |dz| > z_tolerance + z_relative·|z|, and no
// part in the colour statistics; its infinities must match exactly (image_compare.hpp).
TEST(CompareDepth, ZIsComparedByItsOwnAbsoluteAndRelativeTolerance) {
    FloatImage a = ramp(10, 10, {"R", "G", "B", "A", "Z"});
    for (std::size_t p = 0; p < a.pixel_count(); ++p) a.values[p * 5 + 4] = 10.0f; // depth 10
    value(a, 9, 9, 4) = inf;                                                       // background
    // Depth changes of 0.0009 and 0.0015, both far above the colour thresholds: with the
    // default tolerance of 1e-4 + 1e-4·10 = 1.1e-3 the first passes, the second fails.
    FloatImage b = a;
    value(b, 2, 3, 4) = 10.0015f;
    value(b, 4, 4, 4) = 10.0009f;
    CompareResult r = compare_images(b, a);
    EXPECT_TRUE(r.has_z);
    EXPECT_EQ(r.z_failing_pixels, 1u);
    EXPECT_EQ(r.failing_pixels, 1u);
    EXPECT_EQ(r.max_error, 0.0) << "Z is not a colour difference";
    EXPECT_NEAR(r.z_max_error, 0.0015, 1e-6);
    EXPECT_EQ(r.z_max_x, 2);
    EXPECT_EQ(r.z_max_y, 3);
    EXPECT_EQ(r.verdict, Verdict::failure); // 1 pixel of 100 is more than 0.02 %
    // With a looser absolute tolerance both pass; the image is not identical, but PASS.
    CompareThresholds loose;
    loose.z_tolerance = 0.01;
    r = compare_images(b, a, loose);
    EXPECT_EQ(r.z_failing_pixels, 0u);
    EXPECT_EQ(r.verdict, Verdict::pass);
    EXPECT_FALSE(r.identical);
    // A relative tolerance scales with the depth.
    CompareThresholds relative;
    relative.z_tolerance = 0;
    relative.z_relative = 2e-4; // 2e-3 at depth 10
    EXPECT_EQ(compare_images(b, a, relative).z_failing_pixels, 0u);
    // +inf against a number: an infinite difference, FAILURE, whatever the tolerance.
    FloatImage c = a;
    value(c, 9, 9, 4) = 50.0f;
    r = compare_images(c, a, loose);
    EXPECT_EQ(r.verdict, Verdict::failure);
    EXPECT_TRUE(std::isinf(r.z_max_error));
    EXPECT_EQ(r.z_max_x, 9);
    // The same infinity on both sides is equal.
    EXPECT_TRUE(compare_images(a, a).identical);
}

TEST(CompareDepth, APixelFailingInColourAndZCountsOnce) {
    FloatImage a = ramp(100, 100, {"R", "Z"});
    FloatImage b = a;
    value(b, 5, 5, 0) += 0.003f; // colour warns
    value(b, 5, 5, 1) += 0.5f;   // and Z fails: the pixel fails, and no longer warns
    value(b, 6, 5, 0) += 0.005f; // colour fails
    value(b, 6, 5, 1) += 0.5f;   // and Z fails: still one failing pixel
    const CompareResult r = compare_images(b, a);
    EXPECT_EQ(r.z_failing_pixels, 2u);
    EXPECT_EQ(r.failing_pixels, 2u);
    EXPECT_EQ(r.warning_pixels, 0u);
    EXPECT_EQ(r.verdict, Verdict::warning); // 2 of 10 000 is not more than 0.02 %
}

TEST(CompareThresholdsTest, CustomThresholdsChangeTheVerdict) {
    const FloatImage a = offset_all(ramp(), 0.003f), b = ramp();
    EXPECT_EQ(compare_images(
                  a, b, {.fail = 0.004, .fail_percent = 0.02, .hard_fail = 0.012, .warn = 0.005})
                  .verdict,
              Verdict::pass);
    EXPECT_EQ(
        compare_images(a, b, {.fail = 0.001, .fail_percent = 100, .hard_fail = 1, .warn = 0.0005})
            .verdict,
        Verdict::warning);
    EXPECT_THROW(compare_images(a, b, {.fail = -1}), std::invalid_argument);
}

TEST(CompareHeatmap, NonZeroExactlyWhereTheImagesDiffer) {
    FloatImage a = ramp(20, 10, {"R", "G", "B", "Z"}), b = a;
    value(a, 0, 0, 3) = value(b, 0, 0, 3) = inf; // equal infinities count as 0
    value(b, 4, 2, 0) += 1e-6f;                  // tiny: still visible
    value(b, 7, 5, 1) += 0.5f;
    value(b, 19, 9, 3) = inf;
    const FloatImage heatmap = make_heatmap(a, b);
    ASSERT_EQ(heatmap.channel_count(), 3u);
    TempDir dir;
    write_heatmap(a, b, dir.path / "diff.png");
    const FloatImage file = read_image(dir.path / "diff.png"); // 8-bit: what a person sees
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 20; ++x) {
            const bool differs = (x == 4 && y == 2) || (x == 7 && y == 5) || (x == 19 && y == 9);
            const float in_memory = heatmap.at(x, y, 0) + heatmap.at(x, y, 1) + heatmap.at(x, y, 2);
            const float in_file = file.at(x, y, 0) + file.at(x, y, 1) + file.at(x, y, 2);
            EXPECT_EQ(in_memory > 0, differs) << x << "," << y;
            EXPECT_EQ(in_file > 0, differs) << x << "," << y;
        }
    EXPECT_THROW(make_heatmap(ramp(4, 4), ramp(4, 5)), Error);
}
