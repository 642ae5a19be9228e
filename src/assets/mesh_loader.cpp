#include "brougham/assets/mesh_loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <tiny_obj_loader.h>

#include "assets/obj_text.hpp"
#include "assets/tinyobj_number_guard.hpp"
#include "brougham/core/file_ledger.hpp"
#include "brougham/core/stopwatch.hpp"

namespace brougham {
namespace {

namespace fs = std::filesystem;

// Reads the MTL files an OBJ names, relative to the OBJ's folder as tinyobjloader's own reader
// does, but through read_input (core/file_ledger.hpp): a regular file only, read in full before
// tinyobjloader parses the bytes (its own reader would open a FIFO and wait forever), recorded
// in the command's ledger. Remembers which file each material came from so that its texture
// paths resolve relative to that MTL. A missing MTL stays tinyobjloader's warning (its faces
// show the checker); one that exists but cannot be read (a FIFO, a folder, no permission) is
// an Error naming it, as is a number tinyobjloader cannot read (assets/tinyobj_number_guard.hpp).
class RecordingMaterialReader final : public tinyobj::MaterialReader {
public:
    struct Source {
        std::size_t first = 0, end = 0; // materials [first, end) came from `file`
        fs::path file;
        std::string name; // as the `mtllib` line gives it
    };

    RecordingMaterialReader(const fs::path& obj_folder, const Diagnostics& diagnostics)
        : obj_folder_(obj_folder)
        , diagnostics_(diagnostics) {}

    bool operator()(const std::string& mtl_name, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* names, std::string* warn,
                    std::string* err) override {
        const fs::path file = obj_folder_ / mtl_name;
        std::error_code ec;
        if (!fs::exists(file, ec) &&
            fs::symlink_status(file, ec).type() != fs::file_type::symlink) {
            if (warn)
                *warn += "Material file [ " + mtl_name +
                         " ] not found in a path : " + obj_folder_.string() + "/\n";
            return false;
        }
        RegularFile mtl = read_input(file, "MTL", "a material file the scene uses", diagnostics_);
        const std::size_t bom = std::string_view(mtl.bytes).starts_with("\xEF\xBB\xBF") ? 3 : 0;
        const std::string_view text = std::string_view(mtl.bytes).substr(bom);
        check_number_exponents(text, file.string());
        std::istringstream stream{std::string(text)};
        const std::size_t before = materials->size();
        tinyobj::LoadMtl(names, materials, &stream, warn, err);
        sources.push_back({before, materials->size(), file, mtl_name});
        return true;
    }

    std::vector<Source> sources;

private:
    fs::path obj_folder_;
    const Diagnostics& diagnostics_;
};

// tinyobjloader's warning text, sorted: the kinds brougham handles itself are counted, the
// others kept once each, in order of first appearance.
struct TinyobjWarnings {
    std::size_t degenerate_faces = 0; // faces with fewer than 3 vertices (dropped)
    std::size_t dropped_polygons = 0; // polygons dropped for an out-of-range position index
    std::vector<std::string> others;
};

TinyobjWarnings sort_warnings(const std::string& text) {
    TinyobjWarnings sorted;
    std::size_t begin = 0;
    while (begin < text.size()) {
        std::size_t end = text.find('\n', begin);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(begin, end - begin);
        begin = end + 1;
        // Trim blanks, and the stray '.' tinyobjloader puts after "Degenerated face found\n".
        const auto first = line.find_first_not_of(" \t\r.");
        if (first == std::string::npos) continue;
        line = line.substr(first, line.find_last_not_of(" \t\r") + 1 - first);
        if (line.find("Degenerated face found") != std::string::npos) {
            ++sorted.degenerate_faces;
        } else if (line.find("Face with invalid vertex index found") != std::string::npos) {
            ++sorted.dropped_polygons;
        } else if (line.find("indices out of bounds") != std::string::npos) {
            // Reported precisely, per face, by the validation below.
        } else {
            bool seen = false;
            for (const std::string& other : sorted.others) seen = seen || other == line;
            if (!seen) sorted.others.push_back(std::move(line));
        }
    }
    return sorted;
}

// tinyobjloader's parse errors sometimes carry "line N"; keep it in the location.
int line_in_message(const std::string& message) {
    const auto at = message.find("line ");
    if (at == std::string::npos) return 0;
    int line = 0;
    for (std::size_t i = at + 5; i < message.size() && message[i] >= '0' && message[i] <= '9'; ++i)
        line = line * 10 + (message[i] - '0');
    return line;
}

std::string one_line(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\r') c = ' ';
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text;
}

// From an OBJ corner's index triple to a vertex number. Vertices are numbered in order of
// first use, so the result depends on no hash or memory layout.
//
// Each position keeps a short chain of the vertices made from it (most meshes have one to a
// few per position, and they were made close together in time, so the walk stays in cache).
// Positions with more than `chain_limit` vertices (a cone's tip with a normal per face, or a
// hostile file) continue in an open-addressing hash table, so welding stays linear overall.
class CornerWelder {
public:
    struct Key {
        int position, normal, uv; // 0-based, -1 when absent; position in [0, position_count)
        bool operator==(const Key&) const = default;
    };

