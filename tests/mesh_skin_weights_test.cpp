// `vw` skin-weight lines are skipped before tinyobjloader parses (it converts joint ids to int
// unchecked); the rest of the file, and its line numbers, are untouched.

#include <gtest/gtest.h>

#include "brougham/assets/mesh_loader.hpp"
#include "brougham/core/diagnostics.hpp"
#include "support/cli_process.hpp"

using namespace brougham;
using namespace brougham::testing_support;

TEST(MeshSkinWeights, HugeJointIdsAreIgnoredAndTheMeshLoads) {
    TempDir dir;
    write_file(dir.path / "skin.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n  vw 0 1e30 1.0\nvw\t1 inf 0.5\n"
                                      "f 1 2 3\n   ");
    Diagnostics diagnostics;
    const Mesh mesh = load_obj(dir.path / "skin.obj", diagnostics);
    EXPECT_EQ(mesh.triangle_count(), 1u);
    EXPECT_EQ(mesh.vertex_count(), 3u);
}
