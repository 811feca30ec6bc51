#include "core/base/errors.h"
#include "core/io/mesh_io3.h"
#include "mesh_io3_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using vdt::InputError;
using vdt::TetFields;
using vdt::TetMesh;
using namespace vdt::testing::mesh_io3;

namespace {

// ---------------------------------------------------------------- round trips

TEST_F(MeshIo3, MeditRoundTripIsExact) {
  const TetMesh m = awkwardMesh();
  vdt::writeMesh3(path("a.mesh"), m);
  expectSameMesh(m, vdt::readMesh3(path("a.mesh")));
}

TEST_F(MeshIo3, TetgenRoundTripIsExactAndWritesBothFiles) {
  const TetMesh m = awkwardMesh();
  vdt::writeMesh3(path("a.ele"), m);
  EXPECT_EQ(listing(), (std::set<std::string>{"a.ele", "a.node"}));
  expectSameMesh(m, vdt::readMesh3(path("a.ele")));
}

TEST_F(MeshIo3, RoundTripKeepsBoundaryFreeVertexAndFlags) {
  TetMesh m = kuhnCube();
  m.points.emplace_back(0.25, 0.5, 2.0); // used by no tet: still kept
  m.boundary.assign(m.points.size(), 1);
  m.boundary.back() = 0;
  for (const char* name : {"b.mesh", "b.ele"}) {
    vdt::writeMesh3(path(name), m);
    TetMesh back = vdt::readMesh3(path(name));
    TetMesh plain = m;
    plain.boundary.clear();
    expectSameMesh(plain, back);
  }
  // The flags travel as Medit vertex references and TetGen markers.
  const auto sections = meditSections(slurp(dir_ / "b.mesh"));
  const auto& verts = sections.at("Vertices").records;
  ASSERT_EQ(verts.size(), m.points.size());
  for (std::size_t i = 0; i < verts.size(); ++i)
    EXPECT_EQ(verts[i].at(3), m.boundary[i] ? "1" : "0");
  const std::vector<std::string> node = lines(slurp(dir_ / "b.node"));
  std::vector<std::string> records;
  for (const auto& l : node)
    if (!l.empty() && l[0] != '#')
      records.push_back(l);
  EXPECT_EQ(tokens(records.at(0)), (std::vector<std::string>{"9", "3", "0", "1"}));
  EXPECT_EQ(tokens(records.at(9)).back(), "0");
  EXPECT_EQ(tokens(records.at(1)).back(), "1");
  EXPECT_EQ(tokens(records.at(1)).front(), "1"); // numbered from 1, as TetGen does by default
}

TEST_F(MeshIo3, ExtensionsAreCaseInsensitive) {
  EXPECT_TRUE(vdt::isMesh3Path("x.MESH"));
  EXPECT_TRUE(vdt::isMesh3Path("dir/x.Ele"));
  EXPECT_TRUE(vdt::isMesh3Path("x.vtk"));
  EXPECT_FALSE(vdt::isMesh3Path("x.node"));
  EXPECT_FALSE(vdt::isMesh3Path("x.off"));
  EXPECT_FALSE(vdt::isMesh3Path("mesh"));
  const TetMesh m = kuhnCube();
  vdt::writeMesh3(path("c.MESH"), m);
  vdt::writeMesh3(path("c.ELE"), m);
  EXPECT_EQ(listing(), (std::set<std::string>{"c.MESH", "c.ELE", "c.NODE"}));
  expectSameMesh(m, vdt::readMesh3(path("c.MESH")));
  expectSameMesh(m, vdt::readMesh3(path("c.ELE")));
}

// ------------------------------------------------------------ Medit specifics

TEST_F(MeshIo3, MeditBoundaryTrianglesAreTheFacesUsedOnceOrientedOutwards) {
  const TetMesh m = kuhnCube();
  vdt::writeMesh3(path("cube.mesh"), m);
  const auto sections = meditSections(slurp(dir_ / "cube.mesh"));
  const MeditSection& tris = sections.at("Triangles");
  ASSERT_EQ(tris.count, 12);
  std::set<Face> written;
  for (const auto& r : tris.records) {
    ASSERT_EQ(r.size(), 4u);
    EXPECT_EQ(r[3], "1");
    Face f{static_cast<std::uint32_t>(std::stoul(r[0]) - 1), static_cast<std::uint32_t>(std::stoul(r[1]) - 1),
           static_cast<std::uint32_t>(std::stoul(r[2]) - 1)};
    // Outwards: the right-hand normal points away from the cube's centre.
    const glm::dvec3 a = m.points[f[0]], b = m.points[f[1]], c = m.points[f[2]];
    const glm::dvec3 centroid = (a + b + c) / 3.0;
    EXPECT_GT(dot(cross(b - a, c - a), centroid - glm::dvec3(0.5)), 0.0);
    std::sort(f.begin(), f.end());
    written.insert(f);
  }
  EXPECT_EQ(written, facesUsedOnce(m));
  EXPECT_EQ(written.size(), 12u); // no face twice
  const MeditSection& tets = sections.at("Tetrahedra");
  ASSERT_EQ(tets.count, 6);
  for (const auto& r : tets.records)
    EXPECT_EQ(r.at(4), "1");
}

TEST_F(MeshIo3, MeditBoundaryTrianglesOfAGrid) {
  const TetMesh m = kuhnGrid(3);
  vdt::writeMesh3(path("grid.mesh"), m);
  const auto sections = meditSections(slurp(dir_ / "grid.mesh"));
  std::set<Face> written;
  for (const auto& r : sections.at("Triangles").records) {
    Face f{static_cast<std::uint32_t>(std::stoul(r[0]) - 1), static_cast<std::uint32_t>(std::stoul(r[1]) - 1),
           static_cast<std::uint32_t>(std::stoul(r[2]) - 1)};
    const glm::dvec3 a = m.points[f[0]], b = m.points[f[1]], c = m.points[f[2]];
    EXPECT_GT(dot(cross(b - a, c - a), (a + b + c) / 3.0 - glm::dvec3(1.5)), 0.0);
    std::sort(f.begin(), f.end());
    written.insert(f);
  }
  EXPECT_EQ(sections.at("Triangles").count, 6 * 9 * 2);
  EXPECT_EQ(written, facesUsedOnce(m));
  expectSameMesh(m, vdt::readMesh3(path("grid.mesh")));
}

TEST_F(MeshIo3, MeditBoundaryTrianglesOfAMeshWithAnInteriorVertex) {
  // A tet split at an inner point into 4, in both orientations: the 4 outer
  // faces only, each oriented away from the inner point.
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.2, 0.2, 0.2}};
  m.tets = {{4, 1, 2, 3}, {0, 4, 2, 3}, {0, 1, 4, 3}, {0, 2, 1, 4}};
  vdt::writeMesh3(path("s.mesh"), m);
  const auto sections = meditSections(slurp(dir_ / "s.mesh"));
  std::set<Face> written;
  for (const auto& r : sections.at("Triangles").records) {
    Face f{static_cast<std::uint32_t>(std::stoul(r[0]) - 1), static_cast<std::uint32_t>(std::stoul(r[1]) - 1),
           static_cast<std::uint32_t>(std::stoul(r[2]) - 1)};
    const glm::dvec3 a = m.points[f[0]], b = m.points[f[1]], c = m.points[f[2]];
    EXPECT_LT(dot(cross(b - a, c - a), m.points[4] - a), 0.0);
    std::sort(f.begin(), f.end());
    written.insert(f);
  }
  EXPECT_EQ(written, facesUsedOnce(m));
  EXPECT_EQ(written.size(), 4u);
}

