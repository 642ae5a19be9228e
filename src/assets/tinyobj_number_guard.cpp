#include "assets/tinyobj_number_guard.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "brougham/core/diagnostics.hpp"

namespace brougham {
namespace {

bool digit(char c) {
    return unsigned(c - '0') < 10u;
}

bool blank(char c) {
    return c == ' ' || c == '\t';
}

bool line_break(char c) {
    return c == '\n' || c == '\r';
}

// Whether the exponent starting at text[at] ('e' or 'E') is one tryParseDouble overflows on.
bool exponent_overflows(std::string_view text, std::size_t at) {
    if (at == 0 || !(digit(text[at - 1]) || text[at - 1] == '.')) return false;
    std::size_t i = at + 1;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    constexpr std::uint64_t int_max = std::numeric_limits<int>::max();
    std::uint64_t value = 0;
    for (; i < text.size() && digit(text[i]); ++i)
        if ((value = value * 10 + std::uint64_t(text[i] - '0')) > int_max) return true;
    return false;
}

// Lines up to a position, counted as the scan goes (positions only grow), so the text is
// walked once however many exponents it holds.
class LineCursor {
public:
    explicit LineCursor(std::string_view text)
        : text_(text) {}

    void advance_to(std::size_t at) {
        for (; next_ < at; ++next_) {
            if (!line_break(text_[next_])) continue;
            if (text_[next_] == '\r' && next_ + 1 < text_.size() && text_[next_ + 1] == '\n')
                ++next_;
            ++line_;
            line_begin_ = next_ + 1;
        }
    }
    int line() const { return line_; }
    std::size_t line_begin() const { return line_begin_; }

private:
    std::string_view text_;
    std::size_t next_ = 0, line_begin_ = 0;
    int line_ = 1;
};

} // namespace

void check_number_exponents(std::string_view text, const std::string& file) {
    LineCursor cursor(text);
    std::size_t next_lower = text.find('e'), next_upper = text.find('E');
    while (next_lower != std::string_view::npos || next_upper != std::string_view::npos) {
        const std::size_t at = std::min(next_lower, next_upper); // npos is the largest
        if (at == next_lower)
            next_lower = text.find('e', at + 1);
        else
            next_upper = text.find('E', at + 1);
        if (!exponent_overflows(text, at)) continue;
        // The number starts after the mantissa's digits and '.' and its sign; a word that
        // starts earlier is a name ("usemtl x1e9999999999"), which tinyobjloader reads as text.
        std::size_t begin = at;
        while (begin > 0 && (digit(text[begin - 1]) || text[begin - 1] == '.')) --begin;
        if (begin > 0 && (text[begin - 1] == '+' || text[begin - 1] == '-')) --begin;
        if (begin > 0 && !blank(text[begin - 1]) && !line_break(text[begin - 1])) continue;
        cursor.advance_to(at);
        const std::size_t line_begin = cursor.line_begin();
        if (text[text.find_first_not_of(" \t", line_begin)] == '#') continue; // a comment line
        std::size_t end = at;
        while (end < text.size() && !blank(text[end]) && !line_break(text[end])) ++end;
        constexpr std::size_t shown = 40; // a hostile word may be megabytes long
        const std::string word(text.substr(begin, std::min(end - begin, shown)));
        constexpr int int_max = std::numeric_limits<int>::max();
        throw Error(FileLoc{file, cursor.line(),
                            int(std::min<std::size_t>(begin - line_begin + 1, int_max))},
                    "number '" + word + (end - begin > shown ? "..." : "") +
                        "' has an exponent past " + std::to_string(int_max) +
                        " (no float has one)");
    }
}

} // namespace brougham
