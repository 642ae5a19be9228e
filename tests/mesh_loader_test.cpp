// load_obj: triangulation, de-indexing, validation messages, warnings, colours, materials.

#include "brougham/assets/mesh_loader.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

namespace brougham {
namespace {

namespace fs = std::filesystem;

// A fresh folder per test under the system temp dir, removed afterwards.
class MeshLoader : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        folder_ = fs::temp_directory_path() / (std::string("brougham_mesh_loader_") + info->name() +
                                               "_" + std::to_string(::getpid()));
        fs::remove_all(folder_);
        fs::create_directories(folder_);
    }
    void TearDown() override { fs::remove_all(folder_); }

    fs::path write(const std::string& name, const std::string& text) {
        const fs::path path = folder_ / name;
        fs::create_directories(path.parent_path());
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }

    // The message load_obj throws, or "" when it loads.
    static std::string error_of(const fs::path& file) {
        Diagnostics diagnostics;
        try {
            load_obj(file, diagnostics);
        } catch (const Error& e) {
            return e.what();
        }
        return "";
    }

    fs::path folder_;
};

// The OBJ position index (0-based) of each triangle corner.
std::vector<std::uint32_t> corner_positions(const Mesh& m) {
    std::vector<std::uint32_t> ids;
    for (std::uint32_t v : m.indices) ids.push_back(m.position_ids[v]);
    return ids;
}

TEST_F(MeshLoader, TriangleLoadsWithPositionsAndIds) {
    Diagnostics d;
    const Mesh m = load_obj(write("t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), d);
    ASSERT_EQ(m.triangle_count(), 1u);
    ASSERT_EQ(m.vertex_count(), 3u);
    EXPECT_EQ(m.positions[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2}));
    EXPECT_EQ(m.position_ids, (std::vector<std::uint32_t>{0, 1, 2}));
    EXPECT_TRUE(m.normals.empty());
    EXPECT_TRUE(m.uvs.empty());
    EXPECT_TRUE(m.colors.empty());
    ASSERT_EQ(m.material_ranges.size(), 1u);
    EXPECT_EQ(m.material_ranges[0].material, -1);
    EXPECT_EQ(m.material_ranges[0].triangle_count, 1u);
    EXPECT_TRUE(d.warnings().empty());
}

TEST_F(MeshLoader, QuadSplitsAlongTheShorterDiagonal) {
    // tinyobjloader's rule: [0,1,2],[0,2,3] when |v2 − v0| < |v3 − v1|, else [0,1,3],[1,2,3].
    Diagnostics d;
    const Mesh short02 =
        load_obj(write("q.obj", "v 0 0 0\nv 2 0 0\nv 2 1 0\nv -0.5 1 0\nf 1 2 3 4\n"), d);
    EXPECT_EQ(corner_positions(short02), (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
    const Mesh short13 =
        load_obj(write("q2.obj", "v 0 0 0\nv 2 0 0\nv 2.5 1 0\nv 0 1 0\nf 1 2 3 4\n"), d);
    EXPECT_EQ(corner_positions(short13), (std::vector<std::uint32_t>{0, 1, 3, 1, 2, 3}));
}

TEST_F(MeshLoader, NgonTriangulates) {
    Diagnostics d;
    const Mesh m =
        load_obj(write("hex.obj", "v 1 0 0\nv 0.5 0.87 0\nv -0.5 0.87 0\nv -1 0 0\nv -0.5 -0.87 0\n"
                                  "v 0.5 -0.87 0\nf 1 2 3 4 5 6\n"),
                 d);
    EXPECT_EQ(m.triangle_count(), 4u);
    EXPECT_EQ(m.vertex_count(), 6u);
}

TEST_F(MeshLoader, DeindexesByIndexTriple) {
    Diagnostics d;
    // Two triangles share position 1 and 3; position 3 is used with two different uvs.
    const Mesh m = load_obj(write("s.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                           "vt 0 0\nvt 1 0\nvt 0 1\nvt 0.5 0.5\n"
                                           "f 1/1 2/2 3/3\nf 2/2 4/1 3/4\n"),
                            d);
    ASSERT_EQ(m.vertex_count(), 5u);
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 1, 3, 4}));
    EXPECT_EQ(m.position_ids, (std::vector<std::uint32_t>{0, 1, 2, 3, 2}));
    ASSERT_EQ(m.uvs.size(), 5u);
    EXPECT_EQ(m.uvs[4], glm::vec2(0.5f, 0.5f));
}