    CornerWelder(std::size_t position_count, std::size_t expected_vertices)
        : chain_head_(position_count, none)
        , chain_length_(position_count, 0) {
        keys_.reserve(expected_vertices);
        chain_next_.reserve(expected_vertices);
    }

    // The vertex number of `key`, a new one if the triple was not seen before.
    std::uint32_t weld(const Key& key) {
        const auto position = static_cast<std::size_t>(key.position);
        for (std::uint32_t v = chain_head_[position]; v != none; v = chain_next_[v])
            if (keys_[v] == key) return v;
        if (chain_length_[position] < chain_limit) {
            const std::uint32_t vertex = add(key);
            chain_next_.back() = chain_head_[position];
            chain_head_[position] = vertex;
            ++chain_length_[position];
            return vertex;
        }
        return weld_overflow(key);
    }

    const std::vector<Key>& keys() const { return keys_; }

private:
    static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
    static constexpr std::uint8_t chain_limit = 8;

    std::uint32_t add(const Key& key) {
        const auto vertex = static_cast<std::uint32_t>(keys_.size());
        keys_.push_back(key);
        chain_next_.push_back(none);
        return vertex;
    }

    // Open addressing with linear probing, for keys whose position's chain is full.
    std::uint32_t weld_overflow(const Key& key) {
        if (2 * (overflow_count_ + 1) > overflow_.size()) grow_overflow();
        std::size_t slot = hash(key) & (overflow_.size() - 1);
        while (overflow_[slot] != none) {
            if (keys_[overflow_[slot]] == key) return overflow_[slot];
            slot = (slot + 1) & (overflow_.size() - 1);
        }
        ++overflow_count_;
        return overflow_[slot] = add(key);
    }

    void grow_overflow() {
        std::vector<std::uint32_t> old = std::move(overflow_);
        overflow_.assign(std::max<std::size_t>(64, 2 * old.size()), none);
        for (std::uint32_t v : old) {
            if (v == none) continue;
            std::size_t slot = hash(keys_[v]) & (overflow_.size() - 1);
            while (overflow_[slot] != none) slot = (slot + 1) & (overflow_.size() - 1);
            overflow_[slot] = v;
        }
    }

    // splitmix64's finalizer over the packed triple.
    static std::size_t hash(const Key& key) {
        std::uint64_t x = static_cast<std::uint32_t>(key.position) |
                          std::uint64_t{static_cast<std::uint32_t>(key.normal)} << 32;
        x ^= std::uint64_t{static_cast<std::uint32_t>(key.uv)} * 0x9E3779B97F4A7C15ull;
        x ^= x >> 30;
        x *= 0xBF58476D1CE4E5B9ull;
        x ^= x >> 27;
        x *= 0x94D049BB133111EBull;
        x ^= x >> 31;
        return static_cast<std::size_t>(x);
    }

