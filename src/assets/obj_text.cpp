#include "assets/obj_text.hpp"

#include <array>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <string_view>

#include <glm/vec3.hpp>

#include "assets/polygon_triangulation.hpp"
#include "assets/tinyobj_number_guard.hpp"
#include "brougham/core/allocation_budget.hpp"
#include "brougham/core/diagnostics.hpp"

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

// What the memory budget is charged per corner of a large polygon: its triangle as text
// (about 30 bytes, up to 110 with three 10-digit indices), tinyobjloader's face and index
// arrays for it (about 150 bytes), the triangulation's own arrays (about 100 bytes).
constexpr std::uint64_t bytes_per_large_corner = 400;

// One corner of a face: its three indices as written (0: absent), and where it starts.
struct Corner {
    std::array<std::int64_t, 3> index{}; // position, uv, normal
    int column = 0;
};

class ObjTextPass {
public:
    ObjTextPass(const std::string& text, const std::string& file, AllocationBudget* budget)
        : text_(text)
        , file_(file)
        , budget_(budget) {}

    PreparedObjText run();

private:
    struct LargeFace {
        std::size_t out_at = 0; // where its triangles go in the prepared text
        int line = 0;           // its line in the file
        std::string breaks;     // the line break that ended it
        std::vector<Corner> corners;
        std::array<std::int64_t, 3> counts{}; // positions, uvs, normals before it
    };

    [[noreturn]] void fail(int line, int column, const std::string& message) const {
        throw Error(FileLoc{file_, line, column}, message);
    }

    // Checks the corners of an `f`, `l` or `p` line (`rest` after the keyword; `base` is the
    // column of rest[0]) and counts them, appending them to `kept` when given.
    std::size_t corners_of(std::string_view rest, int line, int base,
                           std::vector<Corner>* kept) const;

    void splice_large_faces(PreparedObjText& prepared);
    glm::dvec3 position(std::int64_t one_based) const;

    const std::string& text_;
    const std::string& file_;
    AllocationBudget* budget_;
    std::vector<std::size_t> position_offsets_; // where each `v` line's numbers start
    std::array<std::int64_t, 3> counts_{};      // positions, uvs, normals so far
    std::vector<LargeFace> large_;
};

std::size_t ObjTextPass::corners_of(std::string_view rest, int line, int base,
                                    std::vector<Corner>* kept) const {
    std::size_t count = 0;
    std::size_t i = 0;
    // tinyobjloader stops a statement at the end of the line or at an embedded NUL.
    const std::size_t end = std::min(rest.find('\0'), rest.size());
    while (true) {
        while (i < end && (blank(rest[i]) || rest[i] == '\r')) ++i;
        if (i >= end) break;
        Corner corner;
        corner.column = base + int(i);
        for (int field = 0; field < 3; ++field) {
            // A token runs to the next blank or '/'; it must be an optional sign and digits.
            // The digits are read as they are scanned; past int's range only the scan goes on.
            const std::size_t start = i;
            const bool negative = i < end && rest[i] == '-';
            if (i < end && (rest[i] == '+' || rest[i] == '-')) ++i;
            const std::size_t digits = i;
            std::int64_t value = 0;
            constexpr std::int64_t int_max = std::numeric_limits<int>::max();
            for (; i < end && unsigned(rest[i] - '0') < 10u; ++i)
                if (value <= int_max) value = value * 10 + (rest[i] - '0');
            const bool token_end = i >= end || blank(rest[i]) || rest[i] == '/';
            const bool empty = i == start && token_end; // an absent index: "1//3"
            if (!empty && !(i > digits && token_end)) {
                while (i < end && !blank(rest[i]) && rest[i] != '/') ++i;
                fail(line, base + int(start),
                     "index '" + std::string(rest.substr(start, i - start)) +
                         "' is not a whole number");
            }
            if (value > int_max)
                fail(line, base + int(start),
                     "index " + std::string(rest.substr(start, i - start)) +
                         " is out of range (at most " + std::to_string(int_max) + ")");
            if (i > start) corner.index[std::size_t(field)] = negative ? -value : value;
            if (i >= end || rest[i] != '/') break;
            ++i; // '/'
        }
        if (kept) kept->push_back(corner);
        ++count;
    }
    return count;
}