TEST_F(MeshIo3, MeditReadsOtherWritersLayouts) {
  // Gmsh style: numbers on their own lines, leading blanks, other sections,
  // lower-case keywords, comments, CRLF, no End; Vertices after Tetrahedra.
  const std::string text = " MeshVersionFormatted\r\n 1\r\n # a comment\r\n Dimension\r\n 3\r\n"
                           "edges 2\r\n1 2 0\r\n2 3 0\r\n"
                           "Tetrahedra\r\n 1\r\n 1 2 3 4 7\r\n"
                           "Corners 1\n 1\n"
                           "vertices\n4\n0 0 0 5\n1 0 0 -1\n0 1 0 0 # trailing comment\n0 0 1e0 0\n"
                           "Triangles\n1\n1 2 3 0\n"
                           "Normals 1\n0 0 1\n"
                           "SomeFutureSection 2\nany thing\ngoes here\n";
  write("g.mesh", text);
  const TetMesh m = vdt::readMesh3(path("g.mesh"));
  ASSERT_EQ(m.points.size(), 4u);
  EXPECT_EQ(m.points[3], glm::dvec3(0, 0, 1));
  ASSERT_EQ(m.tets.size(), 1u);
  // Positive volume in the file, vdt's orientation once read.
  EXPECT_EQ(m.tets[0], (std::array<std::uint32_t, 4>{0, 1, 3, 2}));
  // Content after End is not read.
  write("e.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices 4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n"
                  "Tetrahedra 1\n4 3 2 1 0\nEnd\nnot a section\n");
  EXPECT_EQ(vdt::readMesh3(path("e.mesh")).tets.at(0), (std::array<std::uint32_t, 4>{3, 2, 0, 1}));
}

