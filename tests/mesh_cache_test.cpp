// MeshCache: one load per file, one variant per (file, normals mode).

#include "brougham/assets/mesh_cache.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

namespace brougham {
namespace {

namespace fs = std::filesystem;

class MeshCacheTest : public ::testing::Test {
protected:
    void SetUp() override {
        folder_ = fs::temp_directory_path() /
                  ("brougham_mesh_cache_" +
                   std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                   "_" + std::to_string(::getpid()));
        fs::remove_all(folder_);
        fs::create_directories(folder_ / "sub");
        std::ofstream(folder_ / "t.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nl 1 2\n"
                                            "f 1 2 3\nf 2 4 3\n";
        std::ofstream(folder_ / "n.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\n"
                                            "f 1//1 2//1 3//1\n";
    }
    void TearDown() override { fs::remove_all(folder_); }
    fs::path folder_;
};

TEST_F(MeshCacheTest, LoadsEachFileOnce) {
    MeshCache cache;
    Diagnostics d;
    const auto a = cache.load(folder_ / "t.obj", d);
    const auto b = cache.load(folder_ / "sub" / ".." / "t.obj", d);
    EXPECT_EQ(a.get(), b.get());
    EXPECT_EQ(cache.files_loaded(), 1u);
    EXPECT_EQ(d.warnings().size(), 1u); // the lines warning, once
    for (int i = 0; i < 1000; ++i) cache.load(folder_ / "t.obj", NormalsMode::automatic, d);
    EXPECT_EQ(cache.files_loaded(), 1u);
    EXPECT_EQ(d.warnings().size(), 1u);
}

TEST_F(MeshCacheTest, CachesNormalVariants) {
    MeshCache cache;
    Diagnostics d;
    const auto base = cache.load(folder_ / "t.obj", d);
    const auto flat = cache.load(folder_ / "t.obj", NormalsMode::flat, d);
    EXPECT_NE(flat.get(), base.get());
    EXPECT_EQ(flat.get(), cache.load(folder_ / "t.obj", NormalsMode::automatic, d).get());
    EXPECT_EQ(flat->vertex_count(), 6u);
    const auto smooth = cache.load(folder_ / "t.obj", NormalsMode::smooth, d);
    EXPECT_EQ(smooth.get(), cache.load(folder_ / "t.obj", NormalsMode::smooth, d).get());
    EXPECT_EQ(smooth->vertex_count(), 4u);

    const auto with_file_normals = cache.load(folder_ / "n.obj", d);
    EXPECT_EQ(cache.load(folder_ / "n.obj", NormalsMode::file, d).get(), with_file_normals.get());
    EXPECT_EQ(cache.load(folder_ / "n.obj", NormalsMode::automatic, d).get(),
              with_file_normals.get());
    EXPECT_THROW(cache.load(folder_ / "t.obj", NormalsMode::file, d), Error);
}

TEST_F(MeshCacheTest, FailedLoadThrowsEveryTime) {
    MeshCache cache;
    Diagnostics d;
    EXPECT_THROW(cache.load(folder_ / "missing.obj", d), Error);
    EXPECT_THROW(cache.load(folder_ / "missing.obj", d), Error);
    EXPECT_EQ(cache.files_loaded(), 0u);
}

} // namespace
} // namespace brougham
