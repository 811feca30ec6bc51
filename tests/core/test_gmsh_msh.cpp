// Gmsh .msh through readMesh3/writeMesh3 and readMesh2/writeMesh2: exact
// round trips in the four flavours, hand-written files of both versions,
// malformed and truncated files as InputError.
#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/io/gmsh_msh.h"
#include "core/io/mesh_io2.h"
#include "core/io/mesh_io3.h"

#include "temp_dir_test.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <string>
#include <vector>

using vdt::InputError;
using vdt::MshOptions;
using vdt::TetMesh;

namespace {

const MshOptions kFlavours[] = {{MshOptions::Version::V41, false},
                                {MshOptions::Version::V41, true},
                                {MshOptions::Version::V22, false},
                                {MshOptions::Version::V22, true}};

std::string nameOf(MshOptions o) {
  return std::string(o.version == MshOptions::Version::V41 ? "4.1" : "2.2") +
         (o.binary ? " binary" : " ASCII");
}

// Two Kuhn cubes side by side, one region each, with awkward coordinates
// (17 digits, a subnormal, a negative zero) moved onto the vertices that
// allow it without inverting a tet; tagged faces and names.
TetMesh taggedMesh() {
  TetMesh m;
  for (int i = 0; i < 12; ++i)
    m.points.emplace_back(i % 3, (i / 3) % 2, i / 6);
  m.points[0] = {-0.0, 4.9406564584124654e-324, 0.0};
  m.points[4] = {0.99999999999999989, 1.0000000000000002, 1e-300};
  m.points[11] = {2.0 + 1.0 / 3.0 * 1e-15, 1.0, 0.1 + 0.9};
  auto v = [](int x, int y, int z) { return static_cast<std::uint32_t>(x + 3 * y + 6 * z); };
  const int paths[6][2][3] = {{{1, 0, 0}, {1, 1, 0}}, {{1, 0, 0}, {1, 0, 1}}, {{0, 1, 0}, {1, 1, 0}},
                              {{0, 1, 0}, {0, 1, 1}}, {{0, 0, 1}, {1, 0, 1}}, {{0, 0, 1}, {0, 1, 1}}};
  for (int cube = 0; cube < 2; ++cube)
    for (const auto& p : paths) {
      std::array<std::uint32_t, 4> t{v(cube, 0, 0), v(cube + p[0][0], p[0][1], p[0][2]),
                                     v(cube + p[1][0], p[1][1], p[1][2]), v(cube + 1, 1, 1)};
      if (vdt::predicates::orient3d(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) < 0)
        std::swap(t[2], t[3]);
      m.tets.push_back(t);
      m.region.push_back(cube == 0 ? 7 : 9);
    }
  m.faces = {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 4, 5}};
  m.faceTag = {3, 3, 0, 12};
  m.names = {{2, 3, "left side"}, {3, 7, "left"}, {3, 9, "right cube"}};
  return m;
}

void expectSameTetMesh(const TetMesh& a, const TetMesh& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a.points[i][k]), std::bit_cast<std::uint64_t>(b.points[i][k]))
          << "point " << i << " coordinate " << k;
  EXPECT_EQ(a.tets, b.tets);
  EXPECT_EQ(a.region, b.region);
  EXPECT_EQ(a.faces, b.faces);
  EXPECT_EQ(a.faceTag, b.faceTag);
  EXPECT_EQ(a.names, b.names);
}