// ----------------------------------------------------------- TetGen specifics

TEST_F(MeshIo3, TetgenHonoursFirstIndexAttributesMarkersAndRegions) {
  const std::string node0 = "# TetGen numbering from 0\n5 3 2 1\n0 0 0 0  1.5 2 1\n1 1 0 0 0 0 -2\n"
                            "2 0 1 0 0 0 0\n3 0 0 1 0 0 1\n4 1 1 1 9 9 0\n";
  const std::string ele0 = "2 4 1\n0 0 1 2 3 -1\n1 1 2 3 4 2.5\n";
  write("z.node", node0);
  write("z.ele", ele0);
  const TetMesh z = vdt::readMesh3(path("z.ele"));
  ASSERT_EQ(z.points.size(), 5u);
  EXPECT_EQ(z.points[4], glm::dvec3(1, 1, 1));
  EXPECT_EQ(z.tets, (std::vector<std::array<std::uint32_t, 4>>{{0, 1, 3, 2}, {1, 2, 4, 3}}));
  // Region attributes -1 and 2.5 are not all whole numbers: numbered in
  // order of first appearance.
  EXPECT_EQ(z.region, (std::vector<std::int32_t>{1, 2}));

  // The same from 1, with a short .node header (TetGen's defaults).
  write("o.node", "5\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n5 1 1 1\n");
  write("o.ele", "2 4\n1 1 2 3 4\n2 2 3 4 5\n");
  EXPECT_EQ(vdt::readMesh3(path("o.ele")).tets, z.tets);
}

TEST_F(MeshIo3, RegionsAndTaggedTrianglesRoundTripInMeditAndTetgen) {
  TetMesh m = kuhnCube();
  m.region = {1, 1, 1, 2, 2, 2};
  m.faces = {{0, 1, 3}, {4, 5, 7}};
  m.faceTag = {7, 8};
  vdt::writeMesh3(path("r.mesh"), m);
  const TetMesh medit = vdt::readMesh3(path("r.mesh"));
  EXPECT_EQ(medit.tets, m.tets);
  EXPECT_EQ(medit.region, m.region);
  EXPECT_EQ(medit.faces, m.faces);
  EXPECT_EQ(medit.faceTag, m.faceTag);
  vdt::writeMesh3(path("r.ele"), m);
  const TetMesh tetgen = vdt::readMesh3(path("r.ele"));
  EXPECT_EQ(tetgen.tets, m.tets);
  EXPECT_EQ(tetgen.region, m.region);
  // Without tagged faces the .mesh lists the boundary with reference 1.
  m.faces.clear();
  m.faceTag.clear();
  vdt::writeMesh3(path("b.mesh"), m);
  const TetMesh plain = vdt::readMesh3(path("b.mesh"));
  EXPECT_EQ(plain.faces.size(), 12u);
  EXPECT_EQ(plain.faceTag, std::vector<std::int32_t>(12, 1));
}

