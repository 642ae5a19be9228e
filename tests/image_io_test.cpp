// Image files: PNG bytes, the EXR layout and attributes, other formats, and atomic writes.
#include "brougham/image/image_io.hpp"

#include <bit>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <string>

#include <sys/mount.h>

#include <Imath/ImathMatrix.h>
#include <OpenImageIO/imageio.h>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "support/cli_process.hpp"

#include "brougham/core/atomic_file.hpp"
#include "brougham/core/diagnostics.hpp"
#include "brougham/core/version.hpp"

using namespace brougham;
namespace fs = std::filesystem;
using namespace brougham::testing_support;

namespace {

const float inf = std::numeric_limits<float>::infinity();

// float → nearest half → float, round to nearest even, for values in half's normal range (all
// this test writes); written out so the test does not need Imath's library for `half`.
float half_rounded(float x) {
    if (x == 0.0f) return x;
    std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
    bits += 0x0FFFu + ((bits >> 13) & 1u);
    return std::bit_cast<float>(bits & ~0x1FFFu);
}

std::string read_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void write_bytes(const fs::path& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary) << bytes;
}

Image solid_image(int width, int height, glm::vec3 color) {
    Image image;
    image.width = width;
    image.height = height;
    image.color.assign(image.pixel_count(), color);
    image.coverage.assign(image.pixel_count(), 1.0f);
    image.depth.assign(image.pixel_count(), 2.0f);
    return image;
}

// A small image whose every value is different, with a background pixel and an AOV.
Image varied_image() {
    Image image;
    image.width = 5;
    image.height = 3;
    for (std::size_t i = 0; i < image.pixel_count(); ++i) {
        const float f = float(i);
        image.color.push_back({0.1f + 0.0137f * f, 0.333333f * f, 1.0f / (f + 3.0f)});
        image.coverage.push_back(i % 4 == 0 ? 0.0f : 1.0f);
        image.depth.push_back(i % 4 == 0 ? inf : 0.1f + 1.234567f * f);
    }
    image.aovs.push_back({"normal", {"X", "Y", "Z"}, {}});
    for (std::size_t i = 0; i < image.pixel_count() * 3; ++i)
        image.aovs[0].values.push_back(std::sin(float(i)));
    image.world_to_camera = glm::lookAt(glm::vec3(1, 2, 3), glm::vec3(0), glm::vec3(0, 1, 0));
    image.world_to_ndc =
        glm::perspective(glm::radians(40.0f), 5.0f / 3.0f, 0.1f, 100.0f) * image.world_to_camera;
    image.scene_path = "scenes/example.toml";
    return image;
}

std::vector<std::uint8_t> read_uint8(const fs::path& p, int& channels) {
    auto in = OIIO::ImageInput::open(p.string());
    EXPECT_TRUE(in) << OIIO::geterror();
    if (!in) return {};
    channels = in->spec().nchannels;
    std::vector<std::uint8_t> values(std::size_t(in->spec().image_pixels()) *
                                     std::size_t(channels));
    EXPECT_TRUE(in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, values.data()));
    return values;
}

} // namespace

TEST(ImagePng, HalfLinearIs188InTheFile) {
    TempDir dir;
    const fs::path out = dir.path / "half.png";
    const WriteSummary summary = write_image(solid_image(4, 2, glm::vec3(0.5f, 0.0f, 1.0f)), out);
    EXPECT_EQ(summary.nan_components, 0u);
    int channels = 0;
    const auto values = read_uint8(out, channels);
    ASSERT_EQ(channels, 3);
    ASSERT_EQ(values.size(), 4u * 2u * 3u);
    for (std::size_t i = 0; i < values.size(); i += 3) {
        EXPECT_EQ(values[i], 188);
        EXPECT_EQ(values[i + 1], 0);
        EXPECT_EQ(values[i + 2], 255);
    }
}

TEST(ImagePng, ExposurePlusOneDoublesBeforeEncodeAndNaNIsCounted) {
    TempDir dir;
    Image image = solid_image(2, 1, glm::vec3(0.25f, 0.125f, 0.75f));
    image.color[1].g = std::numeric_limits<float>::quiet_NaN();
    image.exposure = 1.0f;
    const fs::path out = dir.path / "exposed.PNG";
    EXPECT_EQ(write_image(image, out).nan_components, 1u);
    int channels = 0;
    const auto values = read_uint8(out, channels);
    ASSERT_EQ(values.size(), 6u);
    EXPECT_EQ(values[0], 188);                // 0.25 · 2 = 0.5
    EXPECT_EQ(values[1], encode_srgb(0.25f)); // 0.125 · 2
    EXPECT_EQ(values[2], 255);                // 1.5 clamps
    EXPECT_EQ(values[4], 0);                  // NaN writes 0
}