class GmshMsh : public vdt::testing::TempDirTest {
protected:
  std::string errorOf(const std::string& name, const std::string& content, bool twoD = false) {
    const std::string path = write(name, content);
    try {
      if (twoD)
        vdt::readMesh2(path);
      else
        vdt::readMesh3(path);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no InputError for " << name;
    return {};
  }
  std::string at(const std::string& name, int line) const {
    return (dir_ / name).string() + ":" + std::to_string(line) + ": ";
  }
};

void expectHas(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << message << "\n  lacks: " << part;
}

TEST_F(GmshMsh, TaggedTetMeshRoundTripsExactlyInAllFourFlavours) {
  const TetMesh mesh = taggedMesh();
  for (MshOptions o : kFlavours) {
    SCOPED_TRACE(nameOf(o));
    const std::string path = (dir_ / "m.msh").string();
    vdt::writeMesh3(path, mesh, nullptr, o);
    expectSameTetMesh(mesh, vdt::readMesh3(path));
    EXPECT_EQ(slurp(path).find('\0') != std::string::npos, o.binary);
  }
}

TEST_F(GmshMsh, WithoutFacesTheBoundaryIsWrittenAsOnePhysicalSurface) {
  TetMesh mesh = taggedMesh();
  mesh.faces.clear();
  mesh.faceTag.clear();
  mesh.region.clear();
  const std::string path = (dir_ / "b.msh").string();
  vdt::writeMesh3(path, mesh);
  const TetMesh back = vdt::readMesh3(path);
  EXPECT_TRUE(back.region.empty()); // no physical volume: no regions
  EXPECT_EQ(back.tets, mesh.tets);
  EXPECT_EQ(back.faces.size(), 20u); // a 2x1x1 box: 10 squares of 2 triangles
  EXPECT_EQ(back.faceTag, std::vector<std::int32_t>(back.faces.size(), 1));
}

// The unit square's two triangles and a tet beside, written by hand.
const char* kAscii41 = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
                       "$PhysicalNames\n1\n3 5 \"solid\"\n$EndPhysicalNames\n"
                       "$Entities\n0 0 1 1\n"
                       "1 0 0 0 1 1 1 1 4 0\n"
                       "1 0 0 0 1 1 1 1 5 0\n$EndEntities\n"
                       "$Nodes\n2 4 10 40\n"
                       "3 1 0 2\n40\n10\n0 0 1\n0 0 0\n"
                       "2 1 1 2\n30\n20\n0 1 0 0.5 0.5\n1 0 0 0.25 0.75\n$EndNodes\n"
                       "$Comments\nanything $Nodes\n$EndComments\n"
                       "$Elements\n2 2 1 2\n"
                       "2 1 2 1\n1 10 20 30\n"
                       "3 1 4 1\n2 10 20 30 40\n$EndElements\n";

TEST_F(GmshMsh, HandWrittenFilesMapSparseTagsParametricNodesAndEntities) {
  const TetMesh m = vdt::readMesh3(write("a.msh", kAscii41));
  ASSERT_EQ(m.points.size(), 4u);
  EXPECT_EQ(m.points[0], glm::dvec3(0, 0, 1)); // tag 40, $Nodes order
  EXPECT_EQ(m.points[3], glm::dvec3(1, 0, 0)); // tag 20, u v dropped
  ASSERT_EQ(m.tets.size(), 1u);
  EXPECT_EQ(m.region, std::vector<std::int32_t>{5});
  ASSERT_EQ(m.faces.size(), 1u);
  EXPECT_EQ(m.faces[0], (std::array<std::uint32_t, 3>{1, 3, 2}));
  EXPECT_EQ(m.faceTag, std::vector<std::int32_t>{4});
  EXPECT_EQ(m.names, (std::vector<vdt::PhysicalName>{{3, 5, "solid"}}));
  // Tets in vdt's orientation.
  const auto& t = m.tets[0];
  EXPECT_GT(vdt::predicates::orient3d(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]), 0);

  const std::string v22 = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n7 0 0 0\n3 1 0 0\n5 0 1 0\n"
                          "9 0 0 1\n$EndNodes\n$Elements\n3\n1 15 2 0 1 7\n2 1 2 0 1 7 3\n"
                          "3 4 2 6 1 7 3 5 9\n$EndElements\n";
  const TetMesh n = vdt::readMesh3(write("b.msh", v22));
  EXPECT_EQ(n.region, std::vector<std::int32_t>{6});
  EXPECT_TRUE(n.faces.empty());
}