// -------------------------------------------------------------------- VTK

TEST_F(MeshIo3, VtkParsesWithCountsCellTypesAndScalars) {
  TetMesh m = kuhnCube();
  m.tets[1] = {0, m.tets[1][2], m.tets[1][1], 7}; // one tet of the other orientation
  m.boundary.assign(8, 1);
  m.boundary[7] = 0;
  TetFields fields;
  fields.cell.push_back({"min_dihedral_deg", {35.26, 45.0, 0.1, 1e-300, -3.5e200, 90.0}});
  fields.cell.push_back({"energy_ratio", {0.5, 0.25, 1.0 / 3.0, 0.0, 1.0, 0.75}});
  vdt::writeMesh3(path("m.vtk"), m, &fields);

  const std::vector<std::string> ls = lines(slurp(dir_ / "m.vtk"));
  std::size_t i = 0;
  auto next = [&] { return ls.at(i++); };
  EXPECT_EQ(next(), "# vtk DataFile Version 3.0");
  next(); // title
  EXPECT_EQ(next(), "ASCII");
  EXPECT_EQ(next(), "DATASET UNSTRUCTURED_GRID");
  EXPECT_EQ(tokens(next()), (std::vector<std::string>{"POINTS", "8", "double"}));
  for (std::size_t p = 0; p < 8; ++p) {
    const auto t = tokens(next());
    ASSERT_EQ(t.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k)
      EXPECT_EQ(bits(std::stod(t[k])), bits(m.points[p][static_cast<int>(k)]));
  }
  EXPECT_EQ(tokens(next()), (std::vector<std::string>{"CELLS", "6", "30"}));
  for (std::size_t c = 0; c < 6; ++c) {
    const auto t = tokens(next());
    ASSERT_EQ(t.size(), 5u);
    EXPECT_EQ(t[0], "4");
    std::array<std::uint32_t, 4> v{};
    for (std::size_t k = 0; k < 4; ++k)
      v[k] = static_cast<std::uint32_t>(std::stoul(t[k + 1]));
    std::array<std::uint32_t, 4> a = v, b = m.tets[c];
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b) << "cell " << c << " has other vertices than tet " << c;
    // VTK's orientation: p3 on the side that (p1-p0)x(p2-p0) points to.
    const auto& p = m.points;
    EXPECT_GT(dot(cross(p[v[1]] - p[v[0]], p[v[2]] - p[v[0]]), p[v[3]] - p[v[0]]), 0.0) << "cell " << c;
  }
  EXPECT_EQ(tokens(next()), (std::vector<std::string>{"CELL_TYPES", "6"}));
  for (std::size_t c = 0; c < 6; ++c)
    EXPECT_EQ(next(), "10");
  EXPECT_EQ(tokens(next()), (std::vector<std::string>{"CELL_DATA", "6"}));
  for (const auto& [name, values] : fields.cell) {
    EXPECT_EQ(tokens(next()), (std::vector<std::string>{"SCALARS", name, "double", "1"}));
    EXPECT_EQ(next(), "LOOKUP_TABLE default");
    for (double v : values)
      EXPECT_EQ(bits(std::stod(next())), bits(v)) << name;
  }
  EXPECT_EQ(tokens(next()), (std::vector<std::string>{"POINT_DATA", "8"}));
  EXPECT_EQ(tokens(next()), (std::vector<std::string>{"SCALARS", "boundary", "int", "1"}));
  EXPECT_EQ(next(), "LOOKUP_TABLE default");
  for (std::size_t p = 0; p < 8; ++p)
    EXPECT_EQ(next(), m.boundary[p] ? "1" : "0");
  EXPECT_EQ(i, ls.size());
}

