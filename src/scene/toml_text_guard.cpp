#include "scene/toml_text_guard.hpp"

#include <vector>

namespace brougham {

namespace {

// A position in TOML text that knows what is inside a string or a comment: basic ("..."),
// literal ('...') and their multi-line forms, backslash escapes in basic strings. Both scans
// below move through the text with it, so they agree on where every string ends.
class TomlCursor {
protected:
    explicit TomlCursor(std::string_view text)
        : text_(text) {}

    bool starts_with(std::string_view s) const { return text_.substr(i_).starts_with(s); }

    void advance() {
        const unsigned char c = static_cast<unsigned char>(text_[i_++]);
        if (c == '\n') {
            ++position_.line;
            position_.column = 1;
        } else if ((c & 0xC0) != 0x80) { // continuation bytes are part of one character
            ++position_.column;
        }
    }

    void skip_until_newline() {
        while (i_ < text_.size() && text_[i_] != '\n') advance();
    }

    void skip_string(char quote) {
        const std::string_view triple = quote == '"' ? "\"\"\"" : "'''";
        const bool escapes = quote == '"';
        if (starts_with(triple)) {
            for (int k = 0; k < 3; ++k) advance();
            while (i_ < text_.size() && !starts_with(triple)) {
                if (escapes && text_[i_] == '\\' && i_ + 1 < text_.size()) advance();
                advance();
            }
            // The closing delimiter may be preceded by up to two more quotes ("""a"""" is a").
            for (int k = 0; k < 5 && i_ < text_.size() && text_[i_] == quote; ++k) advance();
            return;
        }
        advance(); // opening quote
        while (i_ < text_.size() && text_[i_] != quote && text_[i_] != '\n') {
            if (escapes && text_[i_] == '\\' && i_ + 1 < text_.size()) advance();
            advance();
        }
        if (i_ < text_.size() && text_[i_] == quote) advance(); // an unclosed one: toml++ says so
    }

    std::string_view text_;
    std::size_t i_ = 0;
    TextPosition position_;
};

// Finds the first byte outside strings and comments that is not ASCII.
class NonAsciiScanner : TomlCursor {
public:
    explicit NonAsciiScanner(std::string_view text)
        : TomlCursor(text) {}

    std::optional<TextPosition> first_non_ascii_outside_strings() {
        while (i_ < text_.size()) {
            const char c = text_[i_];
            if (c == '#') {
                skip_until_newline();
            } else if (c == '"' || c == '\'') {
                skip_string(c);
            } else if (static_cast<unsigned char>(c) >= 0x80) {
                return position_;
            } else {
                advance();
            }
        }
        return std::nullopt;
    }
};

// The nesting scan of first_excess_nesting (toml_text_guard.hpp). It follows TOML's shape only
// as far as depth needs: line starts hold a table header or a key, keys are dotted bare or
// quoted segments, a value may open arrays and inline tables; everything else is skipped.
// Malformed text is left to toml++, which stops at its first error anyway.
class NestingScanner : TomlCursor {
public:
    NestingScanner(std::string_view text, int limit)
        : TomlCursor(text)
        , limit_(limit) {}

    std::optional<NestingExcess> scan() {
        bool line_start = true;
        while (i_ < text_.size() && !excess_) {
            const char c = text_[i_];
            if (c == '#') {
                skip_until_newline();
            } else if (c == '\n') {
                advance();
                line_start = stack_.empty();
            } else if (c == ' ' || c == '\t' || c == '\r') {
                advance();
            } else if (line_start && stack_.empty()) {
                line_start = false;
                if (c == '[') {
                    header();
                } else {
                    key(header_depth_);
                }
            } else if (c == '"' || c == '\'') {
                skip_string(c);
            } else if (c == '[' || c == '{') {
                // A value of the last key, or an element one level below its array.
                const bool element = !stack_.empty() && stack_.back().bracket == '[';
                open(c, element ? stack_.back().depth + 1 : value_depth_);
            } else if (c == ']' || c == '}') {
                if (!stack_.empty()) stack_.pop_back();
                advance();
            } else if (c == ',') {
                advance();
                if (!stack_.empty() && stack_.back().bracket == '{') expect_key_ = true;
            } else if (expect_key_ && !stack_.empty() && stack_.back().bracket == '{') {
                key(stack_.back().depth);
            } else {
                advance();
            }
        }
        return excess_;
    }

private:
    struct Open {
        char bracket;
        int depth; // of the array or inline table itself
    };

    void open(char bracket, int depth) {
        check(depth);
        stack_.push_back({bracket, depth});
        advance();
        if (bracket == '{') expect_key_ = true;
    }

    void check(int depth) {
        if (depth > limit_ && !excess_) excess_ = NestingExcess{position_, depth};
    }

    void skip_blanks() {
        while (i_ < text_.size() && (text_[i_] == ' ' || text_[i_] == '\t')) advance();
    }

    // Dotted key segments from here; each one deeper than `base`.
    int segments(int base) {
        int count = 0;
        while (i_ < text_.size() && !excess_) {
            skip_blanks();
            if (i_ >= text_.size()) break;
            const char c = text_[i_];
            ++count;
            check(base + count);
            if (c == '"' || c == '\'') {
                skip_string(c);
            } else {
                const std::size_t before = i_;
                while (i_ < text_.size() && bare(text_[i_])) advance();
                if (i_ == before) break; // not a key: toml++ reports it
            }
            skip_blanks();
            if (i_ >= text_.size() || text_[i_] != '.') break;
            advance();
        }
        return count;
    }

    void header() {
        advance();
        const bool array = i_ < text_.size() && text_[i_] == '[';
        if (array) advance();
        const int count = segments(0);
        header_depth_ = count + (array ? 1 : 0);
        check(header_depth_);
        while (i_ < text_.size() && (text_[i_] == ']' || text_[i_] == ' ' || text_[i_] == '\t'))
            advance();
    }

    void key(int base) {
        expect_key_ = false;
        value_depth_ = base + segments(base);
    }

    static bool bare(char c) {
        return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
               c == '_' || c == '-';
    }

    int limit_;
    std::vector<Open> stack_;
    int header_depth_ = 0;
    int value_depth_ = 0;
    bool expect_key_ = false;
    std::optional<NestingExcess> excess_;
};

} // namespace

std::string_view strip_utf8_bom(std::string_view text) {
    if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
    return text;
}

std::optional<NestingExcess> first_excess_nesting(std::string_view text, int limit) {
    return NestingScanner(text, limit).scan();
}

std::string ascii_shadow(std::string_view text) {
    std::string shadow(text);
    for (char& c : shadow)
        if (static_cast<unsigned char>(c) >= 0x80) c = 'x';
    return shadow;
}

std::optional<TextPosition> first_non_ascii_outside_strings(std::string_view text) {
    return NonAsciiScanner(text).first_non_ascii_outside_strings();
}

} // namespace brougham
