#include "scene/toml_text_guard.hpp"

namespace brougham {

namespace {

// Scans TOML text just far enough to know what is inside a string or a comment: basic
// ("..."), literal ('...') and their multi-line forms, backslash escapes in basic strings.
class TomlTextScanner {
public:
    explicit TomlTextScanner(std::string_view text)
        : text_(text) {}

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

private:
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

} // namespace

std::string ascii_shadow(std::string_view text) {
    std::string shadow(text);
    for (char& c : shadow)
        if (static_cast<unsigned char>(c) >= 0x80) c = 'x';
    return shadow;
}

std::optional<TextPosition> first_non_ascii_outside_strings(std::string_view text) {
    return TomlTextScanner(text).first_non_ascii_outside_strings();
}

} // namespace brougham