TEST_F(MeshIo3, VtkWithoutFieldsOrFlagsHasNoDataSections) {
  vdt::writeMesh3(path("plain.vtk"), kuhnCube());
  const std::string text = slurp(dir_ / "plain.vtk");
  EXPECT_EQ(text.find("CELL_DATA"), std::string::npos);
  EXPECT_EQ(text.find("POINT_DATA"), std::string::npos);
  EXPECT_NE(text.find("CELL_TYPES 6\n"), std::string::npos);
  // Reading .vtk is not offered, and says so.
  try {
    vdt::readMesh3(path("plain.vtk"));
    ADD_FAILURE() << "read a .vtk file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(".vtk"), std::string::npos) << e.what();
  }
}

// ------------------------------------------------------------ malformed input

const std::string kHead = "MeshVersionFormatted 2\nDimension 3\n";                     // lines 1-2
const std::string kFourVertices = "Vertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n"; // lines 3-8

TEST_F(MeshIo3, MeditMalformedLinesNameFileAndLine) {
  const std::string tet = "Tetrahedra\n1\n1 2 3 4 0\n"; // lines 9-11
  expectErrorAt({{"a.mesh", kHead + "Vertices\n4\n0 0 0 0\n1 0 0\n0 1 0 0\n0 0 1 0\n" + tet}}, "a.mesh", 6,
                "found 3 fields");
  expectErrorAt({{"b.mesh", kHead + "Vertices\n4\n0 0 0 0\n1 0 0 0\n0 1 x 0\n0 0 1 0\n" + tet}}, "b.mesh", 7,
                "'x' is not a number");
  expectErrorAt({{"c.mesh", kHead + "Vertices\n4\n0 0 0 0\n1 0 nan 0\n0 1 0 0\n0 0 1 0\n" + tet}}, "c.mesh",
                6, "not a finite number");
  expectErrorAt({{"d.mesh", kHead + "Vertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 -inf 0\n" + tet}}, "d.mesh",
                8, "not a finite number");
  expectErrorAt({{"e.mesh", kHead + kFourVertices + "Tetrahedra\n1\n1 2 3 5 0\n"}}, "e.mesh", 11,
                "out of range");
  expectErrorAt({{"f.mesh", kHead + kFourVertices + "Tetrahedra\n1\n0 1 2 3 0\n"}}, "f.mesh", 11,
                "out of range");
  expectErrorAt({{"g.mesh", kHead + kFourVertices + "Tetrahedra\n1\n1 2 2 3 0\n"}}, "g.mesh", 11, "twice");
  expectErrorAt({{"h.mesh", kHead + kFourVertices + "Tetrahedra\n1\n1 2 3 4\n"}}, "h.mesh", 11,
                "found 4 fields");
  expectErrorAt({{"i.mesh", kHead + kFourVertices + "Tetrahedra\n1\n1 2 3 4.5 0\n"}}, "i.mesh", 11,
                "not a whole number");
  // Counts that disagree with the body: a keyword where a record belongs.
  expectErrorAt({{"j.mesh", kHead + "Vertices\n5\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n" + tet}}, "j.mesh", 9,
                "announces 5 records but only 4 precede 'Tetrahedra'");
  // A count smaller than the body: the extra record is not a keyword.
  expectErrorAt({{"k.mesh", kHead + "Vertices\n3\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n" + tet}}, "k.mesh", 8,
                "expected a keyword");
  // Truncated: the message names the section's header.
  expectErrorAt({{"l.mesh", kHead + kFourVertices + "Tetrahedra\n2\n1 2 3 4 0\n"}}, "l.mesh", 9,
                "the file ends after 1");
  expectErrorAt({{"m.mesh", kHead + "Vertices\n4\n0 0 0 0\n1 0"}}, "m.mesh", 6, "found 2 fields");
  expectErrorAt({{"n.mesh", kHead + "Vertices\n"}}, "n.mesh", 3, "the file ends before the number");
  expectErrorAt({{"o.mesh", kHead + "Vertices\n-4\n"}}, "o.mesh", 4, "negative count");
  expectErrorAt({{"p.mesh", kHead + "Edges 2\n1 2 0\n" + kFourVertices}}, "p.mesh", 5,
                "announces 2 records but only 1 precede 'Vertices'");
  expectErrorAt({{"q.mesh", kHead + "Triangles 1\n1 2 0\n" + kFourVertices}}, "q.mesh", 4, "found 3 fields");
}

