#pragma once
// The OBJ text as the loader hands it to tinyobjloader, checked and with the statements
// brougham handles itself rewritten, in one pass. Lines are split as tinyobjloader's reader
// splits them (at "\n", "\r" or "\r\n", leading blanks skipped) and every line break is kept,
// so tinyobjloader's line numbers stay those of the file (except after a large polygon, see
// below; file_line maps them back).
//
// - A UTF-8 byte order mark at the start is dropped (tinyobjloader would not recognise the
//   first statement behind it and silently skip that line).
// - Every index of an `f`, `l` or `p` corner (`v`, `v/vt`, `v//vn`, `v/vt/vn`) must be a whole
//   number that fits an int: tinyobjloader reads each with atoi, which stops at the first
//   non-digit (`3xyz`, `1.9` would be 3 and 1) and wraps past 2^31 (a huge index would become
//   a valid one). Anything else is an Error at the token's line and column. (An index 0, and an
//   empty one, are left to tinyobjloader, which rejects them with the line.)
// - A face with more than max_tinyobj_face_corners corners is taken out of tinyobjloader's
//   hands: its ear clipping is quadratic or worse in the corner count. brougham triangulates it
//   (assets/polygon_triangulation.hpp, O(n log n)) and hands tinyobjloader the triangles as
//   `f` lines with absolute indices, all in place of the face, which shifts the lines after it
//   (file_line). The text then grows by about 30 bytes per triangle, reserved from the
//   memory budget first. Faces with at most that many corners, every ordinary mesh's, keep
//   tinyobjloader's triangulation (the quad rule, its ear clipping) exactly.
// - A number with an exponent past int's range is an Error at its line and column
//   (assets/tinyobj_number_guard.hpp: tinyobjloader's reader overflows on it).
// - `vw` (skin weight) lines are emptied: brougham draws no skins, and tinyobjloader 2.0.0rc10
//   converts a joint id to int without a range check (undefined behaviour for 1e30 or inf;
//   found by fuzz_obj, tests/fuzz/regressions/obj/).
// - `usemtl NAME` lines become `s K`, K = 1 + the index of NAME in `usemtl`, and the file's own
//   `s` (smoothing group) lines are emptied: brougham ignores smoothing groups. tinyobjloader
//   keeps each face's current group in shape.mesh.smoothing_group_ids (per triangle, after
//   triangulation), so the loader reads every triangle's `usemtl` back from it, 0 meaning "no
//   usemtl yet". Why: tinyobjloader gives a `usemtl` naming a material no MTL defines the id
//   −1, the same as no `usemtl` at all, and no line number; brougham must tell them apart (the
//   first is drawn as the missing-material checker) and name the line.
// NAME is read as tinyobjloader reads it: the first blank-separated word after `usemtl`.

#include <cstddef>
#include <string>
#include <vector>

namespace brougham {

class AllocationBudget;

// Faces with more corners than this are triangulated by brougham (see above). No mesh the
// project or its test models use comes near it; tinyobjloader's worst case at this size is
// 32³ steps per face, a few microseconds.
inline constexpr std::size_t max_tinyobj_face_corners = 32;

struct UsemtlName {
    std::string name;   // as written (may be empty: a bare `usemtl`)
    int first_line = 0; // 1-based line of its first `usemtl`
};

struct PreparedObjText {
    std::string text;               // for tinyobjloader
    std::vector<UsemtlName> usemtl; // distinct names, in order of first use

    // Where the large polygons went: from `prepared_line` on, `lines` lines of triangles stand
    // for the file's line `file_line`.
    struct Expansion {
        int prepared_line = 0, lines = 0, file_line = 0;
    };
    std::vector<Expansion> expansions;

    // The file's line of line `prepared_line` of `text`.
    int file_line(int prepared_line) const;
};

// O(text size), plus O(n log n) per large polygon of n corners. `file` names the file in
// errors; `budget` (may be null) is charged for the large polygons' triangles before they are
// made. Throws Error at file:line:col for a malformed index.
PreparedObjText prepare_obj_text(const std::string& file_text, const std::string& file,
                                 AllocationBudget* budget);

} // namespace brougham
