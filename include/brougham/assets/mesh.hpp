#pragma once
// A triangle mesh in structure-of-arrays form, as the vertex stage reads it.
//
// Vertices are unique (position, normal, uv, colour) corners of the OBJ; `indices` holds three
// vertex indices per triangle, counter-clockwise seen from the front (the OBJ convention).
// Optional attributes are either empty or exactly as long as `positions`.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "brougham/assets/wrap_mode.hpp"

namespace brougham {

// A material as an MTL file describes it (paths already resolved relative to the MTL), or a
// placeholder for a `usemtl` name that no MTL defines (`defined` false, every other field at
// its default): the resolver draws those faces as the magenta/black missing checker.
struct MeshMaterial {
    std::string name;
    bool defined = true;                   // false: named by `usemtl`, defined by no MTL
    glm::vec3 diffuse{0.8f, 0.8f, 0.8f};   // Kd, linear
    glm::vec3 specular{0.0f, 0.0f, 0.0f};  // Ks
    glm::vec3 ambient{0.0f, 0.0f, 0.0f};   // Ka, times the scene's ambient light
    float shininess = 0.0f;                // Ns
    float dissolve = 1.0f;                 // d: 1 opaque
    std::filesystem::path diffuse_texture; // map_Kd, empty when none
    WrapMode diffuse_wrap{};               // repeat; clamp for `map_Kd -clamp on`
    std::filesystem::path alpha_texture;   // map_d, empty when none
};

// Triangles [first_triangle, first_triangle + triangle_count) use materials[material], or the
// default material when material < 0.
struct MaterialRange {
    std::uint32_t first_triangle = 0;
    std::uint32_t triangle_count = 0;
    int material = -1;
};

// How long a mesh took to load, by step, in milliseconds (`render --stats`); all 0 for a mesh
// not loaded from a file.
struct MeshLoadTimes {
    double read = 0;    // the file's bytes (read_input, core/file_ledger.hpp)
    double prepare = 0; // brougham's text pass: index checks, large polygons (obj_text.hpp)
    double parse = 0;   // tinyobjloader's LoadObj of the prepared text
    double post = 0;    // validation, welding, attributes, materials, normals
};

struct Mesh {
    std::filesystem::path path; // where it was loaded from (for messages)
    MeshLoadTimes load_ms;

    std::vector<glm::vec3> positions;   // object space
    std::vector<glm::vec3> normals;     // object space, not necessarily unit; may be empty
    std::vector<glm::vec2> uvs;         // OBJ convention: v up; may be empty
    std::vector<glm::vec3> colors;      // linear RGB vertex colours; may be empty
    std::vector<std::uint32_t> indices; // 3 per triangle

    // The OBJ position index each vertex came from: vertices sharing it are one point of the
    // surface (used to weld smooth normals across uv seams).
    std::vector<std::uint32_t> position_ids;

    std::vector<MeshMaterial> materials;
    std::vector<MaterialRange> material_ranges; // cover all triangles, in order

    std::size_t triangle_count() const { return indices.size() / 3; }
    std::size_t vertex_count() const { return positions.size(); }
};

} // namespace brougham