TEST_F(MeshIo3, MeditFileLevelProblems) {
  expectErrorAt({{"a.mesh", "MeshVersionFormatted 2\nDimension 2\nVertices 3\n0 0 0\n1 0 0\n0 1 0\n"}},
                "a.mesh", 2, "2D");
  expectErrorAt({{"b.mesh", "MeshVersionFormatted 2\nDimension\n4\n"}}, "b.mesh", 3, "Dimension must be 3");
  expectErrorAt({{"c.mesh", "Dimension 3\n" + kFourVertices}}, "c.mesh", 1, "MeshVersionFormatted");
  expectErrorAt({{"d.mesh", "MeshVersionFormatted 7\n"}}, "d.mesh", 1, "MeshVersionFormatted must be");
  expectErrorAt({{"e.mesh", kHead + "Geometry\n\"x.geom\"\n"}}, "e.mesh", 3, "unknown keyword 'Geometry'");
  expectErrorAt({{"f.mesh", kHead + "Vertices 4 5\n"}}, "f.mesh", 3, "found 3 fields");
  expectErrorAt({{"g.mesh", "MeshVersionFormatted 2\n" + kFourVertices}}, "g.mesh", 2, "before Dimension");
  expectErrorAt({{"h.mesh", kHead + kFourVertices + kFourVertices}}, "h.mesh", 9, "a second Vertices");
  expectErrorAt({{"i.mesh", kHead + kFourVertices + "Tetrahedra 0\n"}}, "i.mesh", 9, "empty");
  expectErrorAt({{"j.mesh", kHead + "12 3\n"}}, "j.mesh", 3, "expected a keyword");

  // Without a line: the file as a whole.
  const std::string surface =
      errorOf({{"s.mesh", kHead + kFourVertices + "Triangles 1\n1 2 3 0\nEnd\n"}}, "s.mesh");
  EXPECT_NE(surface.find(path("s.mesh") + ": no Tetrahedra section"), std::string::npos) << surface;
  const std::string empty = errorOf({{"t.mesh", "# nothing\n\n"}}, "t.mesh");
  EXPECT_NE(empty.find(path("t.mesh") + ": "), std::string::npos) << empty;
  const std::string binary = errorOf({{"u.mesh", std::string("\x01\0\0\0\x03\0\0\0", 8)}}, "u.mesh");
  EXPECT_NE(binary.find("binary"), std::string::npos) << binary;
  const std::string missing = errorOf({}, "missing.mesh");
  EXPECT_NE(missing.find("cannot open " + path("missing.mesh")), std::string::npos) << missing;
}