TEST(ImagePng, Gray8WritesCountsAsTheyAre) {
    TempDir dir;
    const std::vector<std::uint8_t> counts{0, 1, 2, 3, 254, 255};
    write_png_gray8(counts, 3, 2, dir.path / "overdraw.png");
    int channels = 0;
    EXPECT_EQ(read_uint8(dir.path / "overdraw.png", channels), counts);
    EXPECT_EQ(channels, 1);
}

TEST(ImagePng, RawRgbWritesValuesTimes255) {
    TempDir dir;
    const std::vector<glm::vec3> pixels{{0.5f, 0.0f, 1.0f}};
    write_png_rgb8(pixels, 1, 1, dir.path / "view.png", PixelEncoding::raw);
    int channels = 0;
    const std::vector<std::uint8_t> expected{128, 0, 255};
    EXPECT_EQ(read_uint8(dir.path / "view.png", channels), expected);
}

TEST(ImageExr, RoundTripChannelsValuesAndAttributes) {
    TempDir dir;
    const Image image = varied_image();
    const fs::path out = dir.path / "frame.exr";
    write_image(image, out);

    auto in = OIIO::ImageInput::open(out.string());
    ASSERT_TRUE(in) << OIIO::geterror();
    const OIIO::ImageSpec& spec = in->spec();
    ASSERT_EQ(spec.width, 5);
    ASSERT_EQ(spec.height, 3);
    ASSERT_EQ(spec.nchannels, 8);
    auto channel = [&](const std::string& name) {
        for (int c = 0; c < spec.nchannels; ++c)
            if (spec.channelnames[std::size_t(c)] == name) return c;
        ADD_FAILURE() << "no channel " << name;
        return 0;
    };
    for (const char* name : {"R", "G", "B", "A"})
        EXPECT_EQ(spec.channelformat(channel(name)), OIIO::TypeDesc::HALF) << name;
    for (const char* name : {"Z", "normal.X", "normal.Y", "normal.Z"})
        EXPECT_EQ(spec.channelformat(channel(name)), OIIO::TypeDesc::FLOAT) << name;

    std::vector<float> values(image.pixel_count() * 8);
    ASSERT_TRUE(in->read_image(0, 0, 0, 8, OIIO::TypeDesc::FLOAT, values.data()));
    for (std::size_t i = 0; i < image.pixel_count(); ++i) {
        const float* p = &values[i * 8];
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(p[channel(std::string(1, "RGB"[c]))], half_rounded(image.color[i][c]));
        EXPECT_EQ(p[channel("A")], image.coverage[i]);
        // Bit-exact, +inf included.
        EXPECT_EQ(std::memcmp(&p[channel("Z")], &image.depth[i], 4), 0) << "pixel " << i;
        EXPECT_EQ(p[channel("normal.Y")], image.aovs[0].values[i * 3 + 1]);
    }

    EXPECT_EQ(spec.get_string_attribute("Software"), std::string("brougham ") + version);
    EXPECT_EQ(spec.get_string_attribute("brougham:scene"), "scenes/example.toml");
    for (const char* name : {"worldToCamera", "worldToNDC"}) {
        const OIIO::ParamValue* p = spec.find_attribute(name);
        ASSERT_TRUE(p) << name;
        EXPECT_EQ(p->type(), OIIO::TypeMatrix44) << name;
    }
}

