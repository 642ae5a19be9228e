// Non-ASCII characters outside strings and comments are rejected before toml++ parses (it has
// undefined behaviour on some of them); inside strings and comments they are fine.

#include <gtest/gtest.h>

#include "brougham/core/diagnostics.hpp"
#include "brougham/scene/scene.hpp"
#include "brougham/scene/scene_parser.hpp"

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
    // Well-formed but for a non-ASCII bare key: our own message, at the character.
    EXPECT_EQ(error_of("[image]\nwidth = 64\n\xC3\xA9 = 1\n" + valid_tail),
              "s.toml:3:1: a non-ASCII character outside a string or comment (TOML allows them "
              "only inside quotes or after #)");
    // Malformed around it: toml++'s own message, from the ASCII shadow, at the same spot.
    EXPECT_EQ(error_of("[image]\nwidth = 64 \xD2\x97\n" + valid_tail).rfind("s.toml:2:", 0), 0u);
    // The fuzzers' inputs: U+0497 where a key should be, and one behind a broken array.
    EXPECT_EQ(error_of(std::string("\xD2\x97\x00\x08", 4)).rfind("s.toml:1:", 0), 0u);
    static const char crash_bytes[] =
        "camdr=[0.i\\\\\\\x00mldr\x7f\x7f\x7f\x7f\x7f\x7f\x7f\x7fin\\'"
        "\\\\\x00\x00\x00\x00\x00r\xc3\xb4\xcf\x99[\\c ";
    const std::string crash(crash_bytes, sizeof crash_bytes - 1); // it holds NULs
    EXPECT_NE(error_of(crash), "");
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
    // A non-ASCII bare key in an otherwise well-formed value: our message.
    const std::vector<std::string> bare_key{"camera.up={\xC3\xA9 = 1}"};
    EXPECT_NE(error_of(valid_tail, bare_key).find("--set camera.up="), std::string::npos);
    EXPECT_NE(error_of(valid_tail, bare_key).find("non-ASCII"), std::string::npos);
    // Malformed around it: the value is not TOML (found from the ASCII shadow).
    const std::vector<std::string> broken{"camera.fov_y=3\xD2\x97"};
    EXPECT_NE(error_of(valid_tail, broken).find("--set camera.fov_y=3"), std::string::npos);
    EXPECT_NE(error_of(valid_tail, broken).find("not TOML"), std::string::npos);
}