glm::dvec3 ObjTextPass::position(std::int64_t one_based) const {
    glm::dvec3 p(0.0);
    if (one_based < 1 || std::size_t(one_based) > position_offsets_.size()) return p;
    std::size_t i = position_offsets_[std::size_t(one_based - 1)];
    for (int axis = 0; axis < 3; ++axis) {
        while (i < text_.size() && blank(text_[i])) ++i;
        double value = 0;
        const auto [ptr, ec] =
            std::from_chars(text_.data() + i, text_.data() + text_.size(), value);
        if (ec != std::errc()) break;
        p[axis] = value;
        i = std::size_t(ptr - text_.data());
    }
    return p;
}

void ObjTextPass::splice_large_faces(PreparedObjText& prepared) {
    if (large_.empty()) return;
    const std::string& out = prepared.text;
    std::string spliced;
    std::size_t copied = 0, extra_lines = 0;
    std::vector<glm::dvec3> points;
    for (LargeFace& face : large_) {
        spliced.append(out, copied, face.out_at - copied);
        copied = face.out_at;
        // Each corner's indices, absolute as tinyobjloader would resolve them at that line.
        std::vector<std::array<std::int64_t, 3>> absolute(face.corners.size());
        points.assign(face.corners.size(), glm::dvec3(0.0));
        static constexpr const char* names[] = {"position", "texture coordinate", "normal"};
        for (std::size_t c = 0; c < face.corners.size(); ++c) {
            for (std::size_t k = 0; k < 3; ++k) {
                std::int64_t index = face.corners[c].index[k];
                if (index < 0) index = face.counts[k] + index + 1;
                if (index < 1 && face.corners[c].index[k] != 0)
                    fail(face.line, face.corners[c].column,
                         std::string("relative ") + names[k] +
                             " index points before the first one");
                absolute[c][k] = face.corners[c].index[k] == 0 ? 0 : index;
            }
            if (absolute[c][0] == 0)
                fail(face.line, face.corners[c].column, "index 0 (OBJ counts from 1)");
            points[c] = position(absolute[c][0]);
        }
        const auto triangles = triangulate_polygon(points);
        prepared.expansions.push_back(
            {face.line + int(extra_lines), int(triangles.size()), face.line});
        extra_lines += triangles.size() - 1;
        for (std::size_t t = 0; t < triangles.size(); ++t) {
            spliced += 'f';
            for (const std::uint32_t c : triangles[t]) {
                const auto& idx = absolute[c];
                spliced += ' ';
                spliced += std::to_string(idx[0]);
                if (idx[1] != 0 || idx[2] != 0) spliced += '/';
                if (idx[1] != 0) spliced += std::to_string(idx[1]);
                if (idx[2] != 0) {
                    spliced += '/';
                    spliced += std::to_string(idx[2]);
                }
            }
            spliced += t + 1 < triangles.size() ? std::string("\n") : face.breaks;
        }
    }
    spliced.append(out, copied, std::string::npos);
    prepared.text = std::move(spliced);
}

// The end of the line that starts at `begin`: the first "\r" or "\n" from there, else the
// text's end. Two memchr scans rather than find_first_of, which tests each character against
// the set one by one.
std::size_t line_end(std::string_view text, std::size_t begin) {
    const char* first = text.data() + begin;
    const std::size_t left = text.size() - begin;
    const void* newline = std::memchr(first, '\n', left);
    const std::size_t to_newline =
        newline ? std::size_t(static_cast<const char*>(newline) - first) : left;
    const void* carriage_return = std::memchr(first, '\r', to_newline);
    return begin + (carriage_return ? std::size_t(static_cast<const char*>(carriage_return) - first)
                                    : to_newline);
}