TEST_F(MeshIo3, TetgenMalformedLinesNameFileAndLine) {
  const std::string node = "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n";
  const std::string ele = "1 4 0\n1 1 2 3 4\n";
  auto both = [&](const std::string& base, const std::string& n, const std::string& e) {
    return std::vector<std::pair<std::string, std::string>>{{base + ".node", n}, {base + ".ele", e}};
  };
  // .node problems are reported in the .node file.
  expectErrorAt(both("a", "4 3 0 0\n1 0 0 0\n2 1 0\n3 0 1 0\n4 0 0 1\n", ele), "a.node", 3,
                "expected 4 fields", "a.ele");
  expectErrorAt(both("b", "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 nan 0\n4 0 0 1\n", ele), "b.node", 4,
                "not a finite number", "b.ele");
  expectErrorAt(both("c", "4 3 0 0\n1 0 0 0\n2 1 0 0\n4 0 1 0\n5 0 0 1\n", ele), "c.node", 4,
                "expected point number 3", "c.ele");
  expectErrorAt(both("d", "4 2 0 0\n1 0 0\n2 1 0\n3 0 1\n4 1 1\n", ele), "d.node", 1, "2D", "d.ele");
  expectErrorAt(both("e", "5 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n", ele), "e.node", 1,
                "says 5 points but the file has only 4", "e.ele");
  expectErrorAt(both("f", "4 3 1 1\n1 0 0 0 7 1\n2 1 0 0 7 x\n3 0 1 0 7 0\n4 0 0 1 7 0\n", ele), "f.node", 3,
                "boundary marker", "f.ele");
  expectErrorAt(both("g", node + "5 1 1 1\n", ele), "g.node", 6, "unexpected line", "g.ele");
  // .ele problems in the .ele file.
  expectErrorAt(both("h", node, "1 4 0\n1 0 1 2 3\n"), "h.ele", 2, "out of range");
  expectErrorAt(both("i", node, "1 4 0\n1 1 2 3 5\n"), "i.ele", 2, "out of range");
  expectErrorAt(both("j", node, "1 10 0\n1 1 2 3 4 1 2 3 4 1 2\n"), "j.ele", 1, "10-node");
  expectErrorAt(both("k", node, "2 4 0\n1 1 2 3 4\n"), "k.ele", 1,
                "says 2 tetrahedra but the file has only 1");
  expectErrorAt(both("l", node, "1 4 0\n1 1 2 3 4\n2 1 2 3 4\n"), "l.ele", 3, "unexpected line");
  expectErrorAt(both("m", node, "1 4 1\n1 1 2 3 4\n"), "m.ele", 2, "expected 6 fields");
  expectErrorAt(both("n", node, "1 4 0\n1 1 2 3 x\n"), "n.ele", 2, "not a whole number");
  expectErrorAt(both("o", node, "1 4 0\n1 1 2 3 3\n"), "o.ele", 2, "twice");
  expectErrorAt(both("p", node, "1 4 1\n1 1 2 3 4 inf\n"), "p.ele", 2, "not a finite number");
  expectErrorAt(both("q", node, "1 4 0\n3 1 2 3 4\n"), "q.ele", 2, "first tetrahedron number must be 0 or 1");
  expectErrorAt(both("r", node, "1 4 0 9\n"), "r.ele", 1, "found 4 fields");
  expectErrorAt(both("s", node, "-1 4 0\n"), "s.ele", 1, ">= 0");
  // The sibling .node is named when missing.
  const std::string missing = errorOf({{"lonely.ele", ele}}, "lonely.ele");
  EXPECT_NE(missing.find(path("lonely.node")), std::string::npos) << missing;
}

// --------------------------------------------------------- atomic writing

TEST_F(MeshIo3, WritingIntoAMissingDirectoryThrowsAndLeavesNothing) {
  const TetMesh m = kuhnCube();
  for (const char* name : {"nowhere/a.mesh", "nowhere/a.ele", "nowhere/a.vtk"}) {
    EXPECT_THROW(vdt::writeMesh3(path(name), m), InputError) << name;
    EXPECT_TRUE(listing().empty()) << name;
  }
}

