// Issue 13, item 7: a 3D mesh file whose tets do not form a complex is bad
// input, exit 2 naming the file, the line and the tet, in every format that
// is read (Medit .mesh, TetGen .ele/.node, Gmsh .msh; .vtk is only written).
// The 2D readers refuse the equivalents (a repeated or third triangle on an
// edge, a triangle of zero area).
#include "cli_test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

using vdt_test::RunResult;
using vdt_test::runVdt;

namespace {

void expectRefused(const std::string& name, int line, const std::string& what) {
  const std::string file = vdt_test::corpusFile(name);
  for (const char* command : {"eval ", "render --size 64x64 --out /dev/null/x.png "}) {
    const RunResult r = runVdt(command + file);
    EXPECT_EQ(r.code, 2) << command << file << ": " << r.out;
    EXPECT_NE(r.out.find(file + ":" + std::to_string(line) + ": " + what), std::string::npos)
        << command << file << ": " << r.out;
  }
}

TEST(CliBrokenMeshes3, ADuplicatedTetIsRefused) {
  expectRefused("mesh/duplicate_tet.mesh", 18, "tetrahedron 3 repeats tetrahedron 1 at ");
  expectRefused("ele/duplicate_tet.ele", 4, "tetrahedron 3 repeats tetrahedron 1 at ");
  expectRefused("msh/duplicate_tet.msh", 20, "tetrahedron 3 repeats tetrahedron 2 at ");
}

TEST(CliBrokenMeshes3, AThirdTetOnAFaceIsRefused) {
  expectRefused("mesh/third_tet_on_a_face.mesh", 18, "tetrahedron 3 is a third tetrahedron on the face of");
  expectRefused("msh/third_tet_on_a_face.msh", 20, "tetrahedron 3 is a third tetrahedron on the face of");
}

TEST(CliBrokenMeshes3, OverlappingTetsAreRefused) {
  expectRefused("mesh/overlapping_tets.mesh", 17, "tetrahedron 2 overlaps tetrahedron 1 at ");
}

TEST(CliBrokenMeshes3, AFlatTetIsRefused) {
  expectRefused("mesh/flat_tet_collinear.mesh", 18, "tetrahedron 3 is flat");
  expectRefused("mesh/flat_tet_coplanar.mesh", 18, "tetrahedron 3 is flat");
  expectRefused("ele/flat_tet_collinear.ele", 4, "tetrahedron 3 is flat");
}

// Found by fuzz_mesh3_ele: 4 + attributes overflowed a long. A count no
// line of the file can hold is refused at the header, in both .node readers
// (the mesh's, through its .ele, and the point set's).
TEST(CliBrokenMeshes3, AnAttributeCountNoLineCanHoldIsRefused) {
  for (const std::string& name :
       {std::string("ele/huge_attribute_count.ele"), std::string("node/huge_attribute_count.node")}) {
    const std::string file = vdt_test::corpusFile(name);
    const std::string node = std::filesystem::path(file).replace_extension(".node").string();
    const RunResult r = runVdt("eval " + file);
    EXPECT_EQ(r.code, 2) << file << ": " << r.out;
    EXPECT_NE(r.out.find(node + ":2: the header says 9223372036854775807 attributes per point"),
              std::string::npos)
        << file << ": " << r.out;
  }
}

} // namespace
