#include "assets/obj_text.hpp"

#include <cstddef>
#include <map>
#include <string_view>

namespace brougham {
namespace {

bool blank(char c) {
    return c == ' ' || c == '\t';
}

// The index of `name` in `names`, adding it (first seen at `line`) when new.
std::size_t name_index(std::vector<UsemtlName>& names, std::map<std::string, std::size_t>& index,
                       std::string_view name, int line) {
    const auto [at, added] = index.try_emplace(std::string(name), names.size());
    if (added) names.push_back({std::string(name), line});
    return at->second;
}

} // namespace

PreparedObjText prepare_obj_text(const std::string& file_text) {
    PreparedObjText prepared;
    std::string& out = prepared.text;
    out.reserve(file_text.size());
    std::map<std::string, std::size_t> index;
    const std::string_view text = file_text;
    int line_number = 0;
    std::size_t begin = 0;
    while (begin < text.size()) {
        // Split the line as tinyobjloader's safeGetline does: at "\n", "\r" or "\r\n".
        ++line_number;
        std::size_t end = text.find_first_of("\r\n", begin);
        if (end == std::string_view::npos) end = text.size();
        std::size_t next = end;
        if (next < text.size())
            next += text[next] == '\r' && next + 1 < text.size() && text[next + 1] == '\n' ? 2 : 1;
        const std::string_view line = text.substr(begin, end - begin);
        const std::string_view breaks = text.substr(end, next - end);
        begin = next;

        std::size_t first = 0;
        while (first < line.size() && blank(line[first])) ++first;
        const std::string_view token = line.substr(first);
        const bool skin_weight = token.size() > 2 && token.starts_with("vw") && blank(token[2]);
        const bool smoothing_group = token.size() > 1 && token[0] == 's' && blank(token[1]);
        if (skin_weight || smoothing_group) {
            out += breaks;
        } else if (token.starts_with("usemtl")) {
            // The name as tinyobjloader's parseString reads it.
            std::size_t name_begin = 6;
            while (name_begin < token.size() && blank(token[name_begin])) ++name_begin;
            std::size_t name_end = name_begin;
            while (name_end < token.size() && !blank(token[name_end]) && token[name_end] != '\0')
                ++name_end;
            const std::size_t k =
                1 + name_index(prepared.usemtl, index,
                               token.substr(name_begin, name_end - name_begin), line_number);
            out += "s ";
            out += std::to_string(k);
            out += breaks;
        } else {
            out += line;
            out += breaks;
        }
    }
    return prepared;
}

} // namespace brougham