    std::vector<std::uint32_t> chain_head_;  // per position: its newest vertex, or none
    std::vector<std::uint8_t> chain_length_; // per position: vertices in its chain
    std::vector<std::uint32_t> chain_next_;  // per vertex: the next older one of its position
    std::vector<std::uint32_t> overflow_;    // hash slots: vertex numbers, or none
    std::size_t overflow_count_ = 0;
    std::vector<Key> keys_; // per vertex
};

struct ObjData {
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::vector<RecordingMaterialReader::Source> material_sources;
    std::vector<UsemtlName> usemtl; // smoothing group K is usemtl[K − 1] (obj_text.hpp)
    TinyobjWarnings warnings;
};

// tinyobjloader's "line N" in a message, counted in the prepared text, as the file's line.
std::string with_file_lines(const std::string& message, const PreparedObjText& prepared) {
    if (prepared.expansions.empty()) return message;
    std::string out;
    std::size_t i = 0;
    while (true) {
        const std::size_t at = message.find("line ", i);
        if (at == std::string::npos) break;
        std::size_t digits = at + 5, end = digits;
        while (end < message.size() && message[end] >= '0' && message[end] <= '9') ++end;
        out.append(message, i, digits - i);
        if (end > digits)
            out +=
                std::to_string(prepared.file_line(std::stoi(message.substr(digits, end - digits))));
        i = end;
    }
    out.append(message, i, std::string::npos);
    return out;
}

// Parse: tinyobjloader's LoadObj on a stream of the prepared text (obj_text.hpp) of the bytes
// read_input read (the same parser as ObjReader::ParseFromFile), with a material reader that
// reads MTL files the same way and records where materials came from.
ObjData parse_obj(const fs::path& file, const Diagnostics& diagnostics, MeshLoadTimes& times) {
    const FileLoc where{file.string()};
    std::error_code ec;
    if (fs::is_directory(file, ec)) throw Error(where, "cannot open OBJ: it is a directory");
    if (!fs::exists(file, ec) && fs::symlink_status(file, ec).type() != fs::file_type::symlink)
        throw Error(where, "cannot open OBJ: no such file");
    PreparedObjText prepared;
    Stopwatch step;
    {
        const RegularFile bytes = read_input(file, "OBJ", "a mesh the scene uses", diagnostics);
        times.read = step.lap_ms();
        prepared = prepare_obj_text(bytes.bytes, file.string(), diagnostics.budget());
    } // the file's text is freed before tinyobjloader's arrays grow
    times.prepare = step.lap_ms();
    std::istringstream stream(std::move(prepared.text));
    fs::path folder = file.parent_path();
    if (folder.empty()) folder = ".";
    RecordingMaterialReader material_reader(folder, diagnostics);

    ObjData data;
    std::string warn, err;
    const bool ok = tinyobj::LoadObj(&data.attrib, &data.shapes, &data.materials, &warn, &err,
                                     &stream, &material_reader, /*triangulate=*/true,
                                     /*default_vcols_fallback=*/false);
    times.parse = step.lap_ms();
    if (!ok)
        throw Error(FileLoc{file.string(), prepared.file_line(line_in_message(err))},
                    "cannot parse OBJ: " + one_line(with_file_lines(err, prepared)));
    data.warnings = sort_warnings(with_file_lines(warn + err, prepared)); // err after success: MTL
    data.material_sources = std::move(material_reader.sources);
    data.usemtl = std::move(prepared.usemtl);
    if (data.warnings.dropped_polygons > 0)
        throw Error(where, std::to_string(data.warnings.dropped_polygons) +
                               " polygon(s) with a position index out of range (file has " +
                               std::to_string(data.attrib.vertices.size() / 3) + " positions)");
    return data;
}

std::string plural(std::size_t n, const char* word) {
    return std::to_string(n) + ' ' + word + (n == 1 ? "" : "s");
}

// Validate: every index of every face corner inside its array. Throws at the first bad one.
void check_index(int index, std::size_t count, bool optional, const char* what,
                 const fs::path& file, std::size_t face, const std::string& shape) {
    if (index >= 0 && static_cast<std::size_t>(index) < count) return;
    if (optional && index == -1) return;
    std::string message = "face " + std::to_string(face);
    if (!shape.empty()) message += " (shape \"" + shape + "\")";
    message += ": ";
    if (index < 0)
        message += std::string("relative ") + what + " index points before the first one";
    else
        message += std::string(what) + " index " + std::to_string(index + 1) + " out of range";
    message += " (file has " + plural(count, what) + ")";
    throw Error(FileLoc{file.string()}, message);
}

bool finite(const float* v, int n) {
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(v[i])) return false;
    return true;
}

[[noreturn]] void throw_not_finite(const fs::path& file, const char* what, std::size_t index) {
    throw Error(FileLoc{file.string()}, std::string(what) + ' ' + std::to_string(index + 1) +
                                            " is not finite (a number too large for a float?)");
}

glm::vec3 finite_vec3(const float v[3], const fs::path& mtl, const std::string& material,
                      const char* key) {
    if (!finite(v, 3))
        throw Error(FileLoc{mtl.string()},
                    "material \"" + material + "\": " + key + " is not finite");
    return {v[0], v[1], v[2]};
}

// Materials: the MTL values brougham uses, texture paths relative to the defining MTL.
std::vector<MeshMaterial> convert_materials(const ObjData& data, const fs::path& obj_file) {
    std::vector<MeshMaterial> materials;
    materials.reserve(data.materials.size());
    for (std::size_t i = 0; i < data.materials.size(); ++i) {
        const tinyobj::material_t& m = data.materials[i];
        fs::path mtl = obj_file;
        for (const auto& source : data.material_sources)
            if (i >= source.first && i < source.end) mtl = source.file;
        const fs::path folder = mtl.parent_path();
        MeshMaterial out;
        out.name = m.name;
        out.diffuse = finite_vec3(m.diffuse, mtl, m.name, "Kd");
        out.specular = finite_vec3(m.specular, mtl, m.name, "Ks");
        out.ambient = finite_vec3(m.ambient, mtl, m.name, "Ka");
        if (!std::isfinite(m.shininess) || !std::isfinite(m.dissolve))
            throw Error(FileLoc{mtl.string()},
                        "material \"" + m.name + "\": Ns or d is not finite");
        out.shininess = m.shininess;
        out.dissolve = m.dissolve;
        if (!m.diffuse_texname.empty()) out.diffuse_texture = folder / m.diffuse_texname;
        out.diffuse_wrap = m.diffuse_texopt.clamp ? WrapMode::clamp : WrapMode::repeat;
        if (!m.alpha_texname.empty()) out.alpha_texture = folder / m.alpha_texname;
        materials.push_back(std::move(out));
    }
    return materials;
}

// Each `usemtl` name's material: the first of that name in `materials` (as tinyobjloader's own
// lookup picks). A name no MTL defines is reported at its first `usemtl` line and gets a
// placeholder (MeshMaterial::defined false), appended to `materials`.
std::vector<int> usemtl_materials(const ObjData& data, std::vector<MeshMaterial>& materials,
                                  const fs::path& file, Diagnostics& diagnostics) {
    std::map<std::string, int> by_name;
    for (std::size_t i = 0; i < materials.size(); ++i)
        by_name.try_emplace(materials[i].name, static_cast<int>(i));
    std::vector<int> ids;
    ids.reserve(data.usemtl.size());
    for (const UsemtlName& usemtl : data.usemtl) {
        if (const auto found = by_name.find(usemtl.name); found != by_name.end()) {
            ids.push_back(found->second);
            continue;
        }
        std::string message = "usemtl '" + usemtl.name + "': ";
        if (data.material_sources.empty()) {
            message += "no such material (no MTL file was read)";
        } else {
            message += "no such material in ";
            for (std::size_t i = 0; i < data.material_sources.size(); ++i)
                message += (i == 0 ? "" : ", ") + data.material_sources[i].name;
        }
        if (!diagnostics.strict()) message += "; its faces are drawn as a magenta/black checker";
        diagnostics.warn(FileLoc{file.string(), usemtl.first_line}, message);
        MeshMaterial placeholder;
        placeholder.name = usemtl.name;
        placeholder.defined = false;
        ids.push_back(static_cast<int>(materials.size()));
        materials.push_back(std::move(placeholder));
    }
    return ids;
}

// Validate: what the faces hold, every corner index checked on the way.
struct FaceCensus {
    std::size_t corners = 0;     // triangle corners after fan triangulation: 3·(n − 2) per face
    std::size_t with_normal = 0; // of the file's face corners
    std::size_t with_uv = 0;
    std::size_t lines = 0, points = 0;
};

FaceCensus count_faces(const ObjData& data, const fs::path& file) {
    const tinyobj::attrib_t& attrib = data.attrib;
    const std::size_t position_count = attrib.vertices.size() / 3;
    const std::size_t normal_count = attrib.normals.size() / 3;
    const std::size_t uv_count = attrib.texcoords.size() / 2;
    FaceCensus census;
    for (const tinyobj::shape_t& shape : data.shapes) {
        const auto& indices = shape.mesh.indices;
        census.lines += shape.lines.num_line_vertices.size();
        census.points += shape.points.indices.size();
        std::size_t corner = 0;
        for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
            const std::size_t n = shape.mesh.num_face_vertices[f];
            if (corner + n > indices.size()) break; // (tinyobjloader keeps these consistent)
            for (std::size_t k = corner; k < corner + n; ++k) {
                const tinyobj::index_t& c = indices[k];
                check_index(c.vertex_index, position_count, false, "position", file, f + 1,
                            shape.name);
                check_index(c.normal_index, normal_count, true, "normal", file, f + 1, shape.name);
                check_index(c.texcoord_index, uv_count, true, "texture coordinate", file, f + 1,
                            shape.name);
                census.with_normal += c.normal_index >= 0;
                census.with_uv += c.texcoord_index >= 0;
            }
            corner += n;
            if (n >= 3) census.corners += 3 * (n - 2);
        }
    }
    if (census.corners / 3 > std::numeric_limits<std::uint32_t>::max() / 3)
        throw Error(FileLoc{file.string()}, "too many triangles for 32-bit indices");
    return census;
}