TEST_F(MeshLoader, ManyVerticesOnOnePositionWeldExactly) {
    // A fan whose centre has a different normal in each of 40 faces (past the per-position
    // chain, into the overflow table), written twice: the second copy adds no vertex.
    std::string text = "v 0 0 0\n";
    for (int k = 0; k < 40; ++k) text += "v " + std::to_string(k) + " 1 0\nvn 0 0 1\n";
    for (int copy = 0; copy < 2; ++copy)
        for (int k = 1; k <= 40; ++k)
            text += "f 1//" + std::to_string(k) + " " + std::to_string(k + 1) + "//" +
                    std::to_string(k) + " " + std::to_string(k % 40 + 2) + "//" +
                    std::to_string(k) + "\n";
    Diagnostics d;
    const Mesh m = load_obj(write("fan.obj", text), d);
    ASSERT_EQ(m.triangle_count(), 80u);
    EXPECT_EQ(m.vertex_count(), 40u + 80u);
    for (std::size_t c = 0; c < 120; ++c) EXPECT_EQ(m.indices[c], m.indices[c + 120]) << c;
}

TEST_F(MeshLoader, RelativeIndicesResolve) {
    Diagnostics d;
    const Mesh m = load_obj(write("r.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n"
                                           "v 5 5 5\nf -4 -3 -1\n"),
                            d);
    ASSERT_EQ(m.triangle_count(), 2u);
    EXPECT_EQ(m.positions[m.indices[5]], glm::vec3(5, 5, 5));
    EXPECT_EQ(m.positions[m.indices[0]], glm::vec3(0, 0, 0));
}

TEST_F(MeshLoader, OutOfRangeIndexIsAnErrorNamingFileAndFace) {
    const fs::path file =
        write("bad.obj", "o thing\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 57\n");
    EXPECT_EQ(error_of(file), file.string() +
                                  ": face 2 (shape \"thing\"): position index 57 out of range "
                                  "(file has 3 positions)");
    const fs::path normals =
        write("n.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n");
    EXPECT_EQ(error_of(normals),
              normals.string() + ": face 1: normal index 2 out of range (file has 1 normal)");
}

TEST_F(MeshLoader, RelativeIndexBeforeTheFirstIsAnError) {
    const fs::path file = write("rel.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 -3 -2\n");
    EXPECT_EQ(error_of(file), file.string() +
                                  ": face 1: relative position index points before the first one "
                                  "(file has 3 positions)");
}

TEST_F(MeshLoader, OutOfRangeQuadIsAnError) {
    // tinyobjloader drops such a quad while triangulating; brougham reports it.
    const fs::path file = write("q.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 9\n");
    const std::string message = error_of(file);
    EXPECT_NE(message.find(file.string() + ": "), std::string::npos) << message;
    EXPECT_NE(message.find("out of range"), std::string::npos) << message;
}

TEST_F(MeshLoader, MissingFileIsAnErrorNamingIt) {
    const fs::path file = folder_ / "nope.obj";
    EXPECT_EQ(error_of(file), file.string() + ": cannot open OBJ: no such file");
    EXPECT_EQ(error_of(folder_), folder_.string() + ": cannot open OBJ: it is a directory");
}

TEST_F(MeshLoader, ZeroIndexIsAParseErrorWithLine) {
    const fs::path file = write("z.obj", "v 0 0 0\nv 1 0 0\nf 0 1 2\n");
    EXPECT_EQ(error_of(file).rfind(file.string() + ":3: cannot parse OBJ:", 0), 0u)
        << error_of(file);
}