TEST_F(GmshMsh, MalformedAsciiFilesNameFileAndLine) {
  const std::string head = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  const std::string nodes = "$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n$EndNodes\n";
  expectHas(errorOf("v.msh", "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n"), at("v.msh", 2) + "MSH version '3.0'");
  expectHas(errorOf("v4.msh", "$MeshFormat\n4 0 8\n$EndMeshFormat\n"),
            at("v4.msh", 2) + "MSH 4.0 is not read");
  expectHas(errorOf("o2.msh", head + nodes + "$Elements\n1\n1 11 2 0 1 1 2 3 4 1 2 3 4 1 2\n$EndElements\n"),
            at("o2.msh", 13) +
                "element type 11 (second-order tetrahedron (10 nodes)): only linear triangles");
  expectHas(errorOf("hex.msh", head + nodes + "$Elements\n1\n1 5 2 0 1 1 2 3 4 1 2 3 4\n$EndElements\n"),
            at("hex.msh", 13) + "element type 5 (hexahedron)");
  expectHas(errorOf("undef.msh", head + nodes + "$Elements\n1\n1 4 2 0 1 1 2 3 8\n$EndElements\n"),
            at("undef.msh", 13) + "the element uses node 8, which $Nodes does not define");
  expectHas(errorOf("few.msh", head + "$Nodes\n5\n1 0 0 0\n2 1 0 0\n$EndNodes\n"),
            at("few.msh", 8) + "expected a node tag, found '$EndNodes'");
  expectHas(errorOf("many.msh", head + "$Nodes\n1\n1 0 0 0\n2 1 0 0\n$EndNodes\n"),
            at("many.msh", 7) + "expected $EndNodes, found '2'");
  expectHas(errorOf("nan.msh", head + "$Nodes\n1\n1 0 nan 0\n$EndNodes\n"),
            at("nan.msh", 6) + "node 1 has a coordinate that is not a finite number");
  expectHas(errorOf("early.msh", head + "$Nodes\n2\n1 0 0 0\n"), at("early.msh", 7) + "the file ends early");
  expectHas(
      errorOf("twice.msh", head + "$Nodes\n2\n1 0 0 0\n1 1 0 0\n$EndNodes\n$Elements\n0\n$EndElements\n"),
      "twice.msh: node tag 1 is defined twice");
  expectHas(errorOf("noel.msh", head + nodes), "noel.msh: no $Elements section");
  expectHas(errorOf("tri.msh", head + nodes + "$Elements\n1\n1 2 2 0 1 1 2 3\n$EndElements\n"),
            "tri.msh: a 2D mesh (triangles, no tetrahedra)");
  expectHas(errorOf("tet2d.msh", head + nodes + "$Elements\n1\n1 4 2 0 1 1 2 3 4\n$EndElements\n", true),
            "tet2d.msh: a tetrahedral mesh (1 tetrahedra)");
  expectHas(errorOf("blocks.msh",
                    std::string(kAscii41).replace(std::string(kAscii41).find("2 4 10 40"), 9, "2 5 10 40")),
            at("blocks.msh", 14) + "the blocks hold 4 nodes but the section announces 5");
  expectHas(errorOf("junk.msh", "hello\n"), at("junk.msh", 1) + "not a Gmsh .msh file");
}

TEST_F(GmshMsh, MalformedBinaryFilesNameFileAndSection) {
  const std::string path = (dir_ / "ok.msh").string();
  vdt::writeMesh3(path, taggedMesh(), nullptr, {MshOptions::Version::V41, true});
  const std::string good = slurp(path);
  // Big-endian: the check integer byte-swapped.
  std::string be = good;
  const std::size_t one = be.find("4.1 1 8\n") + 8;
  be.replace(one, 4, std::string("\0\0\0\1", 4));
  expectHas(errorOf("be.msh", be), "be.msh: $MeshFormat: a big-endian binary file");
  // An element's node tag past the last node.
  std::string undef = good;
  const std::size_t elements = undef.find("$Elements\n") + 10;
  const std::size_t firstNode = elements + 32 + 20 + 8; // header, block header, element tag
  const std::uint64_t bad = 99;
  undef.replace(firstNode, 8, std::string(reinterpret_cast<const char*>(&bad), 8));
  expectHas(errorOf("undef.msh", undef), "undef.msh: element 1: the element uses node 99");
  // A block of an element type vdt does not read.
  std::string quad = good;
  const std::int32_t type = 3;
  quad.replace(elements + 32 + 8, 4, std::string(reinterpret_cast<const char*>(&type), 4));
  expectHas(errorOf("quad.msh", quad), "element type 3 (quadrangle): only linear triangles");
  // 2.2: a block header that claims more elements than the section.
  vdt::writeMesh3(path, taggedMesh(), nullptr, {MshOptions::Version::V22, true});
  std::string v22 = slurp(path);
  const std::size_t header = v22.find('\n', v22.find("$Elements\n") + 10) + 1;
  const std::int32_t huge = 1 << 30;
  v22.replace(header + 4, 4, std::string(reinterpret_cast<const char*>(&huge), 4));
  expectHas(errorOf("count.msh", v22),
            "count.msh: $Elements, a block of element type 2 (triangle): a block of");
}

