#pragma once
// Text made safe inside HTML and XML (element content and quoted attribute values), for the
// check report and its JUnit file: & < > " ' become entities, and control characters XML 1.0
// forbids (all below 0x20 but tab and newline) become '?'.

#include <string>

namespace brougham {

inline std::string markup_escaped(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (const char ch : text) {
        switch (ch) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        case '\'':
            out += "&#39;";
            break;
        default:
            out += (static_cast<unsigned char>(ch) < 0x20 && ch != '\n' && ch != '\t') ? '?' : ch;
        }
    }
    return out;
}

} // namespace brougham