TEST_F(MeshLoader, LinesAndPointsSkippedWithOneWarning) {
    Diagnostics d;
    const fs::path file = write("lp.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3 1\np 1 2\n"
                                          "p 3\nf 1 2 3\n");
    const Mesh m = load_obj(file, d);
    EXPECT_EQ(m.triangle_count(), 1u);
    ASSERT_EQ(d.warnings().size(), 1u);
    EXPECT_EQ(d.warnings()[0],
              file.string() + ": skipped 2 lines and 3 points (only faces are drawn)");
}

TEST_F(MeshLoader, ShortFacesSkippedWithOneWarning) {
    Diagnostics d;
    const fs::path file = write("short.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1\nf 1 2\nf 2 3\n"
                                             "f 1 2 3\n");
    const Mesh m = load_obj(file, d);
    EXPECT_EQ(m.triangle_count(), 1u);
    ASSERT_EQ(d.warnings().size(), 1u);
    EXPECT_EQ(d.warnings()[0], file.string() + ": skipped 3 faces with fewer than 3 vertices");
}

TEST_F(MeshLoader, StrictTurnsWarningsIntoErrors) {
    Diagnostics strict(true);
    const fs::path file = write("s.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nf 1 2 3\n");
    EXPECT_THROW(load_obj(file, strict), Error);
}

