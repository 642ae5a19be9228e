// Non-ASCII characters outside strings and comments are rejected before toml++ parses (it has
// undefined behaviour on some of them); inside strings and comments they are fine.

#include <gtest/gtest.h>

#include "brougham/diagnostics.hpp"
#include "brougham/scene.hpp"

using namespace brougham;

namespace {

const std::string valid_tail = "[camera]\nposition = [0, 0, 3]\nlook_at = [0, 0, 0]\n"
                               "[[object]]\nmesh = \"m.obj\"\n";

std::string error_of(const std::string& text, std::span<const std::string> overrides = {}) {
    Diagnostics diagnostics;
    try {
        parse_scene_text(text, "s.toml", diagnostics, overrides);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(SceneTextGuard, NonAsciiOutsideStringsIsALocatedError) {
    EXPECT_EQ(error_of("[image]\nwidth = 64 \xD2\x97\n" + valid_tail),
              "s.toml:2:12: a non-ASCII character outside a string or comment (TOML allows them "
              "only inside quotes or after #)");
    // The fuzzer's input: U+0497 where a key should be.
    EXPECT_EQ(error_of(std::string("\xD2\x97\x00\x08", 4)).rfind("s.toml:1:1: a non-ASCII", 0), 0u);
}

TEST(SceneTextGuard, NonAsciiInsideStringsAndCommentsIsFine) {
    const std::string text = "# Überschrift — a comment with non-ASCII\n"
                             "[camera]\nposition = [0, 0, 3]\nlook_at = [0, 0, 0]\n"
                             "[[object]]\nmesh = \"m\xC3\xA9sh.obj\" # é\n"
                             "[test]\n# \"\"\" not a string in a comment\n";
    EXPECT_EQ(error_of(text), "");
    EXPECT_EQ(error_of("a = '''\nmulti \xE2\x9C\x93 ''''\nb = \"esc \\\" \xC3\xA9\"\n" + valid_tail)
                  .find("non-ASCII"),
              std::string::npos);
}

TEST(SceneTextGuard, OverrideValuesAreGuardedToo) {
    const std::vector<std::string> overrides{"camera.fov_y=3\xD2\x97"};
    EXPECT_NE(error_of(valid_tail, overrides).find("--set camera.fov_y=3"), std::string::npos);
    EXPECT_NE(error_of(valid_tail, overrides).find("non-ASCII"), std::string::npos);
}
