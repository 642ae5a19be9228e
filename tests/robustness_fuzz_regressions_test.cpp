// Replays every input under tests/fuzz/regressions/<target>/ (crashers fuzzing once found,
// each fixed since) and the seed corpora through the fuzz harnesses. Under the asan preset a
// regression is caught by the sanitizers; in the plain build it is caught when it crashes or
// lets an exception other than brougham::Error escape.

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "fuzz/fuzz_harnesses.hpp"

namespace brougham {
namespace {

using Harness = std::function<void(const std::uint8_t*, std::size_t)>;

int replay_folder(const std::filesystem::path& folder, const Harness& harness) {
    int count = 0;
    if (!std::filesystem::is_directory(folder)) return 0;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        if (!entry.is_regular_file() || entry.path().filename() == "README.md") continue;
        std::ifstream in(entry.path(), std::ios::binary);
        const std::string bytes{std::istreambuf_iterator<char>(in), {}};
        SCOPED_TRACE(entry.path().string());
        EXPECT_NO_THROW(harness(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
        ++count;
    }
    return count;
}

void replay(const std::string& target, const Harness& harness) {
    const std::filesystem::path fuzz = std::filesystem::path(BROUGHAM_SOURCE_DIR) / "tests/fuzz";
    const int seeds = replay_folder(fuzz / "corpus" / target, harness);
    replay_folder(fuzz / "regressions" / target, harness);
    EXPECT_GT(seeds, 0) << "no seed corpus for " << target;
}

TEST(FuzzRegressions, Scene) {
    replay("scene", fuzz::run_scene_input);
}
TEST(FuzzRegressions, Overrides) {
    replay("overrides", fuzz::run_overrides_input);
}
TEST(FuzzRegressions, Obj) {
    replay("obj", fuzz::run_obj_input);
}
TEST(FuzzRegressions, ImageCompare) {
    replay("image_compare", fuzz::run_image_compare_input);
}
TEST(FuzzRegressions, PngTexture) {
    replay("png_texture", fuzz::run_png_texture_input);
}

TEST(FuzzHarness, SplitsAtTheMarkerLineOnly) {
    const auto [before, after] = fuzz::split_at_marker("a\nx%%MTL%%\n%%MTL%%\nb\nc", "%%MTL%%");
    EXPECT_EQ(before, "a\nx%%MTL%%\n");
    EXPECT_EQ(after, "b\nc");
    EXPECT_EQ(fuzz::split_at_marker("no marker", "%%MTL%%").second, "");
    EXPECT_EQ(fuzz::lines_of("a\n\nb\n"), (std::vector<std::string>{"a", "", "b"}));
}

} // namespace
} // namespace brougham