// A file cut anywhere before its last end keyword is complete is refused;
// never a crash, never an out-of-bounds read (run under ASan to see it).
TEST_F(GmshMsh, EveryTruncationOfABinaryFileIsAnInputError) {
  for (MshOptions o : {kFlavours[1], kFlavours[3]}) {
    SCOPED_TRACE(nameOf(o));
    const std::string path = (dir_ / "full.msh").string();
    vdt::writeMesh3(path, taggedMesh(), nullptr, o);
    const std::string full = slurp(path);
    int errors = 0;
    for (std::size_t n = 0; n + 2 <= full.size(); ++n) {
      const std::string cut = write("cut.msh", full.substr(0, n));
      try {
        vdt::readMesh3(cut);
        ADD_FAILURE() << "no error when cut to " << n << " of " << full.size() << " bytes";
      } catch (const InputError&) {
        ++errors;
      }
    }
    EXPECT_EQ(static_cast<std::size_t>(errors), full.size() - 1);
  }
}

TEST_F(GmshMsh, WriterRefusesWhatMshCannotHoldBeforeTouchingTheFile) {
  const std::string path = write("keep.msh", "precious");
  TetMesh m = taggedMesh();
  m.region[2] = -1;
  EXPECT_THROW(vdt::writeMesh3(path, m), InputError);
  m = taggedMesh();
  m.faceTag.pop_back();
  EXPECT_THROW(vdt::writeMesh3(path, m), InputError);
  m = taggedMesh();
  m.names[0].name = "a \"quoted\" name";
  EXPECT_THROW(vdt::writeMesh3(path, m), InputError);
  EXPECT_EQ(slurp(path), "precious");
}

TEST_F(GmshMsh, TwoDMeshRoundTripsInAllFourFlavoursCounterClockwise) {
  vdt::Mesh2 mesh;
  auto a = mesh.add_vertex({0.1, 1.0 / 3.0, 0});
  auto b = mesh.add_vertex({1.0 + 1e-7, 2.0 / 3.0, 0});
  auto c = mesh.add_vertex({0.7, -0.0, 0});
  auto d = mesh.add_vertex({-1.0 / 7.0, 4.9406564584124654e-324, 0});
  mesh.add_face(a, c, b);
  mesh.add_face(a, d, c);
  for (MshOptions o : kFlavours) {
    SCOPED_TRACE(nameOf(o));
    const std::string path = (dir_ / "t.msh").string();
    vdt::writeMesh2(path, mesh, o);
    const vdt::Mesh2 back = vdt::readMesh2(path);
    ASSERT_EQ(back.n_vertices(), 4u);
    for (auto v : mesh.vertices())
      for (int k = 0; k < 3; ++k)
        EXPECT_EQ(std::bit_cast<std::uint64_t>(mesh.point(v)[k]),
                  std::bit_cast<std::uint64_t>(back.point(vdt::Mesh2::VertexHandle(v.idx()))[k]));
    ASSERT_EQ(back.n_faces(), 2u);
    for (auto f : back.faces()) {
      std::vector<int> ids;
      for (auto v : back.fv_range(f))
        ids.push_back(v.idx());
      EXPECT_EQ(vdt::predicates::orient2d(vdt::pos2(back, vdt::Mesh2::VertexHandle(ids[0])),
                                          vdt::pos2(back, vdt::Mesh2::VertexHandle(ids[1])),
                                          vdt::pos2(back, vdt::Mesh2::VertexHandle(ids[2]))),
                1);
    }
    // The boundary is written as 4 lines, which the reader skips.
    const vdt::gmsh::MshFile file = vdt::gmsh::readMsh(path);
    EXPECT_EQ(file.triangles.size(), 2u);
  }
}

} // namespace
