// The field's tet orientation in vdt's files (tet_orientation.h): every
// writer writes positive volumes, every reader takes a file of either
// consistent sign, and a file of both is refused naming the first tet that
// disagrees.
#include "core/base/errors.h"
#include "core/io/mesh_io3.h"
#include "mesh_io3_test_util.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

using vdt::TetMesh;
using namespace vdt::testing::mesh_io3;

namespace {

// ---------------------------------------------------------------- orientation

// det[b-a, c-a, d-a], the field's volume sign; exact for the small integer
// coordinates of the meshes it is used on.
double fieldVolume(const TetMesh& m, const std::array<std::uint32_t, 4>& v) {
  const auto& p = m.points;
  return dot(cross(p[v[1]] - p[v[0]], p[v[2]] - p[v[0]]), p[v[3]] - p[v[0]]);
}

std::vector<std::array<std::uint32_t, 4>> tetRecords(const std::vector<std::vector<std::string>>& records,
                                                     std::size_t first, std::uint32_t base) {
  std::vector<std::array<std::uint32_t, 4>> out;
  for (const auto& r : records) {
    std::array<std::uint32_t, 4> v{};
    for (std::size_t k = 0; k < 4; ++k)
      v[k] = static_cast<std::uint32_t>(std::stoul(r.at(first + k))) - base;
    out.push_back(v);
  }
  return out;
}

TEST_F(MeshIo3, EveryWriterWritesPositiveVolumes) {
  const TetMesh m = kuhnGrid(2); // tets in vdt's orientation: negative volume
  for (const auto& t : m.tets)
    ASSERT_LT(fieldVolume(m, t), 0.0);
  vdt::writeMesh3(path("k.mesh"), m);
  vdt::writeMesh3(path("k.ele"), m);
  vdt::writeMesh3(path("k.vtk"), m);
  const auto medit = tetRecords(meditSections(slurp(dir_ / "k.mesh")).at("Tetrahedra").records, 0, 1);
  std::vector<std::vector<std::string>> ele, vtk;
  for (const auto& l : lines(slurp(dir_ / "k.ele")))
    if (const auto t = tokens(l); t.size() == 5 && t[0][0] != '#')
      ele.push_back(t);
  for (const auto& l : lines(slurp(dir_ / "k.vtk")))
    if (const auto t = tokens(l); t.size() == 5 && t[0] == "4")
      vtk.push_back(t);
  for (const auto& [name, tets] : {std::pair{"mesh", medit}, std::pair{"ele", tetRecords(ele, 1, 1)},
                                   std::pair{"vtk", tetRecords(vtk, 1, 0)}}) {
    ASSERT_EQ(tets.size(), m.tets.size()) << name;
    for (std::size_t t = 0; t < tets.size(); ++t)
      EXPECT_GT(fieldVolume(m, tets[t]), 0.0) << name << " tet " << t;
  }
}

// Medit text of kuhnGrid(1)'s tets in the field's orientation (positive
// volume), each one's last two vertices swapped where `negative` says so.
std::string meditOf(const TetMesh& m, const std::vector<bool>& negative) {
  std::string text =
      "MeshVersionFormatted 2\nDimension 3\nVertices\n" + std::to_string(m.points.size()) + "\n";
  for (const auto& p : m.points)
    text += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + " 0\n";
  text += "Tetrahedra\n" + std::to_string(m.tets.size()) + "\n";
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    auto v = m.tets[t];
    if (!negative[t])
      std::swap(v[2], v[3]);
    text += std::to_string(v[0] + 1) + " " + std::to_string(v[1] + 1) + " " + std::to_string(v[2] + 1) + " " +
            std::to_string(v[3] + 1) + " 0\n";
  }
  return text;
}

TEST_F(MeshIo3, ReadersAcceptEitherConsistentOrientation) {
  const TetMesh m = kuhnCube();
  write("pos.mesh", meditOf(m, std::vector<bool>(6, false)));
  write("neg.mesh", meditOf(m, std::vector<bool>(6, true)));
  EXPECT_EQ(vdt::readMesh3(path("pos.mesh")).tets, m.tets);
  // All negative: already vdt's orientation, kept as it is.
  EXPECT_EQ(vdt::readMesh3(path("neg.mesh")).tets, m.tets);
}

TEST_F(MeshIo3, MixedOrientationsAreRefusedNamingTheFirstTetThatDisagrees) {
  const TetMesh m = kuhnCube();
  std::vector<bool> negative(6, false);
  negative[3] = negative[5] = true;
  // Lines 1-4: the header and the vertex count, 5-12: the vertices, 13-14:
  // "Tetrahedra" and its count; tet 4 is on line 18.
  expectErrorAt({{"mixed.mesh", meditOf(m, negative)}}, "mixed.mesh", 18,
                "tetrahedron 4 has negative volume (det[b-a, c-a, d-a] < 0) but the file's first "
                "tetrahedron, 1 at " +
                    path("mixed.mesh") + ":15, has positive volume");
  // A flat tet decides nothing: the first tet with a sign does, so the
  // orientation passes (tet 2 decides, and every other agrees) and the flat
  // tet is then refused for itself (tet_file_checks.h), on its own line.
  TetMesh withFlat = m;
  withFlat.points.emplace_back(0.5, 0.5, 0.0);
  withFlat.tets.insert(withFlat.tets.begin(), {0, 1, 2, 8}); // on the plane z = 0
  std::vector<bool> flatFirst(7, true);
  // Lines 5-13: the nine vertices, 14-15: "Tetrahedra" and its count.
  expectErrorAt({{"flat.mesh", meditOf(withFlat, flatFirst)}}, "flat.mesh", 16, "tetrahedron 1 is flat");
  // In a TetGen file too, with its own line numbers.
  std::string node = "8 3 0 0\n", ele = "6 4 0\n";
  for (std::size_t i = 0; i < 8; ++i)
    node += std::to_string(i + 1) + " " + std::to_string(m.points[i].x) + " " +
            std::to_string(m.points[i].y) + " " + std::to_string(m.points[i].z) + "\n";
  for (std::size_t t = 0; t < 6; ++t) {
    auto v = m.tets[t];
    if (t != 2)
      std::swap(v[2], v[3]); // positive volume, all but tet 3
    ele += std::to_string(t + 1) + " " + std::to_string(v[0] + 1) + " " + std::to_string(v[1] + 1) + " " +
           std::to_string(v[2] + 1) + " " + std::to_string(v[3] + 1) + "\n";
  }
  expectErrorAt({{"mixed.node", node}, {"mixed.ele", ele}}, "mixed.ele", 4,
                "tetrahedron 3 has negative volume");
}

} // namespace