// Which attributes the mesh keeps: normals only when every corner has one, uvs when any has
// (the others get (0, 0)), colours when every position has one.
struct AttributeUse {
    bool normals = false, uvs = false, colors = false;
};

// Reports what is skipped or partial, each once, and decides which attributes to keep.
AttributeUse report_and_choose_attributes(const ObjData& data, const FaceCensus& census,
                                          const FileLoc& where, Diagnostics& diagnostics) {
    for (const std::string& message : data.warnings.others) diagnostics.warn(where, message);
    if (census.lines + census.points > 0)
        diagnostics.warn(where, "skipped " + plural(census.lines, "line") + " and " +
                                    plural(census.points, "point") + " (only faces are drawn)");
    if (data.warnings.degenerate_faces > 0)
        diagnostics.warn(where, "skipped " + plural(data.warnings.degenerate_faces, "face") +
                                    " with fewer than 3 vertices");
    AttributeUse use;
    use.normals = census.corners > 0 && census.with_normal == census.corners;
    if (census.with_normal > 0 && !use.normals)
        diagnostics.warn(where, std::to_string(census.corners - census.with_normal) + " of " +
                                    std::to_string(census.corners) +
                                    " face corners have no normal: the file's normals are "
                                    "ignored");
    use.uvs = census.with_uv > 0;
    if (use.uvs && census.with_uv != census.corners)
        diagnostics.warn(where, std::to_string(census.corners - census.with_uv) + " of " +
                                    std::to_string(census.corners) +
                                    " face corners have no texture coordinate: they get (0, 0)");
    const std::size_t position_floats = data.attrib.vertices.size();
    use.colors = position_floats >= 3 && data.attrib.colors.size() == position_floats;
    return use;
}

