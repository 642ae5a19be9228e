// Safe outputs (docs/robustness.md): every way `render -o` can go wrong is a clear
// one-line error with exit status 1 that creates no file and changes none.

#include <map>

#include <sys/mount.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "support/cli_process.hpp"

using namespace brougham::testing_support;
namespace fs = std::filesystem;

namespace {

const std::string cube = std::string(BROUGHAM_SOURCE_DIR) + "/scenes/meshes/cube.obj";

// Every regular file under `root` (relative path → contents): what "nothing created or
// changed" is checked against.
std::map<std::string, std::string> snapshot(const fs::path& root) {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(root))
        if (entry.is_regular_file())
            files[fs::relative(entry.path(), root).string()] = read_file(entry.path());
    return files;
}

// A scene drawing `mesh` with an optional scene texture, written as dir/scene.toml.
void write_scene(const TempDir& dir, const std::string& mesh, const std::string& texture = "",
                 int side = 32) {
    write_file(dir.path / "scene.toml",
               "[image]\nwidth = " + std::to_string(side) + "\nheight = " + std::to_string(side) +
                   "\n[camera]\nposition = [0, 1, 4]\nlook_at = [0, 0, 0]\n[[object]]\nmesh = '" +
                   mesh + "'\n" +
                   (texture.empty()
                        ? ""
                        : "material = { shading = \"unlit\", texture = '" + texture + "' }\n"));
}

// Runs `render` expecting exit 1 with exactly `message` on stderr, and no file changed.
void expect_refused(const TempDir& dir, const std::string& arguments, const std::string& message) {
    const auto before = snapshot(dir.path);
    const ProcessResult run = run_brougham(dir, arguments);
    EXPECT_EQ(run.exit_code, 1) << run.err;
    EXPECT_EQ(run.err, message + "\n");
    EXPECT_EQ(snapshot(dir.path), before) << "a file was created or changed";
}

} // namespace

TEST(OutputSafety, MissingOutputFolderIsAnError) {
    TempDir dir;
    write_scene(dir, cube);
    expect_refused(dir, "render scene.toml -o missing/out.png",
                   "brougham: error: -o missing/out.png: the folder 'missing' does not exist "
                   "(create it first)");
    EXPECT_FALSE(fs::exists(dir.path / "missing"));
}

TEST(OutputSafety, OutputFolderThatIsAFileIsAnError) {
    TempDir dir;
    write_scene(dir, cube);
    write_file(dir.path / "afile", "I am a file");
    expect_refused(dir, "render scene.toml -o afile/out.png",
                   "brougham: error: -o afile/out.png: 'afile' is a file, not a folder (choose "
                   "another output folder)");
}

TEST(OutputSafety, OutputNamingTheSceneIsRefused) {
    TempDir dir;
    write_scene(dir, cube);
    // The scene is not an image, so the extension check refuses it first; a scene saved with
    // an image extension reaches the input check.
    fs::copy_file(dir.path / "scene.toml", dir.path / "scene.png");
    expect_refused(dir, "render scene.png -o scene.png",
                   "brougham: error: -o scene.png: refusing to overwrite the scene file");
}

TEST(OutputSafety, OutputNamingAMeshIsRefused) {
    TempDir dir;
    // A mesh file with an image extension (tinyobjloader does not care about the name).
    fs::copy_file(cube, dir.path / "mesh.png");
    write_scene(dir, (dir.path / "mesh.png").string());
    expect_refused(dir, "render scene.toml -o mesh.png",
                   "brougham: error: -o mesh.png: refusing to overwrite a mesh the scene uses");
}

TEST(OutputSafety, OutputNamingATextureIsRefused) {
    TempDir dir;
    fs::copy_file(std::string(BROUGHAM_SOURCE_DIR) + "/scenes/meshes/spot/cow_texture.png",
                  dir.path / "texture.png");
    write_scene(dir, cube, (dir.path / "texture.png").string());
    expect_refused(dir, "render scene.toml -o texture.png",
                   "brougham: error: -o texture.png: refusing to overwrite a texture the scene "
                   "uses");
}

TEST(OutputSafety, OutputIntoAGoldenFolderIsRefused) {
    TempDir dir;
    write_scene(dir, cube);
    fs::create_directories(dir.path / "golden_images");
    write_file(dir.path / "golden_images" / "scene.png", "the golden");
    const std::string folder = (dir.path / "golden_images").string();
    expect_refused(dir, "render scene.toml -o golden_images/scene.png",
                   "brougham: error: -o golden_images/scene.png: refusing to write into the "
                   "golden-image folder '" +
                       folder + "' (update goldens with `brougham check --update`)");
    // A new file there is refused too.
    expect_refused(dir, "render scene.toml -o golden_images/new.png",
                   "brougham: error: -o golden_images/new.png: refusing to write into the "
                   "golden-image folder '" +
                       folder + "' (update goldens with `brougham check --update`)");
}

TEST(OutputSafety, OutputIntoAFolderMarkedGoldenIsRefused) {
    TempDir dir;
    write_scene(dir, cube);
    fs::create_directories(dir.path / "refs");
    write_file(dir.path / "refs" / ".brougham-golden", "");
    expect_refused(dir, "render scene.toml -o refs/scene.png",
                   "brougham: error: -o refs/scene.png: refusing to write into the golden-image "
                   "folder '" +
                       (dir.path / "refs").string() +
                       "' (update goldens with `brougham check --update`)");
}

// A full disk: a 64 KiB tmpfs, nearly filled, with an old output on it. The write fails with
// ENOSPC; the old file stays as it was and no temporary file is left. Needs root (mount).
TEST(OutputSafety, FullDiskLeavesTheOldFileUntouched) {
    TempDir dir;
    const fs::path disk = dir.path / "disk";
    fs::create_directories(disk);
    if (mount("tmpfs", disk.c_str(), "tmpfs", 0, "size=64k") != 0)
        GTEST_SKIP() << "cannot mount a small tmpfs here (needs root): full-disk case not run";
    struct Unmount {
        fs::path at;
        ~Unmount() { umount2(at.c_str(), MNT_DETACH); }
    } unmount{disk};
    write_file(disk / "out.png", "the old image");
    {
        // Fill what is left (tmpfs counts whole pages).
        std::ofstream filler(disk / "filler", std::ios::binary);
        const std::string block(4096, 'x');
        while (filler.write(block.data(), block.size())) filler.flush();
    }
    write_scene(dir, cube, "", 256);
    const auto before = snapshot(disk);
    const ProcessResult run = run_brougham(dir, "render scene.toml -o disk/out.png");
    EXPECT_EQ(run.exit_code, 1) << run.err;
    EXPECT_EQ(run.err.rfind("brougham: error: disk/out.png: ", 0), 0u) << run.err;
    EXPECT_NE(run.err.find("No space left on device"), std::string::npos) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_EQ(snapshot(disk), before) << "the old file changed or a temporary file was left";
}