// Imath is row-vector (p' = p·M): a world point through the file's worldToNDC, the Imath
// way, lands where GLM (column-vector) puts it.
TEST(ImageExr, WorldToNdcMatchesGlmWhenReadTheImathWay) {
    TempDir dir;
    const Image image = varied_image();
    write_image(image, dir.path / "m.exr");
    auto in = OIIO::ImageInput::open((dir.path / "m.exr").string());
    ASSERT_TRUE(in);
    Imath::M44f world_to_ndc;
    ASSERT_TRUE(in->spec().getattribute("worldToNDC", OIIO::TypeMatrix44, &world_to_ndc));
    const glm::vec3 world(0.3f, -0.2f, 0.5f);
    Imath::V3f imath_ndc;
    world_to_ndc.multVecMatrix(Imath::V3f(world.x, world.y, world.z), imath_ndc);
    const glm::vec4 clip = image.world_to_ndc * glm::vec4(world, 1.0f);
    const glm::vec3 glm_ndc = glm::vec3(clip) / clip.w;
    EXPECT_NEAR(imath_ndc.x, glm_ndc.x, 1e-5f);
    EXPECT_NEAR(imath_ndc.y, glm_ndc.y, 1e-5f);
    EXPECT_NEAR(imath_ndc.z, glm_ndc.z, 1e-5f);
    EXPECT_GT(std::abs(glm_ndc.x) + std::abs(glm_ndc.y), 0.01f); // not a trivial point
}

TEST(ImageExr, OmitsCoverageAndDepthWhenAbsent) {
    TempDir dir;
    Image image = solid_image(2, 2, glm::vec3(0.5f));
    image.coverage.clear();
    image.depth.clear();
    write_image(image, dir.path / "rgb.exr");
    const FloatImage back = read_image(dir.path / "rgb.exr");
    EXPECT_EQ(back.channels, (std::vector<std::string>{"R", "G", "B"}));
}

TEST(ImageOtherFormats, TiffHdrJpgAreWrittenThroughOiio) {
    TempDir dir;
    const Image image = solid_image(3, 2, glm::vec3(0.5f, 0.25f, 2.0f));
    for (const char* name : {"a.tif", "a.hdr", "a.jpg"}) {
        write_image(image, dir.path / name);
        const FloatImage back = read_image(dir.path / name);
        EXPECT_EQ(back.width, 3) << name;
        EXPECT_EQ(back.channel_count(), 3u) << name;
    }
    EXPECT_FLOAT_EQ(read_image(dir.path / "a.tif").at(0, 0, 2), 2.0f); // linear float
    EXPECT_NEAR(read_image(dir.path / "a.jpg").at(0, 0, 0), 188.0f / 255.0f, 3.0f / 255.0f);
}

TEST(ImageWrite, UnknownExtensionIsAnErrorAndCreatesNothing) {
    TempDir dir;
    try {
        write_image(solid_image(1, 1, glm::vec3(0)), dir.path / "out.xyz");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("out.xyz"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("unknown extension '.xyz'"), std::string::npos);
    }
    EXPECT_TRUE(dir.entries().empty());
}

TEST(ImageFormatOf, FollowsTheExtensionWhateverItsCase) {
    EXPECT_EQ(image_format_of("a.xyz"), ImageFormat::unknown);
    EXPECT_EQ(image_format_of("a.EXR"), ImageFormat::exr);
    EXPECT_EQ(image_format_of("d.Png"), ImageFormat::png);
    EXPECT_EQ(image_format_of("a.JPEG"), ImageFormat::oiio_srgb8);
    EXPECT_EQ(image_format_of("a.tiff"), ImageFormat::oiio_float);
    EXPECT_EQ(image_format_of("png"), ImageFormat::unknown);
}

TEST(ImageRead, ErrorsNameTheFile) {
    TempDir dir;
    write_bytes(dir.path / "corrupt.exr", "this is not an EXR file");
    for (const fs::path& p : {dir.path / "missing.png", dir.path / "corrupt.exr"}) {
        try {
            read_image(p);
            FAIL() << "no error for " << p;
        } catch (const Error& e) {
            EXPECT_EQ(e.where().file, p.string());
            EXPECT_EQ(std::string(e.what()).rfind(p.string() + ": ", 0), 0u) << e.what();
        }
    }
}

// ---- Atomic writes: a failed write leaves no file, no temporary file, and any old file as it
// was. (Tests run as root, where permission bits stop nothing; the failures are made with
// paths that cannot work, a failing writer, and a full tmpfs where mounting is allowed.)

TEST(ImageAtomicWrite, MissingFolderIsAnErrorAndCreatesNothing) {
    TempDir dir;
    const fs::path out = dir.path / "no-such-folder" / "out.png";
    try {
        write_image(solid_image(2, 2, glm::vec3(0.5f)), out);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.where().file, out.string());
        EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(dir.entries().empty());
}