TEST_F(MeshLoader, VertexColoursOnlyWhenPresent) {
    Diagnostics d;
    const Mesh coloured =
        load_obj(write("c.obj", "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n"), d);
    ASSERT_EQ(coloured.colors.size(), 3u);
    EXPECT_EQ(coloured.colors[1], glm::vec3(0, 1, 0));
    const Mesh plain = load_obj(write("p.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), d);
    EXPECT_TRUE(plain.colors.empty());
}

TEST_F(MeshLoader, FileNormalsKeptOnlyWhenComplete) {
    Diagnostics d;
    const Mesh full =
        load_obj(write("n.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n"), d);
    ASSERT_EQ(full.normals.size(), 3u);
    EXPECT_EQ(full.normals[2], glm::vec3(0, 0, 1));
    EXPECT_TRUE(d.warnings().empty());
    const Mesh partial = load_obj(write("p.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\n"
                                                 "f 1//1 2//1 3//1\nf 2 4 3\n"),
                                  d);
    EXPECT_TRUE(partial.normals.empty());
    EXPECT_EQ(partial.vertex_count(), 4u); // not split by the ignored normals
    ASSERT_EQ(d.warnings().size(), 1u);
    EXPECT_NE(d.warnings()[0].find("3 of 6 face corners have no normal"), std::string::npos);
}

TEST_F(MeshLoader, HugeCoordinateIsNotFinite) {
    const fs::path file = write("big.obj", "v 0 0 0\nv 1e39 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_EQ(error_of(file),
              file.string() + ": position 2 is not finite (a number too large for a float?)");
}

TEST_F(MeshLoader, NanTextReadsAsZero) {
    // tinyobjloader's documented leniency (docs/meshes.md): nan/inf text becomes 0.
    Diagnostics d;
    const Mesh m = load_obj(write("nan.obj", "v nan inf 1\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), d);
    EXPECT_EQ(m.positions[0], glm::vec3(0, 0, 1));
}

TEST_F(MeshLoader, MaterialsAndRanges) {
    write("mat/looks.mtl", "newmtl red\nKd 1 0 0\nKs 0.5 0.5 0.5\nNs 32\nKa 0.1 0.1 0.1\nd 0.5\n"
                           "map_Kd tex/red.png\nmap_d alpha.png\n"
                           "newmtl blue\nKd 0 0 1\n");
    Diagnostics d;
    const fs::path obj = write("m.obj", "mtllib mat/looks.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                        "f 1 2 3\nusemtl red\nf 1 2 3\nf 1 2 3 \nusemtl blue\n"
                                        "f 1 2 3\nusemtl red\nf 1 2 3\n");
    const Mesh m = load_obj(obj, d);
    EXPECT_TRUE(d.warnings().empty()) << d.warnings()[0];
    ASSERT_EQ(m.materials.size(), 2u);
    const MeshMaterial& red = m.materials[0];
    EXPECT_EQ(red.name, "red");
    EXPECT_EQ(red.diffuse, glm::vec3(1, 0, 0));
    EXPECT_EQ(red.specular, glm::vec3(0.5f));
    EXPECT_EQ(red.ambient, glm::vec3(0.1f));
    EXPECT_EQ(red.shininess, 32.0f);
    EXPECT_EQ(red.dissolve, 0.5f);
    EXPECT_EQ(red.diffuse_texture, folder_ / "mat" / "tex/red.png");
    EXPECT_EQ(red.alpha_texture, folder_ / "mat" / "alpha.png");
    EXPECT_TRUE(m.materials[1].diffuse_texture.empty());

    ASSERT_EQ(m.material_ranges.size(), 4u);
    const int expected[4][3] = {{0, 1, -1}, {1, 2, 0}, {3, 1, 1}, {4, 1, 0}};
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(m.material_ranges[i].first_triangle, std::uint32_t(expected[i][0])) << i;
        EXPECT_EQ(m.material_ranges[i].triangle_count, std::uint32_t(expected[i][1])) << i;
        EXPECT_EQ(m.material_ranges[i].material, expected[i][2]) << i;
    }
}

TEST_F(MeshLoader, MissingMtlIsAWarningNamingTheFile) {
    Diagnostics d;
    const fs::path obj = write("m.obj", "mtllib gone.mtl\nusemtl x\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                        "f 1 2 3\n");
    const Mesh m = load_obj(obj, d);
    EXPECT_EQ(m.triangle_count(), 1u);
    // The face names a material that nothing defines: the placeholder, drawn as the checker.
    ASSERT_EQ(m.materials.size(), 1u);
    EXPECT_FALSE(m.materials[0].defined);
    EXPECT_EQ(m.material_ranges.at(0).material, 0);
    ASSERT_EQ(d.warnings().size(), 3u);
    for (const std::string& w : d.warnings()) EXPECT_EQ(w.rfind(obj.string() + ":", 0), 0u) << w;
    EXPECT_EQ(d.warnings()[2], obj.string() +
                                   ":2: usemtl 'x': no such material (no MTL file was read); its "
                                   "faces are drawn as a magenta/black checker");
}

// Lines 1–5 of the OBJs below: an MTL defining "red", one triangle, a face without usemtl.
const char* const red_mtl = "newmtl red\nKd 1 0 0\n";
const char* const three_positions = "mtllib looks.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

TEST_F(MeshLoader, UsemtlNamingNoMaterialIsReportedAtItsLineAndGetsAPlaceholder) {
    write("looks.mtl", red_mtl);
    // Smoothing groups (ignored) in between must not disturb the materials.
    const fs::path obj = write("m.obj", std::string(three_positions) +
                                            "s 1\nusemtl red\nf 1 2 3\ns off\nusemtl nope\n"
                                            "f 1 2 3 \nf 1 2 3\nusemtl red\nf 1 2 3\n"
                                            "usemtl nope\nf 1 2 3\n");
    Diagnostics d;
    const Mesh m = load_obj(obj, d);
    ASSERT_EQ(d.warnings().size(), 1u);
    EXPECT_EQ(d.warnings()[0], obj.string() + ":10: usemtl 'nope': no such material in looks.mtl; "
                                              "its faces are drawn as a magenta/black checker");
    ASSERT_EQ(m.materials.size(), 2u);
    EXPECT_TRUE(m.materials[0].defined);
    EXPECT_EQ(m.materials[1].name, "nope");
    EXPECT_FALSE(m.materials[1].defined);
    // No usemtl, red, nope ×2, red, nope.
    ASSERT_EQ(m.material_ranges.size(), 5u);
    const int expected[5][3] = {{0, 1, -1}, {1, 1, 0}, {2, 2, 1}, {4, 1, 0}, {5, 1, 1}};
    for (int i = 0; i < 5; ++i) {
        EXPECT_EQ(m.material_ranges[i].first_triangle, std::uint32_t(expected[i][0])) << i;
        EXPECT_EQ(m.material_ranges[i].triangle_count, std::uint32_t(expected[i][1])) << i;
        EXPECT_EQ(m.material_ranges[i].material, expected[i][2]) << i;
    }

    // --strict: an error at the same place, without the fallback's words.
    Diagnostics strict(true);
    try {
        load_obj(obj, strict);
        ADD_FAILURE() << "no error under --strict";
    } catch (const Error& e) {
        EXPECT_EQ(
            std::string(e.what()),
            obj.string() +
                ":10: usemtl 'nope': no such material in looks.mtl (an error under --strict)");
    }
}

TEST_F(MeshLoader, UsemtlLineNumbersCountLinesAsTinyobjloaderDoes) {
    write("looks.mtl", red_mtl);
    // "\r\n", a lone "\r" and a lone "\n" each end one line; the name is the first word.
    for (const char* line_end : {"\n", "\r\n", "\r"}) {
        const std::string newline = line_end;
        std::string text = std::string(three_positions) + "\n  usemtl\tgone extra words\n";
        for (std::size_t at = text.find('\n'); at != std::string::npos;
             at = text.find('\n', at + newline.size()))
            text.replace(at, 1, newline);
        const fs::path obj = write("m.obj", text + "f 1 2 3" + newline);
        Diagnostics d;
        const Mesh m = load_obj(obj, d);
        ASSERT_EQ(d.warnings().size(), 1u);
        EXPECT_EQ(d.warnings()[0].rfind(obj.string() + ":7: usemtl 'gone': ", 0), 0u)
            << d.warnings()[0];
        EXPECT_EQ(m.triangle_count(), 2u);
        EXPECT_EQ(m.material_ranges.size(), 2u);
    }
}

TEST_F(MeshLoader, FacesWithoutUsemtlKeepTheDefaultWithoutAWarning) {
    write("looks.mtl", red_mtl);
    Diagnostics d;
    const Mesh m = load_obj(write("m.obj", std::string(three_positions) + "s 2\nf 1 2 3\n"), d);
    EXPECT_TRUE(d.warnings().empty());
    ASSERT_EQ(m.material_ranges.size(), 1u);
    EXPECT_EQ(m.material_ranges[0].material, -1);
    EXPECT_EQ(m.materials.size(), 1u);
}

TEST_F(MeshLoader, MapKdClampOptionGivesTheClampWrapMode) {
    write("looks.mtl", "newmtl clamped\nmap_Kd -clamp on tex.png\n"
                       "newmtl tiled\nmap_Kd tex.png\n"
                       "newmtl off\nmap_Kd -clamp off tex.png\n");
    Diagnostics d;
    const Mesh m = load_obj(write("m.obj", std::string(three_positions)), d);
    ASSERT_EQ(m.materials.size(), 3u);
    EXPECT_EQ(m.materials[0].diffuse_wrap, WrapMode::clamp);
    EXPECT_EQ(m.materials[0].diffuse_texture, folder_ / "tex.png");
    EXPECT_EQ(m.materials[1].diffuse_wrap, WrapMode::repeat);
    EXPECT_EQ(m.materials[2].diffuse_wrap, WrapMode::repeat);
}

TEST_F(MeshLoader, EmptyFileLoadsEmptyWithAWarning) {
    Diagnostics d;
    const Mesh m = load_obj(write("e.obj", "# nothing\n"), d);
    EXPECT_EQ(m.triangle_count(), 0u);
    EXPECT_TRUE(m.material_ranges.empty());
    EXPECT_EQ(d.warnings().size(), 1u);
}

} // namespace
} // namespace brougham