// De-index: one vertex per distinct (position, normal, uv) triple, triangles in file order,
// each face fanned (tinyobjloader has triangulated already; a fan covers anything left over).
// Appends the indices to mesh.indices; returns each triangle's material (−1: none).
std::vector<int> weld_triangles(const ObjData& data, const AttributeUse& use,
                                const std::vector<int>& usemtl_ids, std::size_t corner_count,
                                CornerWelder& welder, Mesh& mesh) {
    mesh.indices.reserve(corner_count);
    std::vector<int> triangle_materials;
    triangle_materials.reserve(corner_count / 3);
    for (const tinyobj::shape_t& shape : data.shapes) {
        const auto& indices = shape.mesh.indices;
        std::size_t corner = 0;
        for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
            const std::size_t n = shape.mesh.num_face_vertices[f];
            if (corner + n > indices.size()) break;
            // The face's `usemtl`, carried as its smoothing group (obj_text.hpp); 0: none.
            const std::size_t group =
                f < shape.mesh.smoothing_group_ids.size() ? shape.mesh.smoothing_group_ids[f] : 0;
            const int material =
                group == 0 || group > usemtl_ids.size() ? -1 : usemtl_ids[group - 1];
            auto weld = [&](const tinyobj::index_t& c) {
                return welder.weld({c.vertex_index, use.normals ? c.normal_index : -1,
                                    use.uvs ? c.texcoord_index : -1});
            };
            for (std::size_t k = 1; k + 1 < n; ++k) {
                mesh.indices.push_back(weld(indices[corner]));
                mesh.indices.push_back(weld(indices[corner + k]));
                mesh.indices.push_back(weld(indices[corner + k + 1]));
                triangle_materials.push_back(material);
            }
            corner += n;
        }
    }
    return triangle_materials;
}

