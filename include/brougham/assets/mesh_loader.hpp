#pragma once
// Wavefront OBJ (+ MTL) loading into a Mesh, through tinyobjloader, validated afterwards.
//
// tinyobjloader is lenient: it lets out-of-range and relative indices through, reads `nan`/`inf`
// text as 0 without a word and reports no line numbers. So the loader checks what it got:
//
// - Polygons are triangulated by tinyobjloader (quads split along the shorter diagonal, larger
//   n-gons by its ear clipping). Faces are numbered 1-based within their shape ("o"/"g"),
//   counted after that triangulation.
// - Every position, normal and texture-coordinate index is checked; one out of range (also a
//   relative one resolving before the first element) throws brougham::Error:
//   `file: face 12 (shape "name"): position index 57 out of range (file has 40 positions)`.
//   (A relative normal or uv index resolving to exactly one before the first element cannot be
//   told apart from "no normal"/"no uv" in tinyobjloader's output and is taken as absent.)
// - Non-finite values (a number too large for a float) in a used vertex or a material throw.
// - Lines (`l`) and points (`p`) are skipped with one warning giving their counts; faces with
//   fewer than 3 vertices are skipped with one warning giving theirs.
// - tinyobjloader's own warnings (a missing MTL, …) go to `diagnostics`, each distinct message
//   once, naming the OBJ file.
// - A `usemtl` naming a material that no MTL of the file defines is reported once per name at
//   its first line, `file:12: usemtl 'nope': no such material in m.mtl; its faces are drawn as
//   a magenta/black checker`, and its faces get a placeholder material (MeshMaterial::defined
//   false) that the resolver draws as the checker.
//
// The result has unique (position, normal, uv, colour) vertices (see mesh.hpp):
// - normals only when every face corner has one (otherwise none, with a warning when some
//   corners had one: `normals = "auto"` then computes flat normals);
// - uvs when any corner has one (corners without get (0, 0), with a warning);
// - colours only when every `v` line carries `r g b` (the `v x y z r g b` extension);
// - materials from every MTL the file names, texture paths resolved relative to that MTL's
//   folder (with map_Kd's `-clamp on` as MeshMaterial::diffuse_wrap), then the placeholders;
//   material ranges cover all triangles, material -1 where a face names none.
// Loading is O(corners) time and memory; the file's vertices are de-indexed per position
// (a short chain, then a hash table) on the (position, normal, uv) triple, in first-use order.

#include <filesystem>

#include "brougham/assets/mesh.hpp"
#include "brougham/assets/mesh_normals.hpp"
#include "brougham/core/diagnostics.hpp"

namespace brougham {

// Loads `file`. Throws brougham::Error naming the file when it cannot be opened or parsed, or
// fails validation; tolerable defects are reported to `diagnostics` (which throws instead under
// --strict). An OBJ without faces loads as an empty mesh, with a warning.
// The file as it is: its normals may be empty, and a shader then reads zero normals (load_mesh
// is what to draw).
Mesh load_obj(const std::filesystem::path& file, Diagnostics& diagnostics);

// A mesh ready to draw: load_obj, then with_normals(mesh, normals) (mesh_normals.hpp). This is
// the mesh a scene object with `normals = <mode>` draws (the scene path's MeshCache::load(file,
// mode) makes the same one), and the default is a scene's default, `auto`: the file's normals
// when every face corner has one, else flat ones. So a mesh without normals is lit the same
// whether a program draws it through the C++ API or a scene names it.
Mesh load_mesh(const std::filesystem::path& file, Diagnostics& diagnostics,
               NormalsMode normals = NormalsMode::automatic);

} // namespace brougham