PreparedObjText ObjTextPass::run() {
    PreparedObjText prepared;
    std::string& out = prepared.text;
    out.reserve(text_.size());
    std::map<std::string, std::size_t> index;
    const std::string_view text = text_;
    // Lines pass through unchanged in runs: `kept_from` is where the run not yet copied to `out`
    // starts, and only a line that changes (or the end) copies the run before it.
    std::size_t kept_from = text.starts_with("\xEF\xBB\xBF") ? 3 : 0; // a UTF-8 byte order mark
    check_number_exponents(text.substr(kept_from), file_);
    const auto copy_kept_run = [&](std::size_t until) {
        out.append(text.substr(kept_from, until - kept_from));
    };
    int line_number = 0;
    std::size_t begin = kept_from;
    while (begin < text.size()) {
        // Split the line as tinyobjloader's safeGetline does: at "\n", "\r" or "\r\n".
        ++line_number;
        const std::size_t end = line_end(text, begin);
        std::size_t next = end;
        if (next < text.size())
            next += text[next] == '\r' && next + 1 < text.size() && text[next + 1] == '\n' ? 2 : 1;
        const std::string_view line = text.substr(begin, end - begin);
        const std::string_view breaks = text.substr(end, next - end);
        const std::size_t line_begin = begin;
        begin = next;

        std::size_t first = 0;
        while (first < line.size() && blank(line[first])) ++first;
        const std::string_view token = line.substr(first);
        const auto keyword = [&](std::string_view word) {
            return token.size() > word.size() && token.starts_with(word) &&
                   blank(token[word.size()]);
        };
        const bool skin_weight = keyword("vw");
        const bool smoothing_group = keyword("s");
        if (keyword("v")) {
            ++counts_[0];
            position_offsets_.push_back(line_begin + first + 2);
        } else if (keyword("vt")) {
            ++counts_[1];
        } else if (keyword("vn")) {
            ++counts_[2];
        } else if (keyword("f") || keyword("l") || keyword("p")) {
            const bool face = token[0] == 'f';
            // Corners are counted without allocating; only a large face's are collected, after
            // the budget has been charged for them.
            const std::size_t count =
                corners_of(token.substr(2), line_number, int(first) + 3, nullptr);
            if (face && count > max_tinyobj_face_corners) {
                if (budget_)
                    budget_->reserve(bytes_per_large_corner * count, FileLoc{file_, line_number},
                                     "a face of " + std::to_string(count) + " corners");
                std::vector<Corner> corners;
                corners.reserve(count);
                corners_of(token.substr(2), line_number, int(first) + 3, &corners);
                copy_kept_run(line_begin);
                kept_from = next;
                large_.push_back(
                    {out.size(), line_number, std::string(breaks), std::move(corners), counts_});
                continue; // its triangles are spliced in here at the end
            }
        }
        if (skin_weight || smoothing_group) {
            copy_kept_run(line_begin);
            kept_from = next;
            out += breaks;
        } else if (token.starts_with("usemtl")) {
            copy_kept_run(line_begin);
            kept_from = next;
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
        }
    }
    copy_kept_run(text.size());
    splice_large_faces(prepared);
    return prepared;
}

} // namespace

int PreparedObjText::file_line(int prepared_line) const {
    int shift = 0;
    for (const Expansion& e : expansions) {
        if (prepared_line < e.prepared_line) break;
        if (prepared_line < e.prepared_line + e.lines) return e.file_line;
        shift += e.lines - 1;
    }
    return prepared_line - shift;
}

PreparedObjText prepare_obj_text(const std::string& file_text, const std::string& file,
                                 AllocationBudget* budget) {
    return ObjTextPass(file_text, file, budget).run();
}

} // namespace brougham
