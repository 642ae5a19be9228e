// The numbers tinyobjloader's reader would overflow on (assets/tinyobj_number_guard.hpp) are
// found at their line and column; every other 'e' in a file is left alone.
#include "assets/tinyobj_number_guard.hpp"

#include <optional>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "brougham/core/diagnostics.hpp"

namespace brougham {
namespace {

// Where the guard reports `text`, or nothing when it lets it through.
std::optional<FileLoc> rejected_at(std::string_view text) {
    try {
        check_number_exponents(text, "f.obj");
    } catch (const Error& e) {
        return e.where();
    }
    return std::nullopt;
}

TEST(TinyobjNumberGuard, AnExponentThatFitsAnIntPasses) {
    for (const char* text : {"v 1e2147483647 0 0\n", "v 1E-2147483647 0 0\n",
                             "v .5e+0 1e38 -2E-9\n", "vt 0.25e0002147483647\n", "v 1 2 3", ""})
        EXPECT_FALSE(rejected_at(text).has_value()) << text;
}

TEST(TinyobjNumberGuard, AnExponentPastIntIsFoundAtItsNumber) {
    struct Case {
        const char* text;
        int line, column;
    };
    for (const Case c : {Case{"v 1e2147483648 0 0\n", 1, 3}, Case{"v 0 0 -.7E-2147483649", 1, 7},
                         Case{"v 0 0 0\r\nv 0 0 0\r\n\tv 0 +3.e99999999999999999999 0\n", 3, 6},
                         Case{"v 0\rv 0\nv 0\r\rvn .e2147483648", 5, 4},
                         Case{"Kd 1 0 1E+0002147483649\n", 1, 8}}) {
        const std::optional<FileLoc> at = rejected_at(c.text);
        ASSERT_TRUE(at.has_value()) << c.text;
        EXPECT_EQ(at->file, "f.obj");
        EXPECT_EQ(at->line, c.line) << c.text;
        EXPECT_EQ(at->column, c.column) << c.text;
    }
}

TEST(TinyobjNumberGuard, NamesAndCommentsAreNotNumbers) {
    for (const char* text :
         {"usemtl x1e99999999999\n", "o e99999999999\n", "g a-1e99999999999\n", "# 1e99999999999\n",
          "   \t# v 1e99999999999\n", "v 1,2e99999999999 0 0\n"})
        EXPECT_FALSE(rejected_at(text).has_value()) << text;
}

TEST(TinyobjNumberGuard, TheMessageShowsAtMostFortyBytesOfTheNumber) {
    const std::string text = "v 1e" + std::string(1000, '9') + "\n";
    try {
        check_number_exponents(text, "f.obj");
        FAIL() << "not rejected";
    } catch (const Error& e) {
        EXPECT_EQ(e.message(), "number '1e" + std::string(38, '9') +
                                   "...' has an exponent past 2147483647 (no float has one)");
    }
}

} // namespace
} // namespace brougham