TEST_F(MeshIo3, BadInputIsRefusedBeforeAnExistingFileIsTouched) {
  const TetMesh good = kuhnCube();
  for (const char* name : {"t.mesh", "t.ele", "t.vtk"})
    vdt::writeMesh3(path(name), good);
  const std::set<std::string> before = listing();
  const std::string mesh = slurp(dir_ / "t.mesh"), ele = slurp(dir_ / "t.ele"), node = slurp(dir_ / "t.node"),
                    vtk = slurp(dir_ / "t.vtk");
  auto expectUnchanged = [&](const std::string& what) {
    EXPECT_EQ(listing(), before) << what;
    EXPECT_EQ(slurp(dir_ / "t.mesh"), mesh) << what;
    EXPECT_EQ(slurp(dir_ / "t.ele"), ele) << what;
    EXPECT_EQ(slurp(dir_ / "t.node"), node) << what;
    EXPECT_EQ(slurp(dir_ / "t.vtk"), vtk) << what;
  };

  TetFields wrongSize;
  wrongSize.cell.push_back({"energy_ratio", {1.0, 2.0}});
  EXPECT_THROW(vdt::writeMesh3(path("t.vtk"), good, &wrongSize), InputError);
  expectUnchanged("field of the wrong size");
  TetFields badName;
  badName.cell.push_back({"energy ratio", std::vector<double>(6, 1.0)});
  EXPECT_THROW(vdt::writeMesh3(path("t.vtk"), good, &badName), InputError);
  expectUnchanged("field name with a blank");
  TetFields nonFinite;
  nonFinite.cell.push_back({"q", {1, 2, 3, std::nan(""), 5, 6}});
  EXPECT_THROW(vdt::writeMesh3(path("t.vtk"), good, &nonFinite), InputError);
  expectUnchanged("NaN field value");

  TetMesh outOfRange = good;
  outOfRange.tets[2][1] = 8;
  TetMesh infinite = good;
  infinite.points[3].y = std::numeric_limits<double>::infinity();
  TetMesh shortFlags = good;
  shortFlags.boundary.assign(7, 1);
  for (const TetMesh* bad : {&outOfRange, &infinite, &shortFlags})
    for (const char* name : {"t.mesh", "t.ele", "t.vtk"}) {
      EXPECT_THROW(vdt::writeMesh3(path(name), *bad), InputError) << name;
      expectUnchanged(name);
    }
  try {
    vdt::writeMesh3(path("t.obj"), good);
    ADD_FAILURE() << "wrote .obj";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(".mesh, .ele, .vtk"), std::string::npos) << e.what();
  }
  expectUnchanged("unknown extension");
}

TEST_F(MeshIo3, TetgenPairFailingBeforeEitherRenameKeepsBoth) {
  // The .node cannot replace a directory, so the .node write fails after the
  // .ele temporary is filled: the old .ele must survive and no temporary stay.
  const TetMesh m = kuhnCube();
  write("p.ele", "old ele\n");
  fs::create_directory(dir_ / "p.node");
  EXPECT_THROW(vdt::writeMesh3(path("p.ele"), m), InputError);
  EXPECT_EQ(slurp(dir_ / "p.ele"), "old ele\n");
  EXPECT_EQ(listing(), (std::set<std::string>{"p.ele", "p.node"}));
}

TEST_F(MeshIo3, TetgenPairFailingAtTheSecondRenameSaysSo) {
  const TetMesh m = kuhnCube();
  fs::create_directory(dir_ / "q.ele"); // the .ele rename fails, after the .node's
  try {
    vdt::writeMesh3(path("q.ele"), m);
    ADD_FAILURE() << "renamed over a directory";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("cannot write " + path("q.ele")), std::string::npos) << msg;
    EXPECT_NE(msg.find(path("q.node") + " was already replaced"), std::string::npos) << msg;
  }
  EXPECT_EQ(listing(), (std::set<std::string>{"q.ele", "q.node"}));
  EXPECT_TRUE(fs::is_directory(dir_ / "q.ele"));
}

} // namespace