TEST(ImageAtomicWrite, ParentThatIsAFileIsAnError) {
    TempDir dir;
    write_bytes(dir.path / "file", "x");
    EXPECT_THROW(write_image(solid_image(2, 2, glm::vec3(0.5f)), dir.path / "file" / "out.exr"),
                 Error);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"file"});
    EXPECT_EQ(read_bytes(dir.path / "file"), "x");
}

TEST(ImageAtomicWrite, TargetThatIsAFolderIsLeftAlone) {
    TempDir dir;
    fs::create_directory(dir.path / "out.png");
    write_bytes(dir.path / "out.png" / "keep", "k");
    try {
        write_image(solid_image(2, 2, glm::vec3(0.5f)), dir.path / "out.png");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("out.png"), std::string::npos) << e.what();
    }
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.png"});
    EXPECT_EQ(read_bytes(dir.path / "out.png" / "keep"), "k");
}

TEST(ImageAtomicWrite, FailingWriterLeavesOldFileAndNoTemporary) {
    TempDir dir;
    const fs::path target = dir.path / "image.exr";
    write_bytes(target, "old content");
    EXPECT_THROW(write_file_atomically(target,
                                       [](const fs::path& temp) {
                                           write_bytes(temp, "half of the new");
                                           throw std::runtime_error("disk on fire");
                                       }),
                 Error);
    EXPECT_EQ(read_bytes(target), "old content");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"image.exr"});

    // An inconsistent image is refused before anything is written, too.
    Image broken = solid_image(2, 2, glm::vec3(0.5f));
    broken.depth.resize(3);
    EXPECT_THROW(write_image(broken, target), Error);
    EXPECT_EQ(read_bytes(target), "old content");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"image.exr"});
}

TEST(ImageAtomicWrite, SuccessfulWritesReplaceAndLeaveNoTemporary) {
    TempDir dir;
    write_bytes(dir.path / "a.png", "old");
    write_image(solid_image(3, 3, glm::vec3(0.2f)), dir.path / "a.png");
    write_image(solid_image(3, 3, glm::vec3(0.2f)), dir.path / "a.exr");
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a.exr", "a.png"}));
    EXPECT_EQ(read_image(dir.path / "a.png").width, 3);
    // The permissions of any new file (0666 less the umask), not mkstemp's 0600.
    EXPECT_NE(fs::status(dir.path / "a.png").permissions() & fs::perms::others_read,
              fs::perms::none);
}

// A full disk: a 64 KiB tmpfs, filled up, then a write that does not fit.
TEST(ImageAtomicWrite, FullDiskIsAnErrorAndLeavesOldFile) {
    TempDir dir;
    const fs::path mount_point = dir.path / "small";
    fs::create_directory(mount_point);
    if (::mount("tmpfs", mount_point.c_str(), "tmpfs", 0, "size=64k") != 0)
        GTEST_SKIP() << "cannot mount a small tmpfs here (" << std::strerror(errno)
                     << "); the full-disk case is not tested";
    struct Unmount {
        fs::path p;
        ~Unmount() { ::umount(p.c_str()); }
    } unmount{mount_point};

    write_bytes(mount_point / "old.png", "old content");
    write_bytes(mount_point / "old.exr", "old content");
    write_bytes(mount_point / "filler", std::string(60 * 1024, 'x'));
    // Noise does not compress, so the new image cannot fit in what is left.
    Image big = solid_image(128, 128, glm::vec3(0));
    std::mt19937 noise(1);
    for (glm::vec3& c : big.color)
        c = glm::vec3(float(noise() % 1000) / 999.0f, float(noise() % 1000) / 999.0f,
                      float(noise() % 1000) / 999.0f);
    for (const char* name : {"old.png", "old.exr"}) {
        try {
            write_image(big, mount_point / name);
            ADD_FAILURE() << "no error for " << name;
        } catch (const Error& e) {
            EXPECT_EQ(e.where().file, (mount_point / name).string());
        }
        EXPECT_EQ(read_bytes(mount_point / name), "old content") << name;
    }
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(mount_point)) left.push_back(e.path().filename());
    std::sort(left.begin(), left.end());
    EXPECT_EQ(left, (std::vector<std::string>{"filler", "old.exr", "old.png"}));
}
