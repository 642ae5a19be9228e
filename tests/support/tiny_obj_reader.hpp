#pragma once
// A test-only OBJ reader: `v x y z` and `f a b c …` lines, nothing else (no normals, uvs or
// materials). Faces are fanned into triangles; indices may be `i`, `i/t`, `i//n` or `i/t/n`,
// 1-based or negative (relative). Independent of the library's mesh loader on purpose, so the
// raster tests do not depend on it. Throws std::runtime_error on anything malformed.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "brougham/assets/mesh.hpp"

namespace brougham::raster_test {

inline Mesh read_tiny_obj(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path.string());
    Mesh mesh;
    mesh.path = path;
    std::string line;
    int line_number = 0;
    while (std::getline(in, line)) {
        ++line_number;
        std::istringstream words(line);
        std::string tag;
        if (!(words >> tag)) continue;
        const auto fail = [&](const char* what) {
            throw std::runtime_error(path.string() + ":" + std::to_string(line_number) + ": " +
                                     what);
        };
        if (tag == "v") {
            glm::vec3 p;
            if (!(words >> p.x >> p.y >> p.z)) fail("a vertex needs three coordinates");
            mesh.positions.push_back(p);
        } else if (tag == "f") {
            std::vector<std::uint32_t> corners;
            std::string corner;
            while (words >> corner) {
                const long index = std::stol(corner.substr(0, corner.find('/')));
                const long count = long(mesh.positions.size());
                const long resolved = index < 0 ? count + index : index - 1;
                if (index == 0 || resolved < 0 || resolved >= count)
                    fail("vertex index out of range");
                corners.push_back(std::uint32_t(resolved));
            }
            if (corners.size() < 3) fail("a face needs three vertices");
            for (std::size_t i = 1; i + 1 < corners.size(); ++i)
                mesh.indices.insert(mesh.indices.end(), {corners[0], corners[i], corners[i + 1]});
        }
    }
    return mesh;
}

} // namespace brougham::raster_test
