#pragma once
// The OBJ text as the loader hands it to tinyobjloader, with the statements brougham handles
// itself rewritten. Lines are split as tinyobjloader's reader splits them (at "\n", "\r" or
// "\r\n", leading blanks skipped) and every line break is kept, so tinyobjloader's line numbers
// stay those of the file.
//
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

#include <string>
#include <vector>

namespace brougham {

struct UsemtlName {
    std::string name;   // as written (may be empty: a bare `usemtl`)
    int first_line = 0; // 1-based line of its first `usemtl`
};

struct PreparedObjText {
    std::string text;               // for tinyobjloader
    std::vector<UsemtlName> usemtl; // distinct names, in order of first use
};

// O(text size); allocates the copy and the names only.
PreparedObjText prepare_obj_text(const std::string& file_text);

} // namespace brougham