// Gathers each welded vertex's attributes into the mesh's arrays, rejecting non-finite values.
void gather_attributes(const tinyobj::attrib_t& attrib, const std::vector<CornerWelder::Key>& keys,
                       const AttributeUse& use, const fs::path& file, Mesh& mesh) {
    mesh.positions.reserve(keys.size());
    mesh.position_ids.reserve(keys.size());
    if (use.normals) mesh.normals.reserve(keys.size());
    if (use.uvs) mesh.uvs.reserve(keys.size());
    if (use.colors) mesh.colors.reserve(keys.size());
    for (const CornerWelder::Key& key : keys) {
        const float* p = &attrib.vertices[3 * static_cast<std::size_t>(key.position)];
        if (!finite(p, 3)) throw_not_finite(file, "position", key.position);
        mesh.positions.emplace_back(p[0], p[1], p[2]);
        mesh.position_ids.push_back(static_cast<std::uint32_t>(key.position));
        if (use.normals) {
            const float* nrm = &attrib.normals[3 * static_cast<std::size_t>(key.normal)];
            if (!finite(nrm, 3)) throw_not_finite(file, "normal", key.normal);
            mesh.normals.emplace_back(nrm[0], nrm[1], nrm[2]);
        }
        if (use.uvs) {
            glm::vec2 uv{0.0f, 0.0f};
            if (key.uv >= 0) {
                const float* t = &attrib.texcoords[2 * static_cast<std::size_t>(key.uv)];
                if (!finite(t, 2)) throw_not_finite(file, "texture coordinate", key.uv);
                uv = {t[0], t[1]};
            }
            mesh.uvs.push_back(uv);
        }
        if (use.colors) {
            const float* c = &attrib.colors[3 * static_cast<std::size_t>(key.position)];
            if (!finite(c, 3)) throw_not_finite(file, "vertex colour", key.position);
            mesh.colors.emplace_back(c[0], c[1], c[2]);
        }
    }
}

// Material ranges: consecutive triangles with the same material merge.
std::vector<MaterialRange> material_ranges_of(const std::vector<int>& triangle_materials) {
    std::vector<MaterialRange> ranges;
    for (std::size_t t = 0; t < triangle_materials.size(); ++t) {
        if (ranges.empty() || ranges.back().material != triangle_materials[t])
            ranges.push_back({static_cast<std::uint32_t>(t), 0, triangle_materials[t]});
        ++ranges.back().triangle_count;
    }
    return ranges;
}

Mesh load_obj_checked(const fs::path& file, Diagnostics& diagnostics);

} // namespace

Mesh load_obj(const fs::path& file, Diagnostics& diagnostics) {
    try {
        return load_obj_checked(file, diagnostics);
    } catch (const std::bad_alloc&) {
        // The estimate (render/memory_budget.hpp) is reserved before loading; this is the
        // last line of defence, so the message still names the file.
        throw Error(FileLoc{file.string()}, "out of memory while loading the OBJ");
    }
}

namespace {

Mesh load_obj_checked(const fs::path& file, Diagnostics& diagnostics) {
    const FileLoc where{file.string()};
    MeshLoadTimes times;
    const ObjData data = parse_obj(file, diagnostics, times);
    Stopwatch post;
    const FaceCensus census = count_faces(data, file);
    const AttributeUse use = report_and_choose_attributes(data, census, where, diagnostics);

    Mesh mesh;
    mesh.path = file;
    mesh.materials = convert_materials(data, file);
    const std::vector<int> usemtl_ids = usemtl_materials(data, mesh.materials, file, diagnostics);

    const std::size_t position_count = data.attrib.vertices.size() / 3;
    CornerWelder welder(position_count, position_count);
    const std::vector<int> triangle_materials =
        weld_triangles(data, use, usemtl_ids, census.corners, welder, mesh);
    gather_attributes(data.attrib, welder.keys(), use, file, mesh);
    mesh.material_ranges = material_ranges_of(triangle_materials);
    if (mesh.indices.empty()) diagnostics.warn(where, "has no faces: the mesh is empty");
    times.post = post.elapsed_ms();
    mesh.load_ms = times;
    return mesh;
}

} // namespace

Mesh load_mesh(const fs::path& file, Diagnostics& diagnostics, NormalsMode normals) {
    return with_normals(load_obj(file, diagnostics), normals);
}

} // namespace brougham
